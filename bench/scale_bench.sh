#!/usr/bin/env bash
# Throughput of a 2,000-candidate evaluation with 1 and 2 workers (one thread each) on a temporary
# PostgreSQL job store (issue 16; figures in docs/performance.md). One command on a fresh
# checkout: installs the Debian packages if missing, builds `hexaglide` (Release) into build/
# (or HEXAGLIDE_BUILD_DIR; nothing to do if up to date), runs once and prints the figures: a line
# per worker count, docs/performance.md's table rows, the cores and the load average before and
# after, and a JSON summary.
# usage: bench/scale_bench.sh [scale_bench.py options: --candidates 2000 --shard 50 --samples 500
#                              --workers 1,2]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${HEXAGLIDE_BUILD_DIR:-build}"
./scripts/install-deps.sh  # the compiler and PostgreSQL's server (the temporary job store)
[ -f "$build/build.ninja" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target hexaglide -j "${HEXAGLIDE_JOBS:-2}" >/dev/null  # nothing to do if up to date
source tests/scale/postgres.sh
work="$(mktemp -d /tmp/hexaglide-scale-bench-pg.XXXXXX)"
trap 'pg_stop; rm -rf "$work"' EXIT
pg_start "$work/pg" "$(pg_free_port)"
python3 bench/scale_bench.py "$build/hexaglide" "$PG_URI" "$PG_BIN/psql" "$@"
