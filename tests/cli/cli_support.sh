# Sourced by the CLI test scripts of this folder: a scratch folder $work,
# removed at exit, and the checks each script counts. A script ends with
#   echo "$passed passed, $failed failed"; [[ $failed -eq 0 ]]
# A script that sets its own EXIT trap calls cleanup_work in it.
work=$(mktemp -d)
cleanup_work() {  # drops the databases of postgres_database, removes $work
  if [[ -s $work/.postgres_databases ]]; then
    while read -r database; do
      psql -q "$VAKHUM_TEST_POSTGRES" -c "DROP DATABASE IF EXISTS $database WITH (FORCE)" >/dev/null 2>&1
    done <"$work/.postgres_databases"
  fi
  rm -rf "$work"
}
trap cleanup_work EXIT
passed=0
failed=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $name" >&2; fi
}
contains() { grep -qF -- "$2" <<<"$1"; }
exits() {  # exits CODE COMMAND...: the command exits with CODE
  local code=$1
  shift
  "$@" >"$work/stdout" 2>"$work/stderr"
  local got=$?
  [[ $got -eq $code ]] || { echo "exit $got, expected $code: $*" >&2; cat "$work/stderr" >&2; return 1; }
}
magic() {  # magic FILE N: the first N bytes of FILE in hex ("89504e47..." for a PNG)
  head -c "$2" "$1" | od -An -tx1 | tr -d ' \n'
}

# PostgreSQL, for the PostgreSQL catalog (docs/deployment.md): the cluster is
# $VAKHUM_TEST_POSTGRES (scripts/test.sh starts a throwaway one).
# require_postgres: exits 77 (CTest's skip, SKIP_RETURN_CODE) without it,
# or fails the script when CI=true.
require_postgres() {
  [[ -n ${VAKHUM_TEST_POSTGRES:-} ]] && return 0
  if [[ ${CI:-} == true ]]; then
    echo "FAILED: CI=true and VAKHUM_TEST_POSTGRES is not set (scripts/test.sh starts a PostgreSQL cluster)" >&2
    exit 1
  fi
  echo "skipped: VAKHUM_TEST_POSTGRES is not set (scripts/test.sh starts a PostgreSQL cluster)"
  exit 77
}
# require_python_modules MODULE...: /usr/bin/python3 imports every MODULE, or
# the script exits 77 (CTest's skip, SKIP_RETURN_CODE), or fails when CI=true.
require_python_modules() {
  local list
  list=$(IFS=,; echo "$*")
  /usr/bin/python3 -c "import $list" 2>/dev/null && return 0
  if [[ ${CI:-} == true ]]; then echo "FAILED: CI=true and /usr/bin/python3 lacks one of: $*" >&2; exit 1; fi
  echo "skipped: /usr/bin/python3 lacks one of: $*"
  exit 77
}
# postgres_database NAME: creates a database of its own in the cluster,
# dropped at exit, and prints its URL, as --catalog takes it:
#   catalog=$(postgres_database serve)
postgres_database() {
  local database="vakhum_cli_$1_$$_$RANDOM"
  psql -q "$VAKHUM_TEST_POSTGRES" -c "CREATE DATABASE $database" >/dev/null || return 1
  echo "$database" >>"$work/.postgres_databases"
  local cluster=$VAKHUM_TEST_POSTGRES
  if [[ $cluster != *://* ]]; then
    echo "$cluster dbname=$database"
    return
  fi
  local scheme=${cluster%%://*} rest=${cluster#*://} query=""
  if [[ $rest == *\?* ]]; then query="?${rest#*\?}"; rest=${rest%%\?*}; fi
  echo "$scheme://${rest%%/*}/$database$query"
}
