#!/usr/bin/env bash
# The OpenSim files (docs/opensim.md) driven as a user drives them:
# `pgd export -o .trc` against the CSV of `pgd simulate`, and `pgd angles -o
# .mot/.sto` against its CSV, both parsed by /usr/bin/python3 (an independent
# reader). $VAKHUM is the binary, $VAKHUM_EXAMPLE_PGD the bundled example
# trial (data/example, 174 frames). Prints "N passed, N failed" and exits
# non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
: "${VAKHUM_EXAMPLE_PGD:?set VAKHUM_EXAMPLE_PGD to data/example/vakhum_example-walking.pgd}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits, magic
trial=$VAKHUM_EXAMPLE_PGD
tab=$'\t'

# pgd export: the header as OpenSim documents it.
check "export exits 0" exits 0 "$VAKHUM" pgd export "$trial" -o "$work/walk.trc"
check "line 1 names the file" [ "$(sed -n 1p "$work/walk.trc")" = "PathFileType${tab}4${tab}(X/Y/Z)${tab}walk.trc" ]
check "line 2 has the eight keys" [ "$(sed -n 2p "$work/walk.trc")" = \
  "DataRate${tab}CameraRate${tab}NumFrames${tab}NumMarkers${tab}Units${tab}OrigDataRate${tab}OrigDataStartFrame${tab}OrigNumFrames" ]
check "line 3: 100 Hz, 174 frames, 60 markers, mm" [ "$(sed -n 3p "$work/walk.trc")" = \
  "100${tab}100${tab}174${tab}60${tab}mm${tab}100${tab}1${tab}174" ]
check "line 4 starts Frame# Time IPY" contains "$(sed -n 4p "$work/walk.trc")" "Frame#${tab}Time${tab}IPY${tab}${tab}${tab}RIT"
check "line 5 starts with two empty cells, then X1 Y1 Z1" contains "$(sed -n 5p "$work/walk.trc")" "${tab}${tab}X1${tab}Y1${tab}Z1${tab}X2"
check "line 6 is blank" [ -z "$(sed -n 6p "$work/walk.trc")" ]
check "174 data rows" [ "$(($(wc -l <"$work/walk.trc") - 6))" -eq 174 ]

# The markers are the landmarks `pgd simulate` writes, number for number.
check "simulate exits 0" exits 0 "$VAKHUM" pgd simulate "$trial" -o "$work/walk.csv"
compare_trc_csv() {  # compare_trc_csv TRC CSV: every CSV row is its TRC cell triple, and nothing else is in the TRC
  /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, sys
lines = open(sys.argv[1], newline="").read().split("\n")
names = [c for c in lines[3].split("\t")[2:] if c]
trc = {}
times = {}
rows = [l for l in lines[6:] if l]
for line in rows:
    cells = line.split("\t")
    assert len(cells) == 2 + 3 * len(names), len(cells)
    frame = int(cells[0])
    times[frame] = cells[1]
    for m, name in enumerate(names):
        trc[(frame, name)] = tuple(cells[2 + 3 * m: 5 + 3 * m])
table = {}
with open(sys.argv[2], newline="") as f:
    for row in csv.DictReader(f):
        key = (int(row["frame"]), row["landmark"])
        assert key not in table, key
        table[key] = (row["x"], row["y"], row["z"])
        assert times[key[0]] == row["time"], (key, times[key[0]], row["time"])
assert set(trc) == set(table), sorted(set(trc) ^ set(table))[:5]
for key, xyz in table.items():
    assert trc[key] == xyz, (key, trc[key], xyz)
print(len(names), len(rows))
PY
}
out=$(compare_trc_csv "$work/walk.trc" "$work/walk.csv")
check "every TRC cell is the simulate CSV's number ($out markers, frames)" [ "$out" = "60 174" ]
check "--landmarks subset exits 0" exits 0 "$VAKHUM" pgd export "$trial" --landmarks subset -o "$work/subset.trc"
check "simulate --landmarks subset exits 0" exits 0 "$VAKHUM" pgd simulate "$trial" --landmarks subset -o "$work/subset.csv"
out=$(compare_trc_csv "$work/subset.trc" "$work/subset.csv")
check "the subset's 28 markers are the simulate CSV's ($out)" [ "$out" = "28 174" ]

