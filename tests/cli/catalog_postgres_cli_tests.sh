#!/usr/bin/env bash
# The PostgreSQL catalog driven as a user drives it (docs/deployment.md), in
# a database of its own in the $VAKHUM_TEST_POSTGRES cluster: `db` commands
# with --catalog postgresql://..., the same answers as the SQLite catalog of
# the same tree (the embedded default, the reference here), several
# processes on one catalog (readers while one indexes, two indexers at
# once), and two `vakhum serve` processes sharing it. $VAKHUM is the binary.
# Exits 77 (skipped) without a cluster, fails without one when CI=true.
# Prints "N passed, N failed".
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits, postgres_database
source "$(dirname "${BASH_SOURCE[0]}")/small_tree.sh"   # make_small_tree
require_postgres
example="$(dirname "$0")/../../data/example/vakhum_example-walking.pgd"
root="$work/vakhum"
make_small_tree "$root" "$work/stage" "$example"
catalog=$(postgres_database db)
check "a database of its own in the cluster" test -n "$catalog"

# db index into PostgreSQL: nothing written into the tree; the same entries
# as the SQLite catalog of the same tree.
out=$("$VAKHUM" db index "$root" --catalog "$catalog" --quiet)
check "db index --catalog postgresql://: exit 0" test $? -eq 0
check "db index --catalog postgresql://: 4 entries read" contains "$out" "4 entries in $catalog: 4 read, 0 unchanged"
check "db index --catalog postgresql:// writes nothing into the tree" test ! -e "$root/.vakhum"
out=$("$VAKHUM" db index "$root" --catalog "$catalog" --quiet --json)
check "db index again reads nothing" /usr/bin/python3 -c "
import json, sys; d = json.loads(sys.argv[1]); sys.exit(0 if d['read'] == 0 and d['unchanged'] == 4 else 1)" "$out"
"$VAKHUM" db index "$root" --quiet >/dev/null  # the SQLite reference, ROOT/.vakhum/catalog.sqlite
same_answers() {  # same_answers ARGS...: db ls --json ARGS on both catalogs, entry for entry
  local pg lite
  pg=$("$VAKHUM" db ls "$root" --catalog "$catalog" --json "$@") || return 1
  lite=$("$VAKHUM" db ls "$root" --json "$@") || return 1
  /usr/bin/python3 -c "
import json, sys
pg, lite = json.loads(sys.argv[1]), json.loads(sys.argv[2])
assert pg == lite, (pg, lite)
assert len(pg) > 0 or sys.argv[3] == 'none', 'nothing found'
" "$pg" "$lite" "${expect:-some}"
}
check "db ls: the same entries as SQLite's" same_answers
check "db ls --subject subj006 --kind mesh --side r: the same" same_answers --subject subj006 --kind mesh --side r
check "db ls --query jump: the same" same_answers --query jump
check "db ls --query 'femu*': the same" same_answers --query 'femu*'
check "db ls --query 'femur right': the same" same_answers --query 'femur right'
check "db ls --query 'alignment OR jump': the same" same_answers --query 'alignment OR jump'
expect=none check "db ls --query 'femur left': nothing on both" same_answers --query 'femur left'
out=$("$VAKHUM" db ls "$root" --catalog "$catalog" --query jump)
check "db ls --query jump finds the registered jump" contains "$out" "smoothed/vakhum_subj006-025jump.pgd"
out=$("$VAKHUM" db show "$root" DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl --catalog "$catalog" --json)
check "db show --catalog postgresql://: the femur's figures" /usr/bin/python3 -c "
import json, sys; e = json.loads(sys.argv[1]); assert e['figures']['facets'] == 4 and e['bone'] == 'femur', e" "$out"
"$VAKHUM" db check "$root" --catalog "$catalog" --quiet
check "db check --catalog postgresql:// of a clean tree: exit 0" test $? -eq 0

