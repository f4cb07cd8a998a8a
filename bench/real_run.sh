#!/usr/bin/env bash
# The real workload against the bare step. A model of the paper study (single crack, 30 mm
# at 30 degrees, R = 0.5 mm: grips, a fracture, the initial and peak stages with their maps
# and window sweep, stress-strain rows, aperture rows, rebuilds after cracks, the checkpoint
# schedule, the lean outputs) is run as the study runs it but on one thread, and right after
# it the bare step benchmark of the paper model (bench_step.cpp: the same disks and bonds),
# on each kernel path (DEMDFN_BENCH_PATHS, default "avx2 avx512"), for several rounds
# (DEMDFN_BENCH_ROUNDS, default 3). Per round and path: the whole model's wall time per step
# (build, loop, stages, outputs), the run loop's per step and the part of it in the step's
# stages (log.txt's profile line), and the bare step's; the ratios to the bare step; the
# 1-minute load average before the pair. Writes bench/results/real_run.csv.
# Usage: bench/real_run.sh [build-dir]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
rounds=${DEMDFN_BENCH_ROUNDS:-3}
results=bench/results
mkdir -p "$results"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
paths=""
for p in ${DEMDFN_BENCH_PATHS:-avx2 avx512}; do
  if DEMDFN_ISA=$p "$build/demdfn" --version >/dev/null 2>"$tmp/isa.txt"; then
    paths="$paths $p"
  else
    echo "leaving out the $p path: $(cat "$tmp/isa.txt")" >&2
  fi
done
[ -n "$paths" ] || { echo "no kernel path to run" >&2; exit 1; }
# Writes real_run.csv from the rows so far (after each round: a run cut short keeps its rows).
write_results() {
python3 - "$results/real_run.csv" "$tmp/rows.txt" <<'PY'
import csv, datetime, statistics, sys
out, rows_file = sys.argv[1:3]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
rows = []
for line in open(rows_file):
    isa, rnd, load, steps, whole, loop, in_step, outside, bare = line.split()
    rows.append({"date": datetime.date.today().isoformat(), "cpu": cpu, "isa": isa, "round": rnd,
                 "load_1min": load, "steps": steps, "whole_ms_per_step": f"{float(whole):.4g}",
                 "loop_ms_per_step": f"{float(loop):.4g}", "in_step_ms": f"{float(in_step):.4g}",
                 "outside_step_ms": f"{float(outside):.4g}", "bare_step_ms": f"{float(bare):.4g}",
                 "whole_over_bare": f"{float(whole) / float(bare):.3g}",
                 "loop_over_bare": f"{float(loop) / float(bare):.3g}"})
for isa in sorted({r["isa"] for r in rows}):
    mine = [r for r in rows if r["isa"] == isa]
    med = lambda k: statistics.median(float(r[k]) for r in mine)
    rows.append({"date": mine[0]["date"], "cpu": cpu, "isa": isa, "round": "median",
                 "load_1min": f"{med('load_1min'):.2f}", "steps": mine[0]["steps"],
                 **{k: f"{med(k):.4g}" for k in ("whole_ms_per_step", "loop_ms_per_step", "in_step_ms",
                                                 "outside_step_ms", "bare_step_ms")},
                 "whole_over_bare": f"{med('whole_over_bare'):.3g}",
                 "loop_over_bare": f"{med('loop_over_bare'):.3g}"})
with open(out, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
for r in rows:
    if r["round"] == "median":
        print(f"{r['isa']}: whole model {r['whole_ms_per_step']} ms/step, loop {r['loop_ms_per_step']} "
              f"(in the step {r['in_step_ms']}), bare step {r['bare_step_ms']}: loop/bare "
              f"{r['loop_over_bare']}, whole/bare {r['whole_over_bare']} (load {r['load_1min']})")
PY
}

# The study writes the model's config (and runs it once: a warm-up).
echo "writing the study model (demdfn study single-crack --lengths 0.03 --angles 30) ..." >&2
"$build/demdfn" study single-crack --lengths 0.03 --angles 30 -j 1 -q --out "$tmp/study" >/dev/null
config=$(ls "$tmp"/study/models/*/config.toml)
for round in $(seq 1 "$rounds"); do
  for p in $paths; do
    echo "round $round of $rounds, $p: the study model, then the bare step ..." >&2
    load=$(cut -d' ' -f1 /proc/loadavg)
    start=$(date +%s.%N)
    DEMDFN_ISA=$p "$build/demdfn" run "$config" --out "$tmp/run" --threads 1 -q >/dev/null
    end=$(date +%s.%N)
    DEMDFN_ISA=$p "$build/bench/demdfn_bench" --benchmark_filter='BM_PaperModelBonded/1/' \
      --benchmark_format=json --benchmark_out="$tmp/bare.json" --benchmark_out_format=json >/dev/null
    python3 - "$tmp/run/log.txt" "$tmp/bare.json" "$p" "$round" "$load" \
      "$(python3 -c "print($end - $start)")" >>"$tmp/rows.txt" <<'PY'
import json, re, sys
log, bare, isa, rnd, load, whole = sys.argv[1:7]
line = [l for l in open(log) if l.startswith("time per step")][-1]
m = re.search(r"time per step: ([0-9.]+) ms, of which ([0-9.]+) ms in the step .* and ([-0-9.]+) ms "
              r"outside it \((\d+) steps\)", line)
loop, in_step, outside, steps = float(m[1]), float(m[2]), float(m[3]), int(m[4])
b = [x for x in json.load(open(bare))["benchmarks"] if x["name"].startswith("BM_PaperModelBonded/1/")][0]
assert b["label"] == isa
bare_ms = b["real_time"]  # ms per step (the benchmark's unit)
print(isa, rnd, load, steps, 1e3 * float(whole) / steps, loop, in_step, outside, bare_ms)
PY
  done
  write_results
done
