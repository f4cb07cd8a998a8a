#!/usr/bin/env bash
# Instructions per call of each step kernel (solver/kernels/step_kernels.hpp: bond, contact,
# gather, motion) of one or more builds of demdfn_bench, on the kernel paths valgrind runs
# (portable, avx2: valgrind has no AVX-512), counted by callgrind (inclusive, so a kernel's
# count holds what it calls). A count does not depend on the machine's load, so builds
# compare exactly; calls per step are the same for every build (the thread ranges' chunks).
# Writes $DEMDFN_CALLGRIND_OUT (default bench/results/callgrind_kernels.csv).
# Usage: bench/callgrind_kernels.sh BENCH [BENCH ...]
#   DEMDFN_BENCH_PATHS (default "avx2"), DEMDFN_BENCH_FILTER (default 'BM_PaperModelBonded/1/')
set -euo pipefail
[ $# -ge 1 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "valgrind not found: apt-get install valgrind" >&2; exit 1; }
bins=()
for bin in "$@"; do bins+=("$(realpath "$bin")"); done
cd "$(dirname "$0")/.."
out=${DEMDFN_CALLGRIND_OUT:-bench/results/callgrind_kernels.csv}
filter=${DEMDFN_BENCH_FILTER:-'BM_PaperModelBonded/1/'}
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "build,path,benchmark,kernel,calls,instructions,instructions_per_call" >"$out"
n=0
for bin in "${bins[@]}"; do
  n=$((n + 1))
  for p in ${DEMDFN_BENCH_PATHS:-avx2}; do
    echo "build $n ($bin): $p path under callgrind ..." >&2
    DEMDFN_ISA=$p valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$n.$p" \
      "$bin" --benchmark_filter="$filter" >/dev/null 2>"$tmp/log.$n.$p" ||
      { cat "$tmp/log.$n.$p" >&2; exit 1; }
    python3 - "$tmp/cg.$n.$p" "$bin" "$p" "$filter" >>"$out" <<'PY'
import re, sys
path_file, build, path, bench = sys.argv[1:5]
names, current, pending = {}, None, None
calls = {}
for line in open(path_file):
    m = re.match(r"c?fn=\((\d+)\)(?: (.*))?", line)
    if m:
        if m.group(2):
            names[m.group(1)] = m.group(2).strip()
        if line.startswith("cfn="):
            current = names[m.group(1)]
        continue
    m = re.match(r"calls=(\d+)", line)
    if m:
        pending = (current, int(m.group(1)))
        continue
    if pending:  # the line after calls=: position, then inclusive cost (Ir)
        fields = line.split()
        name, count = pending
        total = calls.setdefault(name, [0, 0])
        total[0] += count
        total[1] += int(fields[1])
        pending = None
for kernel in ("bond", "contact", "gather", "motion"):
    prefix = f"demdfn::{path}::{kernel}_kernel("
    hits = [(n, c) for n, c in calls.items() if n.startswith(prefix)]
    count = sum(c[0] for _, c in hits)
    instr = sum(c[1] for _, c in hits)
    per = instr / count if count else 0.0
    print(f"{build},{path},{bench},{kernel},{count},{instr},{per:.1f}")
if not any(c[0] for n, c in calls.items() if n.startswith(f"demdfn::{path}::")):
    sys.exit(f"no call of a demdfn::{path} kernel: did the filter '{bench}' match a benchmark?")
PY
  done
done
column -s, -t "$out" >&2
