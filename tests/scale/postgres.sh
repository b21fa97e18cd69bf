# Sourced by the scale test and the benchmark: a throw-away PostgreSQL (Debian's package) in a
# temporary data directory, run as an unprivileged user (PostgreSQL refuses root), on loopback.
#   pg_start DIR PORT   initdb + start; sets PG_URI (database "hexaglide", trust auth on loopback)
#   pg_restart          fast restart (connections are cut), waits until it accepts them again
#   pg_stop             fast stop (only the postmaster this started)
PG_BIN="$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)"
if [ -z "$PG_BIN" ]; then
  echo "postgres.sh: Debian's postgresql is not installed (scripts/install-deps.sh installs it)" >&2
  return 1
fi

pg_free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}

# As root: the system user "postgres" of the package, else one made for this (hexaglide-pg).
pg_as() {
  if [ "$(id -u)" -ne 0 ]; then "$@"; return; fi
  runuser -u "$PG_RUN_USER" -- "$@"
}

pg_start() {
  PG_DIR="$1"
  PG_PORT="$2"
  PG_RUN_USER="$(id -un)"
  if [ "$(id -u)" -eq 0 ]; then
    PG_RUN_USER=postgres
    if ! id -u postgres >/dev/null 2>&1; then
      PG_RUN_USER=hexaglide-pg
      id -u "$PG_RUN_USER" >/dev/null 2>&1 || useradd --system --no-create-home --shell /usr/sbin/nologin "$PG_RUN_USER"
    fi
  fi
  mkdir -p "$PG_DIR"
  if [ "$(id -u)" -eq 0 ]; then
    chown "$PG_RUN_USER" "$PG_DIR"
    chmod o+x "$(dirname "$PG_DIR")"  # the caller's own temporary directory: let that user reach PG_DIR
  fi
  pg_as "$PG_BIN/initdb" -D "$PG_DIR/data" -A trust -U hexaglide -E UTF8 --no-sync >"$PG_DIR/initdb.log" 2>&1 ||
    { cat "$PG_DIR/initdb.log" >&2; return 1; }
  pg_as "$PG_BIN/pg_ctl" -D "$PG_DIR/data" -l "$PG_DIR/postgres.log" -w -t 60 \
    -o "-c listen_addresses=127.0.0.1 -p $PG_PORT -k $PG_DIR -c fsync=off -c max_connections=100" start >/dev/null ||
    { cat "$PG_DIR/postgres.log" >&2; return 1; }
  pg_as "$PG_BIN/createdb" -h 127.0.0.1 -p "$PG_PORT" -U hexaglide hexaglide
  PG_URI="postgresql://hexaglide@127.0.0.1:$PG_PORT/hexaglide"
}

pg_restart() {
  pg_as "$PG_BIN/pg_ctl" -D "$PG_DIR/data" -m fast -w -t 60 restart >/dev/null
}

pg_stop() {
  [ -n "${PG_DIR:-}" ] && [ -f "$PG_DIR/data/postmaster.pid" ] &&
    pg_as "$PG_BIN/pg_ctl" -D "$PG_DIR/data" -m fast -w -t 60 stop >/dev/null 2>&1
  return 0
}

pg_sql() {
  pg_as "$PG_BIN/psql" -h 127.0.0.1 -p "$PG_PORT" -U hexaglide -d hexaglide -At -c "$1"
}
