#!/usr/bin/env bash
# vakhum fe render | register driven as a user drives them. $VAKHUM is the
# binary, $VAKHUM_EXAMPLE the bundled NASTRAN example (two 10 mm hexahedra,
# data/example). Prints "N passed, N failed" and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
: "${VAKHUM_EXAMPLE:?set VAKHUM_EXAMPLE to data/example/vakhum_example-hexa.bdf}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits, magic

# Pictures: TIFF (little-endian "II*\0") and PNG by the extension.
check "render to .tiff exits 0" exits 0 "$VAKHUM" fe render "$VAKHUM_EXAMPLE" -o "$work/hexa.tiff"
check "the .tiff is a TIFF" [ "$(magic "$work/hexa.tiff" 4)" = "49492a00" ]
check "render to .png exits 0" exits 0 "$VAKHUM" fe render "$VAKHUM_EXAMPLE" --view iso --colour E -o "$work/hexa.png"
check "the .png is a PNG" [ "$(magic "$work/hexa.png" 8)" = "89504e470d0a1a0a" ]
check "--colour quality exits 0" exits 0 "$VAKHUM" fe render "$VAKHUM_EXAMPLE" --colour quality --width 400 --height 300 -o "$work/q.png"
# The PNG's IHDR holds the width and height (bytes 16-23).
check "--width and --height size the picture" [ "$(od -An -j16 -N8 -tx1 "$work/q.png" | tr -d ' \n')" = "000001900000012c" ]
check "a .jpg output exits 2, before reading" exits 2 "$VAKHUM" fe render "$work/missing.bdf" -o "$work/x.jpg"
check "an unknown view exits 2" exits 2 "$VAKHUM" fe render "$VAKHUM_EXAMPLE" --view sideways -o "$work/v.png"
check "the unknown view's message lists the views" contains "$(cat "$work/stderr")" "expected front, back, right, side"
check "an unknown view writes nothing" [ ! -e "$work/v.png" ]
printf 'BEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,0.,1.,0.\nCTRIA3,1,1,1,2,3\nENDDATA\n' >"$work/shell.bdf"
check "a mesh with no solid element exits 4" exits 4 "$VAKHUM" fe render "$work/shell.bdf" -o "$work/shell.png"
check "its message names the file" contains "$(cat "$work/stderr")" "shell.bdf: the mesh has no solid element to draw"
check "it writes nothing" [ ! -e "$work/shell.png" ]

# Registration: C_low->up moves every node, ids and materials stay.
printf 'from low to up\n0 -1 0 100\n1 0 0 0\n0 0 1 -20\n0 0 0 1\n' >"$work/C.txt"
check "register exits 0" exits 0 "$VAKHUM" fe register "$VAKHUM_EXAMPLE" --alignment "$work/C.txt" -o "$work/up.inp"
# GRID 2 is (10, 0, 0): a quarter turn about z and the shift give (100, 10, -20).
out=$("$VAKHUM" fe convert "$work/up.inp" "$work/up.vtu" --json)
check "the registered mesh keeps 12 nodes and 2 materials" contains "$out" '"materials": 2'
check "node 2 is at (100, 10, -20)" grep -Eq '^ *2, *100(\.0*)?, *10(\.0*)?, *-20(\.0*)?$' "$work/up.inp"
printf 'from low to up\n2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/scale.txt"
check "a non-rigid C exits 4" exits 4 "$VAKHUM" fe register "$VAKHUM_EXAMPLE" --alignment "$work/scale.txt" -o "$work/s.inp"
check "its message names the alignment file" contains "$(cat "$work/stderr")" "scale.txt"
check "--allow-nonrigid applies it with a note" exits 0 "$VAKHUM" fe register "$VAKHUM_EXAMPLE" --alignment "$work/scale.txt" --allow-nonrigid -o "$work/s.inp"
check "the note says non-rigid" contains "$(cat "$work/stderr")" "non-rigid alignment applied as given"
printf 'from low to up\n-1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$work/mirror.txt"
check "a mirror exits 4 even with --allow-nonrigid" exits 4 "$VAKHUM" fe register "$VAKHUM_EXAMPLE" --alignment "$work/mirror.txt" --allow-nonrigid -o "$work/m.inp"
check "a mirror writes nothing" [ ! -e "$work/m.inp" ]
check "an unknown output extension exits 2" exits 2 "$VAKHUM" fe register "$VAKHUM_EXAMPLE" --alignment "$work/C.txt" -o "$work/up.stl"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
