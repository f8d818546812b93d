#!/usr/bin/env bash
# vakhum fe convert driven as a user drives it. $VAKHUM is the binary,
# $VAKHUM_EXAMPLE the bundled NASTRAN example (data/example). Prints
# "N passed, N failed" and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
: "${VAKHUM_EXAMPLE:?set VAKHUM_EXAMPLE to data/example/vakhum_example-hexa.bdf}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits

# Every format, there and back: the ids and counts stay.
previous=$VAKHUM_EXAMPLE
for ext in neu bdf ans cdb inp vtu; do
  check "convert to .$ext exits 0" exits 0 "$VAKHUM" fe convert "$previous" "$work/hexa.$ext"
  out=$("$VAKHUM" fe convert "$work/hexa.$ext" "$work/back.vtu" --json)
  check "the .$ext output reads back with 12 nodes" contains "$out" '"nodes": 12'
  check "the .$ext output reads back with 2 hexa8" contains "$out" '"hexa8": 2'
  check "the .$ext output reads back with 2 materials" contains "$out" '"materials": 2'
  previous="$work/hexa.$ext"
done
out=$("$VAKHUM" fe convert "$VAKHUM_EXAMPLE" "$work/x.txt" --format ansys-apdl --json)
check "--format overrides the extension" contains "$out" '"output_format": "ansys-apdl"'
check "--format output is an APDL deck" grep -q '^/PREP7' "$work/x.txt"
out=$("$VAKHUM" fe convert "$VAKHUM_EXAMPLE" "$work/text.inp")
check "the text summary names the counts" contains "$out" "12 nodes, 2 elements (2 hexa8), 2 materials"

# Exit 2: an output extension that names no FE format, checked before reading.
check "unknown output extension exits 2" exits 2 "$VAKHUM" fe convert "$VAKHUM_EXAMPLE" "$work/out.stl"
check "unknown extension: the message names the path" contains "$(cat "$work/stderr")" "out.stl"
check "unknown extension is found before the input is read" exits 2 "$VAKHUM" fe convert "$work/missing-too.bdf" "$work/out.stl"
check "unknown --format exits 2" exits 2 "$VAKHUM" fe convert "$VAKHUM_EXAMPLE" "$work/out.bdf" --format stl
check "a missing output folder exits 2" exits 2 "$VAKHUM" fe convert "$VAKHUM_EXAMPLE" "$work/no/such/out.bdf"

# Exit 3: malformed input, with file:line; nothing written.
printf 'BEGIN BULK\nGRID     1              0.      x.      0.\nENDDATA\n' >"$work/bad.bdf"
check "malformed input exits 3" exits 3 "$VAKHUM" fe convert "$work/bad.bdf" "$work/bad.vtu"
check "malformed input: file:line in the message" contains "$(cat "$work/stderr")" "bad.bdf:2:"
check "malformed input leaves no output" test ! -e "$work/bad.vtu"
check "no temporary file is left behind" test -z "$(find "$work" -name '*.tmp*')"
echo "keep me" >"$work/kept.vtu"
check "malformed input exits 3 over an existing output" exits 3 "$VAKHUM" fe convert "$work/bad.bdf" "$work/kept.vtu"
check "an existing output is left as it was" test "$(cat "$work/kept.vtu")" = "keep me"

# Exit 4: a mesh the output format cannot hold (a missing mid-side node in VTU).
{
  echo "ET,1,187"
  for n in 1 2 3 4 5 6 7 8 9; do echo "N,$n,$n,0,0"; done
  echo "EN,1,1,2,3,4,5,0,6,7"
  echo "EMORE,8,9"
} >"$work/midside.ans"
check "a missing mid-side node converts to CDB" exits 0 "$VAKHUM" fe convert "$work/midside.ans" "$work/midside.cdb"
check "a missing mid-side node cannot be VTU: exit 4" exits 4 "$VAKHUM" fe convert "$work/midside.ans" "$work/midside.vtu"
check "the refused output is not written" test ! -e "$work/midside.vtu"

# --help has a runnable example.
help=$("$VAKHUM" fe convert --help)
check "--help shows an example" contains "$help" "vakhum fe convert data/example/vakhum_example-hexa.bdf hexa.vtu"
check "fe --help names chapter IV" contains "$("$VAKHUM" fe --help)" "Finite-element models (guide chapter IV)"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
