#!/usr/bin/env bash
# Wall time of `demdfn study paper` (quick and full) by route: the local queue of an older
# build (its order: the disc-shaped case 2 last), the local queue of this build (longest
# first by estimated cost), and the MPI runner at 1, 2 and 4 ranks of one thread each, as the
# local queue runs one thread per model (1 rank: one model at a time; 4 ranks oversubscribe
# a 2-core machine: no faster, the point is that the route costs nothing extra).
# Each run starts from an empty folder; the routes alternate within a round. Appends to
# bench/results/study_ranks.csv with the processor, its vector instructions and the load
# average at the start of each run (the machine may be shared).
#   bash bench/study_ranks.sh [demdfn] [older demdfn or -] [rounds quick] [rounds full]
# RANKS="2 4" picks the rank counts (default 1 2 4), LOCAL=0 leaves the local queue out.
set -euo pipefail
cd "$(dirname "$0")/.."
new=$(realpath "${1:-build/release/demdfn}")
old=${2:--}
[ "$old" = - ] || old=$(realpath "$old")
rounds_quick=${3:-3}
rounds_full=${4:-1}
results=bench/results/study_ranks.csv
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # for root, this script only

cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | xargs)
isa=$(grep -qw avx512f /proc/cpuinfo && echo AVX-512 || (grep -qw avx2 /proc/cpuinfo && echo AVX2 || echo x86-64))
[ -f "$results" ] ||
  echo "date,cpu,isa,cores,study,route,ranks,threads_per_rank,models,wall_seconds,load_at_start" > "$results"

# run STUDY ROUTE RANKS COMMAND...: times COMMAND (which writes into $work/s) and appends a row.
run() {
  local study=$1 route=$2 ranks=$3
  shift 3
  rm -rf "$work/s"
  local load start end
  load=$(cut -d' ' -f1 /proc/loadavg)
  start=$(date +%s.%N)
  "$@" > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
  end=$(date +%s.%N)
  local threads=1
  [ "$route" = mpi ] && threads=$(grep -o "[0-9]* OpenMP thread" "$work/log" | cut -d' ' -f1)
  local models
  models=$(python3 -c "import json; s=json.load(open('$work/s/summary.json')); print(sum(v['models'] for v in s['studies'].values()))")
  echo "$(date -u +%Y-%m-%dT%H:%M),$cpu,$isa,$(nproc),$study,$route,$ranks,$threads,$models,$(python3 -c "print(round($end-$start,1))"),$load" | tee -a "$results"
}

round() {
  local study=$1
  local flag=""
  [ "$study" = quick ] && flag="--quick"
  [ "$old" = - ] || run "$study" local-before 1 "$old" study paper $flag --out "$work/s"
  [ "${LOCAL:-1}" = 0 ] || run "$study" local-after 1 "$new" study paper $flag --out "$work/s"
  for ranks in ${RANKS:-1 2 4}; do
    run "$study" mpi "$ranks" mpirun --oversubscribe --bind-to none -n "$ranks" "$new" study paper $flag \
      --threads-per-rank 1 --out "$work/s"
  done
}

for _ in $(seq "$rounds_quick"); do round quick; done
for _ in $(seq "$rounds_full"); do round full; done
