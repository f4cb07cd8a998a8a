#!/usr/bin/env bash
# The study machinery's cost per model at 10^2-10^4 models: a synthetic single-crack study of
# tiny models (23 disks, a few hundred steps; lengths x dips), run from scratch, run again
# (every model reused: planning, reuse checks, collecting the results, tables, figures and
# reports, and nothing else) and collected (--collect). Constant seconds per model in the
# second and third columns mean no cost grows with the study's size. Appends to
# bench/results/study_scale.csv.
#   bash bench/study_scale.sh [demdfn] [model counts, e.g. "100 1000 10000"]
set -euo pipefail
cd "$(dirname "$0")/.."
demdfn=$(realpath "${1:-build/release/demdfn}")
counts=${2:-100 1000 10000}
results=bench/results/study_scale.csv
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | xargs)
[ -f "$results" ] ||
  echo "date,cpu,cores,models,run_seconds,run_per_model_ms,model_run_seconds_sum,rerun_seconds,rerun_per_model_ms,collect_seconds,collect_per_model_ms,peak_memory_mb,load_at_start" > "$results"
cat > "$work/tiny.toml" <<'EOF'
[sample]
width = 0.01
height = 0.01
[packing]
radius = 1.0e-3
[test]
max_strain = 2e-6
[[stage]]
name = "initial"
at = "initial"
EOF

seconds() { python3 -c "print(round($2-$1,2))"; }
for n in $counts; do
  # n = lengths x dips: 0.1 mm steps of crack length (the names' resolution), whole degrees.
  dips=$(( n >= 100 ? 100 : n ))
  lengths=$(( n / dips ))
  L=$(python3 -c "print(','.join('%.4f' % (0.0001 * k) for k in range(1, $lengths + 1)))")
  A=$(python3 -c "print(','.join(str(k) for k in range($dips)))")
  study=(study single-crack --quick --config "$work/tiny.toml" --windows 0.5,0.8 --map-windows 0.5
         --lengths "$L" --angles "$A" --out "$work/s")
  rm -rf "$work/s"
  load=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(date +%s.%N)
  /usr/bin/time -o "$work/mem" -f "%M" "$demdfn" "${study[@]}" > "$work/run.log" 2>&1
  t1=$(date +%s.%N)
  "$demdfn" "${study[@]}" > "$work/rerun.log" 2>&1
  t2=$(date +%s.%N)
  "$demdfn" "${study[@]}" --collect > "$work/collect.log" 2>&1
  t3=$(date +%s.%N)
  models=$(python3 -c "import json; print(json.load(open('$work/s/summary.json'))['models'])")
  model_sum=$(python3 -c "import csv; print(round(sum(float(r['wall_seconds']) for r in csv.DictReader(open('$work/s/models.csv'))), 1))")
  run=$(seconds "$t0" "$t1") rerun=$(seconds "$t1" "$t2") collect=$(seconds "$t2" "$t3")
  per() { python3 -c "print(round(1000 * $1 / $models, 2))"; }
  echo "$(date -u +%Y-%m-%dT%H:%M),$cpu,$(nproc),$models,$run,$(per "$run"),$model_sum,$rerun,$(per "$rerun"),$collect,$(per "$collect"),$(( $(cat "$work/mem") / 1024 )),$load" | tee -a "$results"
done
