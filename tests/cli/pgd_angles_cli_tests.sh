#!/usr/bin/env bash
# vakhum pgd angles driven as a user drives it. $VAKHUM is the binary,
# $VAKHUM_EXAMPLE_PGD the bundled example trial (data/example, 174 frames).
# Prints "N passed, N failed" and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
: "${VAKHUM_EXAMPLE_PGD:?set VAKHUM_EXAMPLE_PGD to data/example/vakhum_example-walking.pgd}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits, magic
trial=$VAKHUM_EXAMPLE_PGD

# Both sides: one row per frame, side and joint.
check "angles exits 0" exits 0 "$VAKHUM" pgd angles "$trial" -o "$work/both.csv"
check "the header is the issue's" [ "$(head -1 "$work/both.csv")" = "frame,time,side,joint,flexion,adduction,rotation" ]
check "174 frames x 2 sides x 3 joints rows" [ "$(($(wc -l <"$work/both.csv") - 1))" -eq 1044 ]
check "frame 1 starts with the right hip at time 0" contains "$(sed -n 2p "$work/both.csv")" "1,0.000000,right,hip,"
check "frame 174 ends with the left ankle at 1.73 s" contains "$(tail -1 "$work/both.csv")" "174,1.730000,left,ankle,"
check "every row has 7 fields" [ "$(awk -F, 'NF != 7' "$work/both.csv" | wc -l)" -eq 0 ]
knee_max=$(awk -F, '$3 == "right" && $4 == "knee" { if ($5 > m) m = $5 } END { printf "%d", m }' "$work/both.csv")
check "the right knee flexes to 45-80 deg ($knee_max)" [ "$knee_max" -ge 45 ] && [ "$knee_max" -le 80 ]

# One side.
check "--side left exits 0" exits 0 "$VAKHUM" pgd angles "$trial" --side left -o "$work/left.csv"
check "--side left: 522 rows" [ "$(($(wc -l <"$work/left.csv") - 1))" -eq 522 ]
check "--side left: no right row" [ "$(grep -c ',right,' "$work/left.csv")" -eq 0 ]
check "--side left rows equal those of both sides" \
  [ "$(grep ',left,' "$work/both.csv" | md5sum)" = "$(tail -n +2 "$work/left.csv" | md5sum)" ]
check "--side right: 522 rows" exits 0 "$VAKHUM" pgd angles "$trial" --side right -o "$work/right.csv"
check "--side right: only right rows" [ "$(grep -c ',right,' "$work/right.csv")" -eq 522 ]

# Plots.
check "--plot .svg exits 0" exits 0 "$VAKHUM" pgd angles "$trial" -o "$work/a.csv" --plot "$work/a.svg"
check "the SVG is well-formed XML" /usr/bin/python3 -c "import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])" "$work/a.svg"
check "the SVG has 18 curves (9 panels x 2 sides) and the legend's 2" [ "$(grep -c '<polyline' "$work/a.svg")" -eq 20 ]
check "the SVG names the panels" contains "$(cat "$work/a.svg")" "Knee flexion (+) / extension"
check "--plot .png exits 0" exits 0 "$VAKHUM" pgd angles "$trial" --side right -o "$work/b.csv" --plot "$work/b.PNG"
check "the .png is a PNG" [ "$(magic "$work/b.PNG" 8)" = "89504e470d0a1a0a" ]
check "the PNG is 1200 x 900" [ "$(od -An -j16 -N8 -tx1 "$work/b.PNG" | tr -d ' \n')" = "000004b000000384" ]

