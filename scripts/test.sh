#!/usr/bin/env bash
# The whole test suite: installs the dependencies, builds the release and the
# AddressSanitizer + UndefinedBehaviorSanitizer variants, and runs every test in both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)
for preset in release asan; do
  cmake --preset "$preset" -G Ninja >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
done
