#!/usr/bin/env bash
# Step throughput of demdfn beside LAMMPS (Debian package `lammps`) on the same 2D hex
# lattice of bonded disks, in the same invocation, on each of demdfn's kernel paths
# (DEMDFN_BENCH_PATHS, default "avx2 avx512", each forced through DEMDFN_ISA; a path this
# processor lacks is left out with a message). On a shared machine the speed of a core
# changes from minute to minute, so the programs run in turn for several rounds
# (DEMDFN_BENCH_ROUNDS, default 3). Reported: the best rate of each program, and the median
# over rounds of the ratio within a round (each size run by LAMMPS, then by demdfn on each
# path); the same for the speed-up from 1 to n threads (the two runs of a case seconds apart,
# in the same round), beside the ratio of the best rates (which may come from different
# rounds). Each row names the path that ran, the processor's vector flags and the machine's
# load (1-minute load average before each demdfn run: median and largest over the rounds).
# Writes bench/results/step_throughput.csv (this run) and appends it to
# bench/results/step_throughput_history.csv.
# Usage: bench/compare_lammps.sh [build-dir]   (default build/release; needs lmp on PATH)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
rounds=${DEMDFN_BENCH_ROUNDS:-3}
ref=${DEMDFN_SHARED:-../shared}/bench/lammps_hex_bonds_gran.in
results=bench/results
mkdir -p "$results"
command -v lmp >/dev/null || { echo "lmp not found: apt-get install lammps" >&2; exit 1; }
[ -f "$ref" ] || { echo "LAMMPS reference input not found: $ref" >&2; exit 1; }
[ -x "$build/bench/demdfn_bench" ] || { echo "$build/bench/demdfn_bench not built" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
paths=""
for p in ${DEMDFN_BENCH_PATHS:-avx2 avx512}; do
  if DEMDFN_ISA=$p "$build/bench/demdfn_bench" --benchmark_list_tests >/dev/null 2>"$tmp/isa.txt"; then
    paths="$paths $p"
  else
    echo "leaving out the $p path: $(cat "$tmp/isa.txt")" >&2
  fi
done
[ -n "$paths" ] || { echo "no kernel path to run" >&2; exit 1; }

lammps() {  # name nx ny nsteps round -> appends "name atoms particle_steps_per_s round" to lammps.txt
  OMP_NUM_THREADS=1 lmp -in "$ref" -log none -screen "$tmp/lmp.txt" -var nx "$2" -var ny "$3" -var nsteps "$4" >/dev/null
  python3 - "$tmp/lmp.txt" "$1" "$5" >>"$tmp/lammps.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
t, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3))
print(sys.argv[2], atoms, steps * atoms / t, sys.argv[3])
PY
}

demdfn_bench() {  # case filter round path -> demdfn_<round>_<case>_<path>.json, load_<...>.txt
  cut -d' ' -f1 /proc/loadavg >"$tmp/load_$3_$1_$4.txt"
  DEMDFN_ISA=$4 "$build/bench/demdfn_bench" --benchmark_filter="$2" --benchmark_format=json \
    --benchmark_out="$tmp/demdfn_$3_$1_$4.json" --benchmark_out_format=json >/dev/null
}

# Each size: LAMMPS, then demdfn's runs of it on each path right after.
for round in $(seq 1 "$rounds"); do
  echo "round $round of $rounds: paper model, LAMMPS (1 thread) then demdfn ($paths ) ..." >&2
  lammps paper 100 58 4000 "$round"
  for p in $paths; do demdfn_bench paper 'BM_PaperModel' "$round" "$p"; done
  echo "round $round of $rounds: 10^6 disks, LAMMPS (1 thread) then demdfn ($paths ) ..." >&2
  lammps million 1000 578 100 "$round"
  for p in $paths; do demdfn_bench million 'BM_Million' "$round" "$p"; done
done
flags=$(grep -m1 '^flags' /proc/cpuinfo | tr ' ' '\n' | grep -E '^(avx2|fma|avx512(f|bw|cd|dq|vl))$' | sort | tr '\n' ' ' || true)

native=$(grep -s '^DEMDFN_NATIVE:BOOL=' "$build/CMakeCache.txt" | cut -d= -f2 || true)
python3 - "$results/step_throughput.csv" "$results/step_throughput_history.csv" "$tmp/lammps.txt" \
  "${native:-unknown}" "$rounds" "$flags" "$tmp"/demdfn_*.json <<'PY'
