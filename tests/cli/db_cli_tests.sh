#!/usr/bin/env bash
# `vakhum db` and archive paths, driven as a user drives them, on a small
# VAKHUM tree built here (guide chapter I). $VAKHUM is the binary.
# Prints "N passed, N failed" and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
example="$(dirname "$0")/../../data/example/vakhum_example-walking.pgd"

source "$(dirname "${BASH_SOURCE[0]}")/small_tree.sh"  # make_small_tree
root="$work/vakhum"
make_small_tree "$root" "$work/stage" "$example"

# db index: a summary per section, exit 0
out=$("$VAKHUM" db index "$root" --quiet)
check "db index exits 0" test $? -eq 0
check "db index: 4 entries, all read" contains "$out" "4 entries in $root/.vakhum/catalog.sqlite: 4 read, 0 unchanged, 0 removed, 0 with problems"
check "db index: the stl section has one mesh" grep -qE '^vakhum_stl +1 +0  mesh 1$' <<<"$out"
out=$("$VAKHUM" db index "$root" --quiet --json)
check "db index again reads nothing" python3 -c "import json,sys; d=json.loads(sys.argv[1]); sys.exit(0 if d['read']==0 and d['unchanged']==4 else 1)" "$out"

# db ls: filters in the names' spellings; --json entry objects
member="DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl"
out=$("$VAKHUM" db ls "$root" --subject subj006 --kind mesh --side r)
check "db ls --subject subj006 --kind mesh --side r lists the femur" contains "$out" "$member"
check "db ls lists one line" test "$(grep -c . <<<"$out")" -eq 1
out=$("$VAKHUM" db ls "$root" --query jump --json)
check "db ls --query jump finds the registered jump" python3 -c "
import json, sys
e = json.loads(sys.argv[1])
assert len(e) == 1, e
e = e[0]
assert e['path'].endswith('smoothed/vakhum_subj006-025jump.pgd'), e['path']
assert (e['subject'], e['registered_to'], e['task'], e['smoothed']) == ('subject006', 'subject025', 'jump', True), e
assert e['kind'] == 'pgd' and e['figures']['frames'] == 174 and e['level'] is None
" "$out"
out=$("$VAKHUM" db ls "$root" --side up 2>&1)
check "db ls --side up: exit 2" test $? -eq 2
check "db ls --side up says what is expected" contains "$out" "expected right, left, r or l"

# db show: the figures of the tetrahedron written above; sha256 as sha256sum gives it
out=$("$VAKHUM" db show "$root" "$member" --json)
sha=$(sha256sum "$work/stage/stl/femur_r.stl" | cut -d' ' -f1)
check "db show: mesh, 4 facets, bounding box, sha256" python3 -c "
import json, sys
e = json.loads(sys.argv[1])
assert e['kind'] == 'mesh' and e['format'] == 'stl', e
assert e['figures']['facets'] == 4 and e['figures']['vertices'] == 4, e['figures']
assert e['figures']['bounding_box'] == {'min': [0, 0, 0], 'max': [10, 20, 30]}, e['figures']
assert e['sha256'] == sys.argv[2], e['sha256']
assert (e['bone'], e['side'], e['resolution']) == ('femur', 'right', 'full'), e
" "$out" "$sha"
out=$("$VAKHUM" db show "$root" DATA/nothing.stl 2>&1)
check "db show of an unknown entry: exit 4" test $? -eq 4
check "db show of an unknown entry names it" contains "$out" "vakhum: error: $root: no catalog entry 'DATA/nothing.stl'"

# db get: the member, byte for byte, into a plain file; never into an archive
"$VAKHUM" db get "$root" "$member" -o "$work/femur_r.stl" --quiet
check "db get writes the member byte for byte" cmp -s "$work/femur_r.stl" "$work/stage/stl/femur_r.stl"
out=$("$VAKHUM" db get "$root" "$member" -o "$root/DATA/vakhum_stl/subj006_femur_r_full.zip/copy.stl" 2>&1)
check "db get into an archive fails" test $? -ne 0
check "db get into an archive says so" contains "$out" "cannot write into a zip archive"

# the member read in place by another command equals the loose file
in_place=$("$VAKHUM" mesh info "$root/$member" --json | python3 -c "import json,sys; d=json.load(sys.stdin); d.pop('file'); print(json.dumps(d, sort_keys=True))")
loose=$("$VAKHUM" mesh info "$work/stage/stl/femur_r.stl" --json | python3 -c "import json,sys; d=json.load(sys.stdin); d.pop('file'); print(json.dumps(d, sort_keys=True))")
check "mesh info in place equals loose" test "$in_place" = "$loose"

# db check: clean, then a changed file and an unindexed one: exit 4, each listed
"$VAKHUM" db check "$root" --quiet >/dev/null
check "db check of a clean tree: exit 0" test $? -eq 0
printf '%%PDF-1.4\n%%a guidE\n' >"$root/DOC/VAKHUM-0-How-To-Use.pdf"
printf '%%PDF-1.4\n' >"$root/DOC/VAKHUM-1-Data_Collection_Procedure.pdf"
out=$("$VAKHUM" db check "$root" --quiet 2>&1)
check "db check with problems: exit 4" test $? -eq 4
check "db check lists the changed file" contains "$out" "DOC/VAKHUM-0-How-To-Use.pdf: changed since the index"
check "db check lists the unindexed file" contains "$out" "DOC/VAKHUM-1-Data_Collection_Procedure.pdf: not in the catalog"
check "db check counts them" contains "$out" "vakhum: error: $root: 2 problems in the catalog"

# an unreadable archive is a problem of the index, which still exits 0
printf 'PK\003\004 cut short' >"$root/DATA/vakhum_stl/subj006_tibia_r_full.zip"
out=$("$VAKHUM" db index "$root" --quiet)
check "db index with a damaged archive exits 0" test $? -eq 0
check "db index lists the damaged archive" contains "$out" "DATA/vakhum_stl/subj006_tibia_r_full.zip: unreadable:"
check "db index reads only what changed" contains "$out" "6 entries in $root/.vakhum/catalog.sqlite: 3 read, 3 unchanged, 0 removed, 1 with problems"

# help texts carry a runnable example
for command in index ls show get check; do
  out=$("$VAKHUM" db "$command" --help)
  check "db $command --help has an example" contains "$out" "Example: vakhum db $command"
done

echo "$passed passed, $failed failed"
test "$failed" -eq 0