# Errors: no such database, not a catalog, an FTS5-only query; no password shown.
socket_url=${catalog%/*}
out=$("$VAKHUM" db ls "$root" --catalog "${socket_url/postgres@/postgres:s3cret@}/no_such_database" 2>&1)
check "db ls on no such database: exit 4" test $? -eq 4
check "db ls on no such database says so" contains "$out" 'database "no_such_database" does not exist'
check "db ls on no such database hides the password" bash -c "! grep -q s3cret <<<'$out'"
blank=$(postgres_database blank)
out=$("$VAKHUM" db ls "$root" --catalog "$blank" 2>&1)
check "db ls on an empty database: exit 4, not a vakhum catalog" \
  bash -c "[[ \$1 == *'not a vakhum catalog (run \`vakhum db index\` first)'* ]]" _ "$out"
out=$("$VAKHUM" db ls "$root" --catalog "$catalog" --query 'path:femur' 2>&1)
check "db ls --query path:femur: exit 4 (SQLite FTS5 only)" \
  bash -c "[[ \$1 == *'column filters (path:...) are SQLite FTS5 only'* ]]" _ "$out"

# Two processes read at once: the same answers.
"$VAKHUM" db ls "$root" --catalog "$catalog" --json >"$work/ls1" &
first=$!
"$VAKHUM" db ls "$root" --catalog "$catalog" --json >"$work/ls2" &
second=$!
wait $first && wait $second
check "two db ls at once: both succeed with the same answer" cmp -s "$work/ls1" "$work/ls2"

# Readers while one indexes: 1500 files more; every answer a reader gets is
# the catalog before the run (4 entries) or after it (1504), never between.
for i in $(seq 1500); do
  folder="$root/DATA/vakhum_landmarks/subject$((100 + i / 500))"
  [[ -d $folder ]] || mkdir -p "$folder"
  echo "a note $i" >"$folder/note$i.txt"
done
"$VAKHUM" db index "$root" --catalog "$catalog" --quiet >"$work/index.out" &
indexer=$!
reader() {  # reader OUT: entry counts, one a line, while the indexer runs (and once after)
  local finished=0
  while ((!finished)); do
    kill -0 $indexer 2>/dev/null || finished=1  # before the query: the last one starts after the run
    "$VAKHUM" db ls "$root" --catalog "$catalog" | wc -l >>"$1"
  done
}
reader "$work/counts1" &
reader1=$!
reader "$work/counts2" &
reader2=$!
wait $indexer
check "db index beside two readers: exit 0" test $? -eq 0
wait $reader1 $reader2
check "every reader's answer is the catalog before or after the run" \
  bash -c "! grep -qvxE '4|1504' '$work/counts1' '$work/counts2'"
check "the readers read (at least twice each)" \
  test "$(wc -l <"$work/counts1")" -ge 2 -a "$(wc -l <"$work/counts2")" -ge 2
check "the last answers are the new catalog" test "$(tail -1 "$work/counts1")" = 1504

# Two indexers at once on one catalog: they queue, both succeed, the catalog
# is whole and matches the tree.
rm "$root"/DATA/vakhum_landmarks/subject101/note5*.txt  # 100 files gone: 1404 entries
"$VAKHUM" db index "$root" --catalog "$catalog" --quiet >/dev/null &
first=$!
"$VAKHUM" db index "$root" --catalog "$catalog" --quiet >/dev/null &
second=$!
wait $first
check "the first of two indexers at once: exit 0" test $? -eq 0
wait $second
check "the second of two indexers at once: exit 0" test $? -eq 0
check "after two indexers: 1404 entries" test "$("$VAKHUM" db ls "$root" --catalog "$catalog" | wc -l)" -eq 1404
"$VAKHUM" db check "$root" --catalog "$catalog" --quiet
check "after two indexers: db check finds nothing wrong" test $? -eq 0

# Two `vakhum serve` processes share the catalog (no index of their own):
# the same answers, and both see the next index run without a restart.
start_server() {  # start_server OUT: a server on a free port; prints its URL once it listens
  "$VAKHUM" serve "$root" --catalog "$catalog" --no-index --port 0 --threads 2 --quiet >"$1" 2>&1 &
  servers+=($!)
  for _ in $(seq 100); do grep -q "http://" "$1" && break; sleep 0.1; done
  grep -o 'http://[^ ]*' "$1" | sed 's,/$,,'
}
servers=()
trap 'kill "${servers[@]}" 2>/dev/null; cleanup_work' EXIT
url1=$(start_server "$work/serve1.out")
url2=$(start_server "$work/serve2.out")
check "two servers listen" test -n "$url1" -a -n "$url2" -a "$url1" != "$url2"
search() { curl -s "$1/api/entries?q=$2" | /usr/bin/python3 -c "import json, sys; print(sorted(e['path'] for e in json.load(sys.stdin)))"; }
jump1=$(search "$url1" jump)
jump2=$(search "$url2" jump)
check "serve 1: q=jump finds vakhum_subj006-025jump.pgd" contains "$jump1" "smoothed/vakhum_subj006-025jump.pgd"
check "serve 2 answers q=jump as serve 1" test "$jump1" = "$jump2"
mkdir -p "$root/DATA/vakhum_pgd_invivo"
cp "$example" "$root/DATA/vakhum_pgd_invivo/vakhum_subj006_cycling1.pgd"
"$VAKHUM" db index "$root" --catalog "$catalog" --quiet >/dev/null
check "serve 1 sees the new trial without a restart" contains "$(search "$url1" cycling)" "vakhum_subj006_cycling1.pgd"
check "serve 2 sees it too" contains "$(search "$url2" cycling)" "vakhum_subj006_cycling1.pgd"
id=$(curl -s "$url2/api/entries?q=cycling" | /usr/bin/python3 -c "import json, sys; print(json.load(sys.stdin)[0]['id'])")
check "serve 1 serves the file of an id serve 2 gave" cmp -s <(curl -s "$url1/api/entries/$id/file") "$example"


# A role that may only read: it lists and serves, and cannot index.
psql -q "$catalog" -c "CREATE ROLE vakhum_cli_reader_$$ LOGIN; GRANT SELECT ON ALL TABLES IN SCHEMA public TO vakhum_cli_reader_$$" >/dev/null
reader_url=${catalog/postgres@/vakhum_cli_reader_$$@}
out=$("$VAKHUM" db ls "$root" --catalog "$reader_url" --query cycling)
check "a read-only role lists the catalog" contains "$out" "vakhum_subj006_cycling1.pgd"
out=$("$VAKHUM" db index "$root" --catalog "$reader_url" --quiet 2>&1)
check "a read-only role cannot index: exit 4" test $? -eq 4
check "a read-only role cannot index: permission denied" contains "$out" "permission denied"

# The catalog's server gone (its database dropped under the servers): 503,
# so that a load balancer asks another replica.
psql -q "$VAKHUM_TEST_POSTGRES" -c "DROP DATABASE ${catalog##*/} WITH (FORCE)" >/dev/null
code=$(curl -s -o "$work/gone.json" -w '%{http_code}' "$url1/api/entries?q=jump")
check "the catalog gone: 503" test "$code" = 503
check "the catalog gone: the error says it cannot be reached" contains "$(cat "$work/gone.json")" "cannot reach the PostgreSQL catalog"
psql -q "$VAKHUM_TEST_POSTGRES" -c "DROP ROLE vakhum_cli_reader_$$" >/dev/null

echo "$passed passed, $failed failed"
test "$failed" -eq 0
