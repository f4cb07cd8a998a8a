#!/usr/bin/env bash
# Wall time of the README's main job, `demdfn study paper`, from scratch (no reused models),
# appended to bench/results/study_paper.csv with the machine's core count, the models per
# second, the kernel path the models ran (their log.txt) and the 1-minute load average before
# and after. DEMDFN_STUDY_NOTE replaces the note column (e.g. which build it was).
#   bash bench/study_time.sh [path/to/demdfn] [folder to keep the study in]
set -euo pipefail
cd "$(dirname "$0")/.."
demdfn=${1:-build/release/demdfn}
if [ -n "${2:-}" ]; then
  out=$2
  rm -rf "$out/paper"
  mkdir -p "$out"
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
load_before=$(cut -d' ' -f1 /proc/loadavg)
start=$(date +%s.%N)
"$demdfn" study paper --out "$out/paper" -q
end=$(date +%s.%N)
load_after=$(cut -d' ' -f1 /proc/loadavg)
python3 - bench/results/study_paper.csv "$out/paper" "$(nproc)" "$start" "$end" "$load_before" \
  "$load_after" "${DEMDFN_STUDY_NOTE:-sum of model run times per study (models run two at a time)}" <<'PY'
import csv, datetime, glob, json, os, re, sys
results, folder, cores, start, end, load_before, load_after, note = sys.argv[1:9]
summary = json.load(open(os.path.join(folder, "summary.json")))
models = sum(v["models"] for v in summary["studies"].values())
wall = float(end) - float(start)
def per_model(study):
    return round(sum(float(r["wall_seconds"]) for r in csv.DictReader(open(os.path.join(folder, study, "models.csv")))), 1)
paths = set()
for log in glob.glob(os.path.join(folder, "*", "models", "*", "log.txt")):
    m = re.search(r", (\w+) kernels:", open(log).readline())
    paths.add(m.group(1) if m else "?")
row = {"date": datetime.datetime.utcnow().date().isoformat(), "cores": cores, "models": models,
       "wall_seconds": round(wall, 1), "single_crack_s": per_model("single-crack"),
       "double_crack_s": per_model("double-crack"), "case_1_s": per_model("case-1"),
       "case_2_s": per_model("case-2"), "note": note, "models_per_s": f"{models / wall:.3g}",
       "isa": "/".join(sorted(paths)), "load_before": load_before, "load_after": load_after}
old = list(csv.DictReader(open(results))) if os.path.exists(results) else []
fields = list(old[0].keys()) if old else []
fields += [k for k in row if k not in fields]
with open(results, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields, restval="")
    w.writeheader()
    w.writerows(old + [row])
print(",".join(str(row[k]) for k in row))
PY
