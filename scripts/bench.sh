#!/usr/bin/env bash
# Runs every benchmark program; CSV per program under bench/results/, named by machine.
set -euo pipefail
build=$1
machine=$(hostname -s 2>/dev/null || echo machine)
mkdir -p bench/results
for program in "$build"/bench/bench_*; do
  [ -x "$program" ] || continue
  name=$(basename "$program")
  echo "== $name =="
  "$program" --benchmark_out="bench/results/${name}-${machine}.csv" --benchmark_out_format=csv
done
echo "bench: CSV in bench/results/"
