#!/bin/sh
# Builds the release preset and runs the DFN insertion benchmark; the results (Google
# Benchmark CSV: one row per benchmark and thread count, real and process CPU time, with
# counters for the timing breakdown) go to bench/results/dfn_insert.csv, and the run's
# context (machine, load average) to bench/results/dfn_insert.context.txt.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cmake --preset release -G Ninja >/dev/null
cmake --build --preset release --target demdfn_bench_dfn
mkdir -p bench/results
build/release/bench/demdfn_bench_dfn --benchmark_format=csv "$@" \
  > bench/results/dfn_insert.csv.tmp 2> bench/results/dfn_insert.context.txt
mv bench/results/dfn_insert.csv.tmp bench/results/dfn_insert.csv
cat bench/results/dfn_insert.csv
