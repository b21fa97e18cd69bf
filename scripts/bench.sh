#!/usr/bin/env bash
# Builds and runs the benchmarks with repetitions; prints the median rows (see docs/performance.md).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
for b in kinematics_bench study_bench motion_bench optimizer_bench; do
  ./build/bench/$b --benchmark_repetitions="${REPETITIONS:-10}" --benchmark_report_aggregates_only=true \
    | grep -E '^(Run on|Benchmark|BM_.*_median)'
done
