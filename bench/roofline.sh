#!/usr/bin/env bash
# The per-stage roofline table of the step (bench/roofline.cpp) on each kernel path
# (DEMDFN_BENCH_PATHS, default "portable avx2 avx512", each forced through DEMDFN_ISA; a path
# this processor lacks is left out with a message), all in one invocation, so that the paths
# meet the same machine. Writes bench/results/roofline.csv (one row per path, case, variant,
# thread count and stage), after each path. Extra arguments go to demdfn_roofline (e.g.
# --cases paper).
# Usage: bench/roofline.sh [build-dir] [demdfn_roofline options]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
shift || true
bin=$build/bench/demdfn_roofline
[ -x "$bin" ] || { echo "$bin not built" >&2; exit 1; }
results=bench/results
mkdir -p "$results"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One header, then every finished path's rows: rewritten after each path, so that a run cut
# short keeps the paths it finished.
write_results() {
  local first=1
  for f in "$tmp"/*.csv; do
    if [ $first = 1 ]; then cat "$f"; first=0; else tail -n +2 "$f"; fi
  done >"$results/roofline.csv"
}
ran=0
for p in ${DEMDFN_BENCH_PATHS:-portable avx2 avx512}; do
  if ! DEMDFN_ISA=$p "$build/demdfn" --version >/dev/null 2>"$tmp/isa.txt"; then
    echo "leaving out the $p path: $(cat "$tmp/isa.txt")" >&2
    continue
  fi
  DEMDFN_ISA=$p "$bin" --out "$tmp/$p.csv" "$@"
  write_results
  ran=1
done
[ $ran = 1 ] || { echo "no kernel path ran" >&2; exit 1; }
echo "wrote $results/roofline.csv" >&2
