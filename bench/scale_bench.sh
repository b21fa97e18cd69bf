#!/usr/bin/env bash
# Throughput of a 2,000-candidate evaluation with 1 and 2 workers (one thread each) on a temporary
# PostgreSQL job store (issue 16; figures in docs/performance.md). Run it once, not in a loop.
# usage: bench/scale_bench.sh [scale_bench.py options, e.g. --candidates 200]
set -euo pipefail
cd "$(dirname "$0")/.."
source tests/scale/postgres.sh
work="$(mktemp -d /tmp/hexaglide-scale-bench-pg.XXXXXX)"
trap 'pg_stop; rm -rf "$work"' EXIT
pg_start "$work/pg" "$(pg_free_port)"
python3 bench/scale_bench.py build/hexaglide "$PG_URI" "$PG_BIN/psql" "$@"
