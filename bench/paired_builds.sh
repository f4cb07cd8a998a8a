#!/usr/bin/env bash
# Two builds of demdfn_bench (a change's baseline A and the change B) on the same benchmarks
# and kernel paths, paired: in each round every path runs A then B (B then A in even rounds,
# so that neither always runs second), seconds apart, so that the machine's speed of the
# minute is the same for both. Reported per (benchmark, path): the best CPU time per step of
# each build and the median over rounds of the ratio B/A within a round (below 1: B is
# faster), with the 1-minute load before each run. CPU time, since on a loaded machine the
# wall time mostly says how often the scheduler ran the benchmark (both are in the CSV).
# Writes $DEMDFN_PAIRED_OUT (default bench/results/paired_builds.csv), one row per run, and
# prints the summary (also in the .summary.txt beside it).
# Usage: bench/paired_builds.sh BENCH_A BENCH_B
#   DEMDFN_BENCH_PATHS (default "avx2 avx512"), DEMDFN_BENCH_ROUNDS (default 5),
#   DEMDFN_BENCH_FILTER (default 'BM_PaperModel(Bonded|Contacts)/1/')
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,13p' "$0" >&2; exit 2; }
a=$1 b=$2
for bin in "$a" "$b"; do [ -x "$bin" ] || { echo "not an executable: $bin" >&2; exit 1; }; done
cd "$(dirname "$0")/.."
out=${DEMDFN_PAIRED_OUT:-bench/results/paired_builds.csv}
rounds=${DEMDFN_BENCH_ROUNDS:-5}
filter=${DEMDFN_BENCH_FILTER:-'BM_PaperModel(Bonded|Contacts)/1/'}
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "round,path,build,benchmark,ms_per_step,cpu_ms_per_step,load1" >"$out"
run() {  # round path build(A|B) binary
  local load
  load=$(cut -d' ' -f1 /proc/loadavg)
  DEMDFN_ISA=$2 "$4" --benchmark_filter="$filter" --benchmark_format=csv 2>/dev/null |
    python3 -c '
import csv, sys
round_, path, build, load = sys.argv[1:5]
lines = [l for l in sys.stdin if l.startswith("\"BM_")]
for row in csv.reader(lines):
    # name, iterations, real_time, cpu_time, time_unit, ...
    print(",".join([round_, path, build, row[0], row[2], row[3], load]))
' "$1" "$2" "$3" "$load" >>"$out"
}
for round in $(seq 1 "$rounds"); do
  for p in ${DEMDFN_BENCH_PATHS:-avx2 avx512}; do
    echo "round $round of $rounds: $p path" >&2
    if [ $((round % 2)) -eq 1 ]; then
      run "$round" "$p" A "$a"; run "$round" "$p" B "$b"
    else
      run "$round" "$p" B "$b"; run "$round" "$p" A "$a"
    fi
  done
done

python3 - "$out" "$a" "$b" <<'PY' | tee "${out%.csv}.summary.txt"
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(f"A = {sys.argv[2]}\nB = {sys.argv[3]}")
print("benchmark, path: best CPU ms per step A, B; median B/A over rounds (min-max); load median")
keys = sorted({(r["benchmark"], r["path"]) for r in rows})
for bench, path in keys:
    sel = [r for r in rows if r["benchmark"] == bench and r["path"] == path]
    t = {(r["round"], r["build"]): float(r["cpu_ms_per_step"]) for r in sel}
    ratios = [t[(rd, "B")] / t[(rd, "A")] for rd in sorted({r["round"] for r in sel})
              if (rd, "A") in t and (rd, "B") in t]
    best = {x: min(v for (rd, bb), v in t.items() if bb == x) for x in "AB"}
    load = statistics.median(float(r["load1"]) for r in sel)
    print(f"{bench}, {path}: {best['A']:.4f} {best['B']:.4f} ms; B/A {statistics.median(ratios):.4f} "
          f"({min(ratios):.4f}-{max(ratios):.4f}, {len(ratios)} rounds); load {load:.2f}")
PY
