#!/usr/bin/env bash
# The scale test (issue 16), run by scripts/run-tests.sh: a temporary PostgreSQL (Debian's
# package, as an unprivileged user, loopback only), the job-store unit tests against it, then
# scale_test.py: 2 API replicas + 3 workers, 200 jobs, a worker killed, the database restarted.
# usage: tests/scale/run.sh BUILD_DIR   (default: build)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../../build}" && pwd)"
source "$here/postgres.sh"
work="$(mktemp -d /tmp/hexaglide-scale-pg.XXXXXX)"
cleanup() {
  pg_stop
  rm -rf "$work"
}
trap cleanup EXIT
pg_start "$work/pg" "$(pg_free_port)"
echo "scale: PostgreSQL $("$PG_BIN/postgres" --version | awk '{print $3}') on 127.0.0.1:$PG_PORT (data in $work/pg)"

# The store interface's unit tests, against PostgreSQL this time (a scratch database).
pg_as "$PG_BIN/createdb" -h 127.0.0.1 -p "$PG_PORT" -U hexaglide unit
HEXAGLIDE_TEST_POSTGRES_URI="postgresql://hexaglide@127.0.0.1:$PG_PORT/unit" \
  "$build/tests/job_store_test" --gtest_brief=1

PG_URI="$PG_URI" PSQL="$PG_BIN/psql" \
PG_RESTART="source '$here/postgres.sh'; PG_DIR='$PG_DIR'; PG_PORT='$PG_PORT'; PG_RUN_USER='$PG_RUN_USER'; pg_restart" \
  python3 "$here/scale_test.py" "$build/hexaglide"
