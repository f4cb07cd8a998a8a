#!/usr/bin/env bash
# The whole test suite: installs the dependencies, checks the layering of the includes and
# the formatting, builds the release and the AddressSanitizer + UndefinedBehaviorSanitizer
# variants, and runs every test in both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
/usr/bin/python3 scripts/check_layers.py
bash scripts/check_format.sh
jobs=$(nproc)
for preset in release asan; do
  cmake --preset "$preset" -G Ninja >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  if [ "$preset" = asan ]; then
    # The end-to-end study runs (whole studies through the program) are release-only: under
    # the sanitizers they take minutes, and the code they drive is covered by the unit tests.
    # GoldenHashes runs the examples and the quick study through the program for their bits.
    # The Python module is not built here (DEMDFN_PYTHON off in the asan preset): loading an
    # ASan-instrumented module needs the ASan runtime preloaded into Python, so the pytest
    # suite (ctest PythonApi) runs in the release pass only.
    ctest --preset "$preset" -j "$jobs" -E '^(StudyEndToEnd|GoldenHashes)'
  else
    ctest --preset "$preset" -j "$jobs"
  fi
done
# libFuzzer on the readers' fuzz targets (fuzz/, clang; scripts/fuzz.sh): the readers' sources
# (21 files) compiled once more with coverage and ASan + UBSan, linked with the release library
# built above, each target run for DEMDFN_LIBFUZZER_SECONDS (default 8; about 2 minutes in all
# on 2 cores). A crash is kept in fuzz/regressions/ and fails the run. DEMDFN_LIBFUZZER=0
# skips it. Both passes above also run the same targets on their seeds, the kept regressions
# and bounded random mutations (tests/test_fuzz_targets.cpp, DEMDFN_FUZZ_SECONDS per target).
if [ "${DEMDFN_LIBFUZZER:-1}" != 0 ]; then
  bash scripts/fuzz.sh "${DEMDFN_LIBFUZZER_SECONDS:-8}"
fi