import csv, datetime, json, os, sys
out, history, lammps_file, native, rounds, flags = sys.argv[1:7]
import re, statistics
best_lmp, lmp_by_round = {}, {}
for line in open(lammps_file):
    case, atoms, rate, rnd = line.split()
    lmp_by_round[(case, rnd)] = float(rate)
    if case not in best_lmp or float(rate) > best_lmp[case][1]:
        best_lmp[case] = (int(atoms), float(rate))
best, paired, speedups, loads = {}, {}, {}, {}
for path in sys.argv[7:]:
    rnd, case_name, isa = re.search(r"demdfn_(\d+)_(\w+?)_(\w+)\.json$", path).groups()
    load = float(open(path.replace("demdfn_", "load_").replace(".json", ".txt")).read())
    this_round = {}
    for b in json.load(open(path))["benchmarks"]:
        name = b["name"].split("/")[0].replace("BM_", "")
        assert b.get("label") == isa, (path, b.get("label"))  # the path that ran
        key = ("paper" if name.startswith("PaperModel") else "million",
               "bonded" if name.endswith("Bonded") else "contacts", int(b["threads"]), isa)
        loads.setdefault(key, []).append(load)
        this_round[key] = b["particle_steps_per_s"]
        if key not in best or b["particle_steps_per_s"] > best[key]["particle_steps_per_s"]:
            best[key] = b
        paired.setdefault(key, []).append(
            b["particle_steps_per_s"] / key[2] / lmp_by_round[(key[0], rnd)])
    for key, rate in this_round.items():
        one = this_round.get((key[0], key[1], 1, key[3]))
        if one:
            speedups.setdefault(key, []).append(rate / one)
cpu = "unknown"
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip(); break
except OSError:
    pass
rows = []
for (case, variant, threads, isa), b in sorted(best.items(), key=lambda kv: (kv[0][0] != "paper", kv[0][1], kv[0][3], kv[0][2])):
    key = (case, variant, threads, isa)
    rate = b["particle_steps_per_s"]
    lmp_n, lmp_rate = best_lmp[case]
    one_thread = best.get((case, variant, 1, isa))
    rows.append({
        "date": datetime.date.today().isoformat(), "cpu": cpu, "cores": os.cpu_count(),
        "demdfn_native": native, "rounds": rounds, "isa": isa, "cpu_flags": flags.strip(),
        "load_1min_median": f"{statistics.median(loads[key]):.2f}",
        "load_1min_max": f"{max(loads[key]):.2f}",
        "case": case, "variant": variant, "particles": int(b["particles"]), "threads": threads,
        "demdfn_particle_steps_per_s": f"{rate:.4g}",
        "lammps_particles": lmp_n, "lammps_particle_steps_per_s_1thread": f"{lmp_rate:.4g}",
        "ratio_per_core": f"{rate / threads / lmp_rate:.3g}",
        "ratio_vs_lammps_1thread": f"{rate / lmp_rate:.3g}",
        "ratio_per_core_paired_median": f"{statistics.median(paired[key]):.3g}",
        "ratio_per_core_paired_range": "{:.3g}-{:.3g}".format(min(paired[key]), max(paired[key])),
        "speedup_vs_1thread": f"{rate / one_thread['particle_steps_per_s']:.3g}" if one_thread else "",
        "speedup_paired_median": f"{statistics.median(speedups[key]):.3g}",
        "speedup_paired_range": "{:.3g}-{:.3g}".format(min(speedups[key]), max(speedups[key])),
    })
with open(out, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
# The history keeps every run; columns added over time are left empty in older rows.
old_rows = list(csv.DictReader(open(history))) if os.path.exists(history) else []
fields = list(rows[0].keys())
for r in old_rows:
    fields += [k for k in r if k not in fields]
with open(history, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields, restval="")
    w.writeheader()
    w.writerows(old_rows + rows)
for r in rows:
    print(f"{r['case']:8s} {r['variant']:8s} {r['isa']:6s} threads={r['threads']} demdfn={r['demdfn_particle_steps_per_s']} "
          f"lammps(1t)={r['lammps_particle_steps_per_s_1thread']} ratio/core={r['ratio_per_core']} "
          f"paired={r['ratio_per_core_paired_median']} ({r['ratio_per_core_paired_range']}) "
          f"speedup={r['speedup_vs_1thread']} paired={r['speedup_paired_median']} ({r['speedup_paired_range']}) "
          f"load={r['load_1min_median']} (max {r['load_1min_max']})")
PY
