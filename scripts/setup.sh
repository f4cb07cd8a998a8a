#!/usr/bin/env bash
# One command from a fresh Debian machine to a result: installs the dependencies, builds
# demdfn, installs it on the PATH and runs the main job (the paper study) into ./runs/paper/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -G Ninja >/dev/null
# The program and the Python module only: the tests and benchmarks are built by scripts/test.sh.
cmake --build --preset release --target demdfn demdfn_python
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO cmake --install build/release --prefix /usr/local >/dev/null
echo "installed: $(command -v demdfn) ($(demdfn --version))"
# Installed into the dist-packages folder of Debian's /usr/bin/python3 (docs/python.md).
/usr/bin/python3 -c "import demdfn; print('installed: Python module demdfn', demdfn.__version__)"
# The paper's four studies with their default inputs (docs/studies.md): runs/paper/REPORT.md.
demdfn study paper --out runs/paper