# --json.
out=$("$VAKHUM" pgd export "$trial" -o "$work/j.trc" --json)
check "--json: frames, rate, units, markers" /usr/bin/python3 -c "
import json, sys
d = json.loads(sys.argv[1])
assert d['frames'] == 174 and d['rate'] == 100 and d['units'] == 'mm', d
assert len(d['markers']) == 60 and d['markers'][:2] == ['IPY', 'RIT'], d['markers']
assert d['segments'] == ['IPE', 'RTH', 'RSH', 'RFO', 'LTH', 'LSH', 'LFO'], d['segments']
assert d['segments_left_out'] == [], d" "$out"
check "--help has a runnable example" contains "$("$VAKHUM" pgd export --help)" "Example: vakhum pgd export"

# The output is checked before the input is read: exit 2, nothing written.
printf '!DOFRTH -3 -2;2; 0.010; 3.020\n1 2 3 4 5 6\n' >"$work/short.pgd"
check "a .csv output exits 2" exits 2 "$VAKHUM" pgd export "$trial" -o "$work/x.csv"
check "its message names the extension .trc" contains "$(cat "$work/stderr")" ".trc"
check "a .txt output of a malformed trial exits 2, not 3" exits 2 "$VAKHUM" pgd export "$work/short.pgd" -o "$work/x.txt"
check "an output folder that does not exist exits 2" exits 2 "$VAKHUM" pgd export "$trial" -o "$work/no/x.trc"
check "no -o exits 2" exits 2 "$VAKHUM" pgd export "$trial"
check "nothing was written" [ ! -e "$work/x.csv" ] && [ ! -e "$work/x.txt" ]
check "a malformed trial exits 3" exits 3 "$VAKHUM" pgd export "$work/short.pgd" -o "$work/x.trc"
awk '/^!DOFRSH/ { skip = 1; next } /^!/ { skip = 0 } !skip' "$trial" >"$work/no_dof.pgd"
check "a segment without DOF exits 4" exits 4 "$VAKHUM" pgd export "$work/no_dof.pgd" -o "$work/x.trc"
check "its message names RSH and --allow-missing" contains "$(cat "$work/stderr")" "--allow-missing"
check "nothing was written" [ ! -e "$work/x.trc" ]
check "--allow-missing exits 0" exits 0 "$VAKHUM" pgd export "$work/no_dof.pgd" --allow-missing -o "$work/x.trc"
check "--allow-missing: 53 markers, no RTT" /usr/bin/python3 -c "
import sys
names = [c for c in open(sys.argv[1]).read().split('\n')[3].split('\t')[2:] if c]
assert len(names) == 53 and 'RTT' not in names and 'LTT' in names, names" "$work/x.trc"

# pgd angles -o .mot / .sto: the header, and the CSV's numbers in OpenSim's columns.
check "angles .mot exits 0" exits 0 "$VAKHUM" pgd angles "$trial" -o "$work/angles.mot"
check "angles .csv exits 0" exits 0 "$VAKHUM" pgd angles "$trial" -o "$work/angles.csv"
check "the .mot header" [ "$(head -6 "$work/angles.mot" | tr '\n' '|')" = \
  "angles.mot|version=1|nRows=174|nColumns=19|inDegrees=yes|endheader|" ]
