#!/bin/sh
# Builds the release preset and runs the DFN insertion benchmark; the results (Google
# Benchmark CSV: one row per benchmark and thread count, with counters for the timing
# breakdown) go to bench/results/dfn_insert.csv.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cmake --preset release -G Ninja >/dev/null
cmake --build --preset release --target demdfn_bench_dfn
mkdir -p bench/results
build/release/bench/demdfn_bench_dfn --benchmark_format=csv "$@" > bench/results/dfn_insert.csv.tmp
mv bench/results/dfn_insert.csv.tmp bench/results/dfn_insert.csv
cat bench/results/dfn_insert.csv
