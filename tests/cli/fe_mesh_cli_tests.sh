#!/usr/bin/env bash
# vakhum fe mesh and fe info driven as a user drives them. $VAKHUM is the
# binary, $VAKHUM_SPHERE the bundled sphere (data/example, radius 20 mm,
# volume 33,222 mm^3 as its facets enclose it). Prints "N passed, N failed"
# and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
: "${VAKHUM_SPHERE:?set VAKHUM_SPHERE to data/example/vakhum_example-sphere.stl}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
json_number() {  # json_number JSON KEY: the first number after "KEY":
  sed -n "s/.*\"$2\": \([-0-9.e+]*\).*/\1/p" <<<"$1" | head -1
}

# Mesh, then read it back in another format.
out=$("$VAKHUM" fe mesh "$VAKHUM_SPHERE" --level 2 -o "$work/sphere.neu" --json)
check "fe mesh --json names the level" contains "$out" '"title": "vakhum hex_mesh level 2'
check "fe mesh wrote a Patran file" test -s "$work/sphere.neu"
check "fe mesh: no inverted element" contains "$out" '"inverted_elements": 0'
info=$("$VAKHUM" fe info "$work/sphere.neu" --surface "$VAKHUM_SPHERE" --json)
for key in nodes elements element_types materials bounding_box volume quality; do
  check "fe info --json has key $key" contains "$info" "\"$key\":"
done
check "fe info reads hexa8 only" contains "$info" '"hexa8":'
ratio=$(json_number "$info" volume_ratio)
check "the mesh has the sphere's volume within 1 % ($ratio)" awk -v r="$ratio" 'BEGIN { exit !(r > 0.99 && r < 1.01) }'
check "the mesh's node count is the one fe mesh reported" test "$(json_number "$info" nodes)" = "$(json_number "$out" nodes)"
text=$("$VAKHUM" fe info "$work/sphere.neu")
check "fe info text names the scaled Jacobian" contains "$text" "scaled Jacobian  min"

# --size instead of --level: a finer mesh has more elements.
coarse=$(json_number "$out" elements)
fine=$("$VAKHUM" fe mesh "$VAKHUM_SPHERE" --size 1.5 -o "$work/fine.vtu" --json)
check "--size 1.5 gives more elements than level 2" test "$(json_number "$fine" elements)" -gt "$coarse"
check "--size: the title gives the size" contains "$fine" '"title": "vakhum hex_mesh element size 1.5 mm"'

# Exit 2: bad options and outputs, before any work.
check "--level 7 exits 2" exits 2 "$VAKHUM" fe mesh "$VAKHUM_SPHERE" --level 7 -o "$work/x.vtu"
check "--size 0 exits 2" exits 2 "$VAKHUM" fe mesh "$VAKHUM_SPHERE" --size 0 -o "$work/x.vtu"
check "an output extension that is no FE format exits 2" exits 2 "$VAKHUM" fe mesh "$VAKHUM_SPHERE" -o "$work/x.stl"
check "a missing surface exits 2" exits 2 "$VAKHUM" fe mesh "$work/none.stl" -o "$work/x.vtu"

# Exit 4: an open surface cannot be meshed; the message names it; nothing written.
head -c 84 "$VAKHUM_SPHERE" >"$work/open.stl"
# keep 1279 of the 1280 facets: rewrite the count, copy all but the last facet
printf '\xff\x04\x00\x00' | dd of="$work/open.stl" bs=1 seek=80 conv=notrunc status=none
tail -c +85 "$VAKHUM_SPHERE" | head -c $((1279 * 50)) >>"$work/open.stl"
check "an open surface exits 4" exits 4 "$VAKHUM" fe mesh "$work/open.stl" -o "$work/open.vtu"
check "the message says why and names the file" contains "$(cat "$work/stderr")" "open.stl: cannot be meshed: the surface must be closed"
check "nothing is written for an open surface" test ! -e "$work/open.vtu"

help=$("$VAKHUM" fe mesh --help)
check "fe mesh --help shows a runnable example" contains "$help" "vakhum fe mesh data/example/vakhum_example-sphere.stl --level 2 -o sphere.vtu"
check "fe info --help shows an example" contains "$("$VAKHUM" fe info --help)" "vakhum fe info data/example/vakhum_example-hexa.bdf"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