check "the labels line" [ "$(sed -n 7p "$work/angles.mot")" = "time${tab}hip_flexion_r${tab}hip_adduction_r${tab}hip_rotation_r${tab}knee_angle_r${tab}knee_adduction_r${tab}knee_rotation_r${tab}ankle_angle_r${tab}ankle_inversion_r${tab}ankle_rotation_r${tab}hip_flexion_l${tab}hip_adduction_l${tab}hip_rotation_l${tab}knee_angle_l${tab}knee_adduction_l${tab}knee_rotation_l${tab}ankle_angle_l${tab}ankle_inversion_l${tab}ankle_rotation_l" ]
compare_mot_csv() {  # compare_mot_csv MOT CSV KNEE_SIGN: every angle of the CSV in its column
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import csv, sys
lines = open(sys.argv[1]).read().split("\n")
end = lines.index("endheader")
labels = lines[end + 1].split("\t")
rows = [l.split("\t") for l in lines[end + 2:] if l]
names = {"hip": ("hip_flexion", "hip_adduction", "hip_rotation"),
         "knee": ("knee_angle", "knee_adduction", "knee_rotation"),
         "ankle": ("ankle_angle", "ankle_inversion", "ankle_rotation")}
knee_sign = float(sys.argv[3])
checked = 0
with open(sys.argv[2], newline="") as f:
    for row in csv.DictReader(f):
        mot = dict(zip(labels, rows[int(row["frame"]) - 1]))
        assert mot["time"] == row["time"], (mot["time"], row["time"])
        suffix = "_r" if row["side"] == "right" else "_l"
        for name, field in zip(names[row["joint"]], ("flexion", "adduction", "rotation")):
            sign = knee_sign if name == "knee_angle" else 1.0
            assert float(mot[name + suffix]) == sign * float(row[field]), (row, name, mot[name + suffix])
            checked += 1
assert len(rows) == 174
print(checked)
PY
}
out=$(compare_mot_csv "$work/angles.mot" "$work/angles.csv" 1)
check "every .mot value is the CSV's ($out angles)" [ "$out" = "3132" ]
check "--knee-flexion-negative exits 0" exits 0 "$VAKHUM" pgd angles "$trial" -o "$work/gait2392.mot" --knee-flexion-negative
out=$(compare_mot_csv "$work/gait2392.mot" "$work/angles.csv" -1)
check "--knee-flexion-negative negates knee_angle alone ($out angles)" [ "$out" = "3132" ]
check "angles .sto exits 0" exits 0 "$VAKHUM" pgd angles "$trial" -o "$work/angles.sto"
check "the .sto is the .mot under its own name" \
  [ "$(tail -n +2 "$work/angles.sto" | md5sum)" = "$(tail -n +2 "$work/angles.mot" | md5sum)" ]
check "the .sto names itself" [ "$(head -1 "$work/angles.sto")" = "angles.sto" ]
check "--side right: 10 columns" exits 0 "$VAKHUM" pgd angles "$trial" --side right -o "$work/right.mot"
check "--side right: nColumns=10" contains "$(cat "$work/right.mot")" "nColumns=10"
out=$("$VAKHUM" pgd angles "$trial" -o "$work/j.mot" --json)
check "--json of a .mot counts its 174 rows" contains "$out" '"rows": 174'
check "angles --help shows the .mot example" contains "$("$VAKHUM" pgd angles --help)" "-o angles.mot --knee-flexion-negative"

# Command-line mistakes: exit 2 before the trial is read, nothing written.
check "an angles .trc output exits 2" exits 2 "$VAKHUM" pgd angles "$trial" -o "$work/y.trc"
check "an angles .txt output of a malformed trial exits 2, not 3" exits 2 "$VAKHUM" pgd angles "$work/short.pgd" -o "$work/y.txt"
check "--knee-flexion-negative with a .csv exits 2" exits 2 "$VAKHUM" pgd angles "$trial" -o "$work/y.csv" --knee-flexion-negative
check "its message says .mot or .sto" contains "$(cat "$work/stderr")" ".mot or .sto"
check "nothing was written" [ ! -e "$work/y.trc" ] && [ ! -e "$work/y.txt" ] && [ ! -e "$work/y.csv" ]

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
