#!/usr/bin/env bash
# Step throughput of demdfn beside LAMMPS (Debian package `lammps`) on the same 2D hex
# lattice of bonded disks, in the same invocation. Writes bench/results/step_throughput.csv.
# Usage: bench/compare_lammps.sh [build-dir]   (default build/release; needs lmp on PATH)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
ref=${DEMDFN_SHARED:-../shared}/bench/lammps_hex_bonds_gran.in
results=bench/results
mkdir -p "$results"
command -v lmp >/dev/null || { echo "lmp not found: apt-get install lammps" >&2; exit 1; }
[ -f "$ref" ] || { echo "LAMMPS reference input not found: $ref" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

lammps() {  # nx ny nsteps -> "atoms particle_steps_per_s"
  OMP_NUM_THREADS=1 lmp -in "$ref" -log none -screen "$tmp/lmp.txt" -var nx "$1" -var ny "$2" -var nsteps "$3" >/dev/null
  python3 - "$tmp/lmp.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
t, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3))
print(atoms, steps * atoms / t)
PY
}

echo "running LAMMPS (1 thread) ..." >&2
read -r lmp_small_n lmp_small_rate < <(lammps 100 58 4000)
read -r lmp_large_n lmp_large_rate < <(lammps 1000 578 100)
echo "running demdfn ..." >&2
"$build/bench/demdfn_bench" --benchmark_format=json --benchmark_out="$tmp/demdfn.json" \
  --benchmark_out_format=json >/dev/null

python3 - "$tmp/demdfn.json" "$results/step_throughput.csv" "$lmp_small_n" "$lmp_small_rate" \
  "$lmp_large_n" "$lmp_large_rate" <<'PY'
import csv, datetime, json, os, platform, sys
data = json.load(open(sys.argv[1]))
out = sys.argv[2]
lmp = {"paper": (int(sys.argv[3]), float(sys.argv[4])), "million": (int(sys.argv[5]), float(sys.argv[6]))}
cpu = "unknown"
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip(); break
except OSError:
    pass
rows = []
for b in data["benchmarks"]:
    name = b["name"].split("/")[0].replace("BM_", "")
    size = "paper" if name.startswith("PaperModel") else "million"
    variant = "bonded" if name.endswith("Bonded") else "contacts"
    rate = b["particle_steps_per_s"]
    lmp_n, lmp_rate = lmp[size]
    rows.append({
        "date": datetime.date.today().isoformat(), "cpu": cpu, "cores": os.cpu_count(),
        "case": size, "variant": variant, "particles": int(b["particles"]),
        "threads": int(b["threads"]), "demdfn_particle_steps_per_s": f"{rate:.4g}",
        "lammps_particles": lmp_n, "lammps_particle_steps_per_s_1thread": f"{lmp_rate:.4g}",
        "ratio_per_core": f"{rate / b['threads'] / lmp_rate:.3g}",
        "ratio_vs_lammps_1thread": f"{rate / lmp_rate:.3g}",
    })
new = not os.path.exists(out)
with open(out, "a", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    if new:
        w.writeheader()
    w.writerows(rows)
for r in rows:
    print(f"{r['case']:8s} {r['variant']:8s} threads={r['threads']} demdfn={r['demdfn_particle_steps_per_s']} "
          f"lammps(1t)={r['lammps_particle_steps_per_s_1thread']} ratio/core={r['ratio_per_core']}")
PY
