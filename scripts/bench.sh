#!/usr/bin/env bash
# Builds and runs the benchmark programs; their output goes to build/bench-results/.
# TEACHSHOW_BENCH_LOG_ROWS sets the size of the sensor log benchmark (default 20 million rows, a year).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
mkdir -p build/bench-results
for b in build/bench/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name"
  "$b" --benchmark_out="build/bench-results/$name.json" --benchmark_out_format=json | tee "build/bench-results/$name.txt"
done
