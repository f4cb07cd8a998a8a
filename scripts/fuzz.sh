#!/usr/bin/env bash
# Coverage-guided fuzzing of the readers with libFuzzer (clang, ASan + UBSan): builds
# fuzz/CMakeLists.txt (the readers' sources instrumented, linked with the release library,
# which must be built: cmake --build --preset release) and runs each target of
# fuzz/fuzz_targets.hpp for SECONDS (default 10) from its seed corpus and kept regressions.
# A crash (or a leak, a sanitizer report, an input over the time or memory limit) is written
# to build/fuzz/crashes/<target>/ and copied into fuzz/regressions/<target>/, so that the test
# suite replays it from then on (tests/test_fuzz_targets.cpp); the script then fails.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(config fracpaq csv geojson json checkpoint image gis)
cmake -S fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
  -DDEMDFN_LIBRARY="$PWD/build/release/libdemdfn_lib.a" >/dev/null
cmake --build build/fuzz -j "$(nproc)"
status=0
for t in "${targets[@]}"; do
  work=build/fuzz/corpus/$t crashes=build/fuzz/crashes/$t
  mkdir -p "$work" "$crashes" "fuzz/regressions/$t"
  echo "fuzz: $t for $seconds s"
  # -timeout: one input may take 10 s (a reader that hangs is a bug too).
  if ! DEMDFN_FUZZ_TARGET=$t build/fuzz/demdfn_fuzz -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$crashes/" \
      "$work" "fuzz/corpus/$t" "fuzz/regressions/$t" 2>"build/fuzz/$t.log"; then
    status=1
    tail -n 40 "build/fuzz/$t.log"
    for f in "$crashes"/*; do
      [ -f "$f" ] && cp "$f" "fuzz/regressions/$t/" && echo "fuzz: kept $f in fuzz/regressions/$t/"
    done
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "build/fuzz/$t.log" | tr '\n' ' ' || true
  echo
done
exit $status
