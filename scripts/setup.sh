#!/usr/bin/env bash
# One command from a fresh Debian machine to a result: installs the dependencies, builds
# demdfn, installs it on the PATH and runs the main job into ./runs/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -G Ninja >/dev/null
cmake --build --preset release
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO cmake --install build/release --prefix /usr/local >/dev/null
echo "installed: $(command -v demdfn) ($(demdfn --version))"
demdfn run examples/paper_single_crack_tension.toml --out runs/paper_single_crack
