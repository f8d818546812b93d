#!/usr/bin/env bash
# A throwaway PostgreSQL cluster for the tests of the PostgreSQL catalog
# (docs/deployment.md): initdb into FOLDER, a server listening only on a Unix
# socket inside FOLDER (no TCP port), trust authentication (only FOLDER's
# owner, and root, can reach the socket), fsync off (nothing in it is kept).
#   scripts/postgres_cluster.sh start FOLDER   starts it; prints its URL
#   scripts/postgres_cluster.sh stop FOLDER    stops it (FOLDER is left to the caller)
# The URL names the `postgres` database as user `postgres`; tests create a
# database of their own in it (tests/test_support/postgres.h,
# tests/cli/cli_support.sh's postgres_database). PostgreSQL refuses to run
# as root, so as root the server runs as the `postgres` user (Debian's
# postgresql package makes it). The server's programs are found under
# /usr/lib/postgresql/*/bin (Debian keeps them off PATH), or in $VAKHUM_PG_BIN.
set -euo pipefail
command=${1:?usage: postgres_cluster.sh start|stop FOLDER}
folder=$(realpath "${2:?usage: postgres_cluster.sh start|stop FOLDER}")

bin=${VAKHUM_PG_BIN:-}
if [[ -z $bin ]]; then
  for candidate in /usr/lib/postgresql/15/bin /usr/lib/postgresql/*/bin; do
    if [[ -x $candidate/initdb ]]; then bin=$candidate; break; fi
  done
fi
if [[ -z $bin || ! -x $bin/initdb ]]; then
  echo "postgres_cluster.sh: no initdb (install Debian's postgresql, or set VAKHUM_PG_BIN)" >&2
  exit 1
fi

as_owner() {  # runs a server program as the cluster's owner
  if [[ $(id -u) -eq 0 ]]; then
    runuser -u postgres -- "$@"
  else
    "$@"
  fi
}

case $command in
  start)
    mkdir -p "$folder"
    if [[ $(id -u) -eq 0 ]]; then chown postgres: "$folder"; fi
    chmod 700 "$folder"
    as_owner "$bin/initdb" -D "$folder/data" -U postgres --auth=trust -E UTF8 --locale=C >"$folder/initdb.log" 2>&1 ||
      { cat "$folder/initdb.log" >&2; exit 1; }
    as_owner "$bin/pg_ctl" -D "$folder/data" -l "$folder/server.log" -w -t 60 \
      -o "-c listen_addresses='' -c unix_socket_directories='$folder' -c fsync=off -c synchronous_commit=off -c full_page_writes=off -c max_connections=200" \
      start >/dev/null || { cat "$folder/server.log" >&2; exit 1; }
    # The socket folder as the URL's host, percent-encoded.
    echo "postgresql://postgres@$(sed 's|/|%2F|g' <<<"$folder")/postgres"
    ;;
  stop)
    if [[ -f $folder/data/postmaster.pid ]]; then
      as_owner "$bin/pg_ctl" -D "$folder/data" -m immediate -w stop >/dev/null
    fi
    ;;
  *)
    echo "usage: postgres_cluster.sh start|stop FOLDER" >&2
    exit 2
    ;;
esac