# The hip centre from the pelvis's AC (through the URPs): other numbers, same rows.
check "--hip-centre ac exits 0" exits 0 "$VAKHUM" pgd angles "$trial" --hip-centre ac -o "$work/ac.csv"
check "--hip-centre ac: 1044 rows" [ "$(($(wc -l <"$work/ac.csv") - 1))" -eq 1044 ]
check "--hip-centre ac changes the thigh's angles" [ "$(md5sum <"$work/ac.csv")" != "$(md5sum <"$work/both.csv")" ]
check "--hip-centre fh is the default" exits 0 "$VAKHUM" pgd angles "$trial" --hip-centre fh -o "$work/fh.csv"
check "the default is fh" cmp -s "$work/fh.csv" "$work/both.csv"
check "an unknown --hip-centre exits 2" exits 2 "$VAKHUM" pgd angles "$trial" --hip-centre knee -o "$work/x.csv"

# --json.
out=$("$VAKHUM" pgd angles "$trial" -o "$work/j.csv" --json)
check "--json reports 1044 rows" contains "$out" '"rows": 1044'
check "--json has the ranges of the left ankle" /usr/bin/python3 -c "
import json, sys
d = json.loads(sys.argv[1])
lo, hi = d['ranges']['left']['ankle']['flexion']
assert d['frames'] == 174 and lo < hi, d" "$out"

# Command-line mistakes: exit 2, nothing written.
check "an unknown --side exits 2" exits 2 "$VAKHUM" pgd angles "$trial" --side middle -o "$work/x.csv"
check "a --plot .jpg exits 2" exits 2 "$VAKHUM" pgd angles "$trial" -o "$work/x.csv" --plot "$work/x.jpg"
check "a .txt output exits 2" exits 2 "$VAKHUM" pgd angles "$trial" -o "$work/x.txt"
check "no -o exits 2" exits 2 "$VAKHUM" pgd angles "$trial"
check "an output folder that does not exist exits 2" exits 2 "$VAKHUM" pgd angles "$trial" -o "$work/no/x.csv"
check "nothing was written" [ ! -e "$work/x.csv" ]

# Malformed input: exit 3.
printf '!DOFRTH -3 -2;2; 0.010; 3.020\n1 2 3 4 5 6\n' >"$work/short.pgd"
check "a truncated DOF block exits 3" exits 3 "$VAKHUM" pgd angles "$work/short.pgd" -o "$work/x.csv"

# Unusable input: exit 4, naming the segment and landmark; nothing written.
awk '/^!CALLLE/ { getline; next } 1' "$trial" >"$work/no_lle.pgd"  # the record and its line of numbers
check "the copy lacks only CALLLE's two lines" [ "$(($(wc -l <"$trial") - $(wc -l <"$work/no_lle.pgd")))" -eq 2 ]
check "the trial without CALLLE still parses" exits 0 "$VAKHUM" pgd info "$work/no_lle.pgd"
check "a missing CAL landmark exits 4" exits 4 "$VAKHUM" pgd angles "$work/no_lle.pgd" -o "$work/x.csv" --plot "$work/x.svg"
check "its message names the segment and the landmark" contains "$(cat "$work/stderr")" "segment LTH (left thigh)"
check "its message names LLE" contains "$(cat "$work/stderr")" "LLE"
check "the missing landmark left nothing" [ ! -e "$work/x.csv" ] && [ ! -e "$work/x.svg" ]
check "the right side alone does not need LLE" exits 0 "$VAKHUM" pgd angles "$work/no_lle.pgd" --side right -o "$work/r.csv"
awk '/^!DOFRSH/ { skip = 1; next } /^!/ { skip = 0 } !skip' "$trial" >"$work/no_dof.pgd"
check "a missing DOF record exits 4" exits 4 "$VAKHUM" pgd angles "$work/no_dof.pgd" -o "$work/x.csv"
check "its message names the segment's DOF record" contains "$(cat "$work/stderr")" "!DOFRSH"

# --help states the signs.
help=$("$VAKHUM" pgd angles --help)
check "--help gives the knee's flexion sign" contains "$help" "knee -a: flexion +"
check "--help gives the left side's signs" contains "$help" "right +b, left -b"
check "--help has an Example line" contains "$help" "Example: vakhum pgd angles"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
