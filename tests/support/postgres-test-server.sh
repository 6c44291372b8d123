#!/usr/bin/env bash
# A throw-away PostgreSQL 15 server on loopback for the tests (issue 6): its own cluster in a
# directory, listening on 127.0.0.1 only (and a Unix socket inside that directory), trust
# authentication for the loopback user, one database `argus_test`.
#
#   postgres-test-server.sh start DIR [PORT]   init (if needed) and start; prints the URL
#   postgres-test-server.sh stop DIR           fast shutdown
#   postgres-test-server.sh restart DIR        stop and start again (for reconnection tests)
#
# PostgreSQL refuses to run as root: as root, the cluster belongs to the `postgres` system user
# that Debian's postgresql-15 package creates. Nothing here touches the system's own cluster.
set -euo pipefail

bindir=/usr/lib/postgresql/15/bin
command=${1:?usage: postgres-test-server.sh start|stop|restart DIR [PORT]}
dir=${2:?usage: postgres-test-server.sh start|stop|restart DIR [PORT]}
# Ports: 25432 by default, and tests that need a private server of their own take 25433 and
# 25434. They are below Linux's ephemeral range (32768-60999), so no outgoing loopback connection
# can hold the port as its local one while a server binds it or binds it again after a restart.
# That happened once at 55434: "could not bind IPv4 address: Address already in use".
port=${3:-25432}

as_owner() {
  if [ "$(id -u)" = 0 ]; then
    runuser -u postgres -- "$@"
  else
    "$@"
  fi
}

start() {
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  [ "$(id -u)" = 0 ] && chown postgres: "$dir"
  if [ ! -f "$dir/data/PG_VERSION" ]; then
    as_owner "$bindir/initdb" --pgdata="$dir/data" --username=argus --auth=trust \
      --encoding=UTF8 --locale=C.UTF-8 --no-sync >"$dir/initdb.log" 2>&1 ||
      { cat "$dir/initdb.log" >&2; exit 1; }
  fi
  if ! as_owner "$bindir/pg_ctl" --pgdata="$dir/data" status >/dev/null 2>&1; then
    # initdb --no-sync only skips syncing the fresh cluster files; the server keeps fsync on,
    # which the durability tests mean.
    as_owner "$bindir/pg_ctl" --pgdata="$dir/data" --log="$dir/server.log" --wait \
      --options="-c listen_addresses=127.0.0.1 -p $port -k $dir" start >/dev/null ||
      { cat "$dir/server.log" >&2; exit 1; }
  fi
  if ! as_owner "$bindir/psql" -h 127.0.0.1 -p "$port" -U argus -d postgres -tAc \
    "SELECT 1 FROM pg_database WHERE datname = 'argus_test'" | grep -q 1; then
    as_owner "$bindir/createdb" -h 127.0.0.1 -p "$port" -U argus argus_test
  fi
  echo "postgresql://argus@127.0.0.1:$port/argus_test"
}

stop() {
  if [ -f "$dir/data/PG_VERSION" ]; then
    as_owner "$bindir/pg_ctl" --pgdata="$dir/data" --mode=fast --wait stop >/dev/null 2>&1 || true
  fi
}

case "$command" in
  start) start ;;
  stop) stop ;;
  restart) stop; start ;;
  *) echo "unknown command '$command' (start|stop|restart)" >&2; exit 2 ;;
esac
