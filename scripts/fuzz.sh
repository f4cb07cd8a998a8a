#!/usr/bin/env bash
# Coverage-guided fuzzing of the readers with libFuzzer (clang, ASan + UBSan): builds the fuzz
# preset and runs each target of fuzz/fuzz_targets.hpp for SECONDS (default 10) from its seed
# corpus. A crash is written to build/fuzz/crashes/<target>/; add it to
# fuzz/regressions/<target>/ so that the test suite replays it (tests/test_fuzz_targets.cpp).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(config fracpaq csv geojson json checkpoint image gis)
cmake --preset fuzz -G Ninja >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target demdfn_fuzz
status=0
for t in "${targets[@]}"; do
  work=build/fuzz/corpus/$t crashes=build/fuzz/crashes/$t
  mkdir -p "$work" "$crashes"
  echo "fuzz: $t for $seconds s"
  DEMDFN_FUZZ_TARGET=$t build/fuzz/demdfn_fuzz -max_total_time="$seconds" -rss_limit_mb=2048 \
    -max_len=65536 -artifact_prefix="$crashes/" "$work" "fuzz/corpus/$t" || status=1
done
exit $status
