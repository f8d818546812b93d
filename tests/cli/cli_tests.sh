#!/usr/bin/env bash
# The vakhum command line driven as a user drives it. $VAKHUM is the binary.
# Prints "N passed, N failed" and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
near() { python3 -c "import sys; sys.exit(0 if abs(float('$1') - float('$2')) <= float('$3') else 1)"; }

# The guide's tables and worked examples, typed in (tests/data/README.md).
data="${VAKHUM_TEST_DATA_DIR:-$(dirname "$0")/../data}"
example="$data/guide_example_6_2_6_3.tsv"
# guide QUANTITY: the values of a quantity of the §6.2-6.3 example, space-separated.
guide() { awk -F'\t' -v q="$1" '$1 == q { for (i = 3; i <= NF; ++i) printf "%s%s", $i, (i < NF ? " " : "\n") }' "$example"; }
# matches QUANTITY TOLERANCE NUMBERS...: the numbers are the guide's QUANTITY within
# max(TOLERANCE, the precision the guide prints it to); says what differs if not.
matches() {
  python3 - "$example" "$@" <<'PY'
import sys
table = {}
for line in open(sys.argv[1], encoding="utf-8"):
    fields = line.rstrip("\n").split("\t")
    if line.startswith("#") or fields[0] in ("", "quantity"):
        continue
    table[fields[0]] = (float(fields[1]), [float(v) for v in fields[2:]])
name, extra, got = sys.argv[2], float(sys.argv[3]), [float(v) for v in sys.argv[4:]]
printed, want = table[name]
tolerance = max(printed, extra)
if len(got) != len(want) or any(abs(a - b) > tolerance for a, b in zip(got, want)):
    sys.exit("%s: got %s, the guide gives %s (+-%g)" % (name, got, want, tolerance))
PY
}

# The guide's §6.2-6.3 right-thigh example, as it prints it (rows 3-172
# elided: they repeat row 2), with the thigh's RLE and RME of Table 4.
{
  echo "!URPRTH $(guide URPRTH.header)"
  guide URPRTH
  echo "!DOFRTH $(guide DOFRTH.header);$(guide DOFRTH.frames); $(guide DOFRTH.interval_s); $(guide DOFRTH.start)"
  echo " $(guide DOFRTH.1)"
  row2=$(guide DOFRTH.2)
  for _ in $(seq 2 172); do echo " $row2"; done
  echo " $(guide DOFRTH.173)"
  echo " $(guide DOFRTH.174)"
  for landmark in RLE RME; do
    awk -F'\t' -v l="$landmark" '$3 == 2 && $2 == l { print "!CAL" $2; print $5 " " $6 " " $7 }' "$data/table4.tsv"
  done
} >"$work/guide.pgd"
check "guide.pgd built from tests/data" test "$(grep -c . "$work/guide.pgd")" -eq $((3 + 174 + 4))

# rotation: Eq. 2 gives the guide's R_URPRTH (§6.2) to its 4 decimals
# shellcheck disable=SC2046
out=$("$VAKHUM" rotation $(guide URPRTH | cut -d' ' -f1-3))
check "rotation prints 3 rows" test "$(wc -l <<<"$out")" -eq 3
# shellcheck disable=SC2086
check "rotation prints the guide's R_URPRTH" matches R_URPRTH 0 $out
out=$("$VAKHUM" rotation 0 0 1.5707963267948966 --rad --json)
check "rotation --rad --json" python3 -c "
import json,sys; r=json.loads(sys.argv[1])['rotation']
sys.exit(0 if abs(r[0][1]+1)<1e-12 and abs(r[1][0]-1)<1e-12 else 1)" "$out"

# pgd pose, the guide's R_rthigh174 and d_rthigh174 (§6.3, ERRATA-corrected)
out=$("$VAKHUM" pgd pose "$work/guide.pgd" --segment RTH --frame 174 --json)
check "pose --json keys in contract order" contains "$out" '{"segment":"RTH","frame":174,"rotation":[['
json_numbers() { python3 -c "import json,sys; p=json.loads(sys.argv[1]); print(*(sum(p['rotation'], []) if sys.argv[2] == 'rotation' else p['translation']))" "$@"; }
# shellcheck disable=SC2046
check "pose --json R_rthigh174" matches R_rthigh174 0 $(json_numbers "$out" rotation)
# shellcheck disable=SC2046
check "pose --json d_rthigh174" matches d_rthigh174 0 $(json_numbers "$out" translation)
out=$("$VAKHUM" pgd pose "$work/guide.pgd" --segment RTH --frame 174)
check "pose text names R_rthigh174" contains "$out" "R_rthigh174 ="
# shellcheck disable=SC2046
check "pose text R_rthigh174" matches R_rthigh174 0 $(grep -A3 '^R_rthigh174 =' <<<"$out" | tail -3)
# shellcheck disable=SC2046
check "pose text d_rthigh174 (mm)" matches d_rthigh174 0 $(sed -n 's/^d_rthigh174 = \(.*\) mm$/\1/p' <<<"$out")

# pgd pose -o: every frame
"$VAKHUM" pgd pose "$work/guide.pgd" -o "$work/poses.csv" --quiet
check "pose csv header" test "$(head -1 "$work/poses.csv")" = "frame,time,segment,r11,r12,r13,r21,r22,r23,r31,r32,r33,dx,dy,dz"
check "pose csv rows" test "$(wc -l <"$work/poses.csv")" -eq 175
row=$(grep '^174,' "$work/poses.csv")
check "pose csv frame 174 time" contains "$row" "174,1.730000,RTH,"
# shellcheck disable=SC2046
check "pose csv frame 174 R_rthigh174" matches R_rthigh174 0 $(cut -d, -f4-12 --output-delimiter=' ' <<<"$row")
# shellcheck disable=SC2046
check "pose csv frame 174 d_rthigh174" matches d_rthigh174 0 $(cut -d, -f13-15 --output-delimiter=' ' <<<"$row")

# pgd pose -o .npy / .bin (docs/poses-npy.md; tests/python/test_pose_table.py reads them with numpy)
"$VAKHUM" pgd pose "$work/guide.pgd" -o "$work/poses.npy" --quiet
check "pose npy: numpy's magic, version 1.0" test "$(head -c 8 "$work/poses.npy" | od -An -c | tr -d ' ')" = '223NUMPY001\0'
check "pose npy: one field per segment" grep -q "{'descr': \[('RTH', '<f8', (12,))\], 'fortran_order': False, 'shape': (174,), }" "$work/poses.npy"
check "pose npy: 64-byte header, 174 x 12 float64" test "$(wc -c <"$work/poses.npy")" -eq $((128 + 174 * 12 * 8))
"$VAKHUM" pgd pose "$work/guide.pgd" -o "$work/poses.bin" --quiet
check "pose bin: the npy's data alone" cmp -s "$work/poses.bin" <(tail -c +129 "$work/poses.npy")
message=$("$VAKHUM" pgd pose "$work/guide.pgd" -o "$work/poses.txt" 2>&1)
check "pose -o .txt: exit 2, nothing written" test $? -eq 2 -a ! -e "$work/poses.txt"
check "pose -o .txt: says what is expected" contains "$message" "expected .csv, .npy, .bin"

# pgd simulate
"$VAKHUM" pgd simulate "$work/guide.pgd" -o "$work/sim.csv" --quiet
check "simulate header" test "$(head -1 "$work/sim.csv")" = "frame,time,segment,landmark,x,y,z"
check "simulate rows" test "$(wc -l <"$work/sim.csv")" -eq $((1 + 174 * 2))
check "simulate order RLE before RME" test "$(sed -n 2p "$work/sim.csv" | cut -d, -f4)" = "RLE"
# Eq. 1 then Eq. 4 amount to A_174 = R_DOFRTH174 A + d_DOFRTH174 (ERRATA.md, chapter VI): with the
# guide's R_DOFRTH174 (4 decimals, so 5e-5 x |A| < 0.02 mm) and Table 4's RLE.
check "simulate: RLE at frame 174 is the guide's R_DOFRTH174 RLE + d_DOFRTH174" python3 -c "
import sys
r = [float(v) for v in sys.argv[1].split()]; d = [float(v) for v in sys.argv[2].split()]
a = [float(v) for v in sys.argv[3].split()]; got = [float(v) for v in sys.argv[4].split(',')[4:7]]
want = [sum(r[3 * i + k] * a[k] for k in range(3)) + d[i] for i in range(3)]
sys.exit(0 if all(abs(g - w) <= 0.02 for g, w in zip(got, want)) else 'got %s, want %s' % (got, want))" \
  "$(guide R_DOFRTH174)" "$(guide d_DOFRTH174)" "$(awk -F'\t' '$3 == 2 && $2 == "RLE" { print $5, $6, $7 }' "$data/table4.tsv")" \
  "$(grep '^174,.*,RLE,' "$work/sim.csv")"
out=$("$VAKHUM" pgd simulate "$work/guide.pgd" --landmarks subset -o "$work/subset.csv" 2>&1)
check "simulate subset needs RFH: exit 4" test $? -eq 4
check "simulate subset error names RFH" contains "$out" "RFH"
check "simulate subset: no output file" test ! -e "$work/subset.csv"

# pgd info
out=$("$VAKHUM" pgd info "$work/guide.pgd")
check "info frames" contains "$out" "frames 174, sampling interval 0.01 s (100 Hz), duration 1.73 s"
check "info landmarks" contains "$out" "RLE RME"
out=$("$VAKHUM" pgd info "$work/guide.pgd" --json)
check "info --json" python3 -c "
import json,sys; i=json.loads(sys.argv[1]); s=i['segments'][0]
sys.exit(0 if i['frames']==174 and s['segment']=='RTH' and s['landmarks']==['RLE','RME'] else 1)" "$out"

# malformed input: clear error with the line, non-zero exit, nothing written
bad() {  # bad NAME EXPECTED_LINE_TEXT < pgd
  local name=$1 expected=$2
  cat >"$work/bad.pgd"
  rm -f "$work/bad.csv"
  local message status
  message=$("$VAKHUM" pgd pose "$work/bad.pgd" -o "$work/bad.csv" 2>&1)
  status=$?
  check "$name: exit 3" test "$status" -eq 3
  check "$name: message '$expected'" contains "$message" "$expected"
  check "$name: no output" test ! -e "$work/bad.csv"
  message=$("$VAKHUM" pgd simulate "$work/bad.pgd" -o "$work/bad.csv" 2>&1)
  check "$name: simulate exit 3" test $? -eq 3
  check "$name: simulate message '$expected'" contains "$message" "$expected"
  check "$name: simulate no output" test ! -e "$work/bad.csv"
}
printf '!URPRTH\n1 2 3 4 5 6\n!DOFRTH;3; 0.01; 0\n 1 2 3 4 5 6\n' | bad truncated "bad.pgd:3: record !DOFRTH declares 3 frames but only 1 rows follow"
printf '!URPRTH\n1 2 3 4 5 6\n!DOFRTH;1; 0.01; 0\n 1 2 x 4 5 6\n' | bad non-numeric "bad.pgd:4: record !DOFRTH: field 3 'x' is not a finite number"
printf '!URPRTH\n1 2 3 4 5 6\n!DOFRTH;9; 0.01; 0\n 1 2 3 4 5 6\n!CALRLE\n1 2 3\n' | bad count-too-large "bad.pgd:3: record !DOFRTH declares 9 frames"
printf '!URPRTH\n1 2 3 4 5 6\n!URPRTH\n1 2 3 4 5 6\n' | bad duplicated "bad.pgd:3: duplicate record !URPRTH (first defined at line 1)"
printf '!URPRTH\n1 2 3 4 5 NaN\n' | bad nan "bad.pgd:2: record !URPRTH: field 6 'NaN' is not a finite number"

# an existing output survives a failed run
echo "keep me" >"$work/keep.csv"
message=$("$VAKHUM" pgd pose "$work/bad.pgd" -o "$work/keep.csv" 2>&1)
check "failed run: exit 3 with the file and line" test $? -eq 3 -a -n "$(grep -F "bad.pgd:2:" <<<"$message")"
check "failed run leaves an existing output untouched" test "$(cat "$work/keep.csv")" = "keep me"

# format: canonical round trip
"$VAKHUM" pgd format "$work/guide.pgd" -o "$work/canonical.pgd"
"$VAKHUM" pgd format "$work/canonical.pgd" -o "$work/again.pgd"
check "format is idempotent" cmp -s "$work/canonical.pgd" "$work/again.pgd"

# usage errors and help
message=$("$VAKHUM" pgd pose "$work/guide.pgd" --frame 3 --segment RTH,LTH 2>&1)
check "--frame with a segment the trial lacks: exit 4" test $? -eq 4
check "--frame with a segment the trial lacks: names it and its missing record" contains "$message" "LTH (left thigh): the trial has no DOF record (!DOFLTH)"
message=$("$VAKHUM" nonsense 2>&1)
check "unknown command: exit 2" test $? -eq 2
check "unknown command: the message names it" contains "$message" "vakhum: error: unknown command 'nonsense'"
for command in "" "rotation" "pgd" "pgd info" "pgd pose" "pgd simulate" "pgd format" "demo"; do
  # shellcheck disable=SC2086
  out=$("$VAKHUM" $command --help 2>&1)
  check "help '$command' exits 0" test $? -eq 0
  # shellcheck disable=SC2086
  check "help '$command' has the usage line of 'vakhum $command'" contains "$out" "Usage: $(echo vakhum $command) [OPTIONS]"
  if [ -n "$command" ] && [ "$command" != "pgd" ]; then
    check "help '$command' has an example of 'vakhum $command'" grep -q "xample.*vakhum $command " <<<"$out"
  fi
done

# The bundled example trial (the guide's §6.2-6.3 right thigh), a fixture of the tests below.
example_trial="$VAKHUM_TEST_DATA_DIR/../../data/example/vakhum_example-walking.pgd"
mkdir -p "$work/demo" "$work/anim"
cp "$example_trial" "$work/demo/"
cp "$example_trial" "$work/anim/"
"$VAKHUM" pgd format "$work/demo/vakhum_example-walking.pgd" -o "$work/demo_again.pgd"
check "the example trial is in canonical form" cmp -s "$work/demo_again.pgd" "$work/demo/vakhum_example-walking.pgd"

# landmarks: the guide's Table 6 -> Table 7 -> Table 8, as typed into tests/data
# same_table OURS GUIDE TOLERANCE [SKIP_ROWS]: the same rows (N, Name, B, S) as the
# guide's table, coordinates within TOLERANCE mm, except the rows numbered in SKIP_ROWS.
same_table() {
  python3 - "$@" <<'PY'
import sys
def rows(path):
    lines = [l.rstrip("\n").split("\t") for l in open(path, encoding="utf-8") if l.strip() and not l.startswith("#")]
    header = lines[0]
    return {int(r[0]): dict(zip(header, r)) for r in lines[1:]}
ours, guide, tolerance = rows(sys.argv[1]), rows(sys.argv[2]), float(sys.argv[3])
skip = {int(n) for n in sys.argv[4].split(",")} if len(sys.argv) > 4 else set()
problems = []
if sorted(ours) != sorted(guide):
    problems.append("rows %s, the guide has %s" % (sorted(set(ours) ^ set(guide)), len(guide)))
for n in sorted(set(ours) & set(guide)):
    a, b = ours[n], guide[n]
    for key in ("Name", "B", "S"):
        if a.get(key) != b.get(key):
            problems.append("N=%d %s: %s, the guide has %s" % (n, key, a.get(key), b.get(key)))
    if n not in skip and any(abs(float(a[k]) - float(b[k])) > tolerance for k in "XYZ"):
        problems.append("N=%d %s: %s, the guide has %s" % (n, b["Name"], [a[k] for k in "XYZ"], [b[k] for k in "XYZ"]))
sys.exit("\n".join(problems[:10]) if problems else 0)
PY
}
cp "$data/table6.tsv" "$work/table6.tsv"
"$VAKHUM" landmarks reframe "$work/table6.tsv" -o "$work/table7.tsv"
check "reframe: Table 6 -> the guide's Table 7, all 78 rows within 0.002 mm" same_table "$work/table7.tsv" "$data/table7.tsv" 0.002
check "reframe: virtual protocol inferred, RAS at (0, 0, 132.053)" contains "$(grep -P '\tRAS\t' "$work/table7.tsv")" $'1\tRAS\t1\t0\t0\t132.053'
out=$("$VAKHUM" landmarks frames "$work/table6.tsv" --json)
check "frames --json: the 9 segments of §7.3, the pelvis at mid(RAS, LAS) of Table 6" python3 -c "
import json,sys; f=json.loads(sys.argv[1])['frames']
ras=[float(v) for v in sys.argv[2].split()]; las=[float(v) for v in sys.argv[3].split()]
o=f[0]['origin']; mid=[(a+b)/2 for a,b in zip(ras,las)]
ok = [x['segment'] for x in f] == ['IPELVI','RTHIGH','RSHANK','RFOOT_','RPATEL','LTHIGH','LSHANK','LFOOT_','LPATEL']
sys.exit(0 if ok and all(abs(a-b) < 1e-9 for a,b in zip(o, mid)) else 'frames %s, origin %s, mid %s' % ([x['segment'] for x in f], o, mid))" \
  "$out" "$(awk -F'\t' '$2 == "RAS" { print $4, $5, $6 }' "$data/table6.tsv")" "$(awk -F'\t' '$2 == "LAS" { print $4, $5, $6 }' "$data/table6.tsv")"
message=$("$VAKHUM" landmarks reorder "$work/table7.tsv" --global "$work/table6.tsv" -o "$work/table8.tsv" 2>&1)
check "reorder: exit 0" test $? -eq 0
# ERRATA: Table 8's shank rows differ from Table 7 by up to 0.012 mm (0.02 here); its shank
# status-2 rows 32-34 and 64-66 (thigh ME/LE in the shank frame) come from a posture the guide
# does not give (3-4 mm away); the foot's status-2 rows follow from Table 6 to 0.002 mm.
check "reorder: Table 7 -> the guide's Table 8, 77 rows within 0.02 mm but the shank's status-2 rows" \
  same_table "$work/table8.tsv" "$data/table8.tsv" 0.02 32,33,34,64,65,66
check "reorder: Table 8 layout with status" test "$(head -1 "$work/table8.tsv")" = $'N\tName\tB\tS\tX\tY\tZ'
sed 's/^40\tLAS/40\tLAS\tx/' "$work/table6.tsv" >"$work/bad6.tsv"
message=$("$VAKHUM" landmarks reframe "$work/bad6.tsv" -o "$work/bad7.tsv" 2>&1)
check "malformed table: exit 3, nothing written" test $? -eq 3 -a ! -e "$work/bad7.tsv"
check "malformed table: the message gives file:line" contains "$message" "bad6.tsv:41:"

# Conformance: the seed's printed Table 6 (../shared/seed) is the typed-in one. Its absence
# is a failure when CI=true.
seed="$(dirname "$0")/../../../shared/seed/000_94877b2e59114233.txt"
if [ -f "$seed" ]; then
  # Table 6 as printed: from its header line to the line before its caption.
  awk '/^N\tName\tB\tX\tY\tZ$/ {on=1} /Table 6\. Global Frame/ {on=0} on' "$seed" >"$work/seed_table6.tsv"
  check "seed Table 6 = tests/data/table6.tsv" same_table "$work/seed_table6.tsv" "$data/table6.tsv" 0
elif [ "${CI:-}" = true ]; then
  check "CI=true: the seed is there ($seed)" false
fi

# mesh: an octahedron written as OBJ, converted, checked, decimated, measured
cat >"$work/octahedron.obj" <<'OBJ'
v 10 0 0
v -10 0 0
v 0 10 0
v 0 -10 0
v 0 0 10
v 0 0 -10
f 1 3 5
f 3 2 5
f 2 4 5
f 4 1 5
f 3 1 6
f 2 3 6
f 4 2 6
f 1 4 6
OBJ
"$VAKHUM" --quiet mesh convert "$work/octahedron.obj" "$work/octahedron.stl"
check "mesh convert OBJ -> binary STL (84 + 50 n bytes)" test "$(stat -c %s "$work/octahedron.stl")" -eq $((84 + 50 * 8))
out=$("$VAKHUM" mesh info "$work/octahedron.stl" --json)
check "mesh info --json: closed octahedron, volume 4/3 a^3" python3 -c "
import json,sys; i=json.loads(sys.argv[1])
ok = i['vertices']==6 and i['facets']==8 and i['closed'] and abs(abs(i['volume_mm3'])-4000/3)<1e-6
sys.exit(0 if ok else 1)" "$out"
for format in surf wrl ply; do
  "$VAKHUM" --quiet mesh convert "$work/octahedron.stl" "$work/octahedron.$format"
  out=$("$VAKHUM" mesh distance "$work/octahedron.stl" "$work/octahedron.$format" --json)
  check "mesh convert to .$format keeps the geometry (distance 0)" python3 -c "
import json,sys; d=json.loads(sys.argv[1]); sys.exit(0 if d['hausdorff_mm'] < 1e-9 else 1)" "$out"
done
printf 'solid broken\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n' >"$work/broken.stl"
message=$("$VAKHUM" mesh convert "$work/broken.stl" "$work/broken.ply" 2>&1)
check "truncated ASCII STL: exit 3" test $? -eq 3
check "truncated ASCII STL: message names the file" contains "$message" "broken.stl"
check "truncated ASCII STL: nothing written" test ! -e "$work/broken.ply"

# ct: an empty folder is reported, not a crash
mkdir -p "$work/empty"
message=$("$VAKHUM" ct info "$work/empty" 2>&1)
check "ct info on an empty folder: exit 4" test $? -eq 4
check "ct info on an empty folder: says so" contains "$message" "no DICOM CT image found"

# animate: the example trial's segments as glTF and as H-Anim VRML in HANIMsimulation/
"$VAKHUM" --quiet animate "$work/anim/vakhum_example-walking.pgd" -o "$work/anim/walking_seg.glb"
check "animate writes a glTF 2.0 binary (magic, version 2, length, JSON then BIN chunk, 7 moving joints)" python3 -c "
import json, struct, sys
data = open(sys.argv[1], 'rb').read()
magic, version, length = struct.unpack_from('<4sII', data, 0)
json_length, json_type = struct.unpack_from('<II', data, 12)
doc = json.loads(data[20:20 + json_length])
bin_length, bin_type = struct.unpack_from('<II', data, 20 + json_length)
ok = (magic, version, length) == (b'glTF', 2, len(data)) and json_type == 0x4E4F534A and bin_type == 0x004E4942
ok = ok and 28 + json_length + bin_length == len(data) and doc['asset']['version'] == '2.0'
sys.exit(0 if ok and len(doc['animations'][0]['channels']) == 14 else 1)" "$work/anim/walking_seg.glb"
"$VAKHUM" --quiet animate "$work/anim/vakhum_example-walking.pgd" --smooth -o "$work/anim"
check "animate --smooth into a folder: HANIMsimulation/<trial>_seg_sm.wrl" \
  test -s "$work/anim/HANIMsimulation/vakhum_example-walking_seg_sm.wrl"
out=$("$VAKHUM" --quiet mesh info "$work/anim/HANIMsimulation/vakhum_example-walking_seg_sm.wrl" --json)
check "the H-Anim file reads back as a mesh of the 7 segments" python3 -c "
import json,sys; i=json.loads(sys.argv[1]); sys.exit(0 if i['facets'] > 0 and i['components'] == 7 else 'facets %s, components %s' % (i['facets'], i['components']))" "$out"
message=$("$VAKHUM" animate "$work/anim/vakhum_example-walking.pgd" -o "$work/anim/walking.obj" 2>&1)
check "animate to an unknown format: exit 2, nothing written" test $? -eq 2 -a ! -e "$work/anim/walking.obj"
check "animate to an unknown format: the message names the extension" contains "$message" ".obj"

for command in "mesh info" "mesh distance" "mesh convert" "mesh decimate" "ct info" "ct slice" "ct export" \
               "landmarks frames" "landmarks reframe" "landmarks reorder" "skeleton vrml" "skeleton assemble" \
               "skeleton register" "animate"; do
  # shellcheck disable=SC2086
  out=$("$VAKHUM" $command --help 2>&1)
  check "help '$command' has the usage line of 'vakhum $command'" contains "$out" "Usage: vakhum $command [OPTIONS]"
  check "help '$command' has an example of 'vakhum $command'" grep -q "xample.*vakhum $command " <<<"$out"
done

# zip archives read in place: ARCHIVE.zip/MEMBER for a file, an archive (or a folder in one) for a folder
zipdir="$work/zip"
mkdir -p "$zipdir/loose/ct/seq2" "$zipdir/out"
"$VAKHUM" --quiet mesh convert "$work/octahedron.obj" "$zipdir/loose/femur.stl" >/dev/null
PYTHONPATH="$(dirname "${BASH_SOURCE[0]}")" python3 - "$zipdir" <<'PY'
import dicom_fixture, os, struct, sys, zipfile
top = sys.argv[1]
loose = os.path.join(top, "loose")

def slice_file(z, instance):  # an 8 x 8 CT image at z, bone (1000 HU) in the middle
    root = "1.2.826.0.1.3680043.2.1125.77"
    pixels = b"".join(struct.pack("<h", 2024 if 2 <= r < 6 and 2 <= c < 6 else 24) for r in range(8) for c in range(8))
    return dicom_fixture.ct_slice(root + ".3.%d" % instance, root + ".1", root + ".2", root + ".4", 2, instance,
                                  (-3.5, -3.5, z), 8, 1, 1, pixels)

for i, z in enumerate([3, 0, 4, 1, 2]):  # file order is not slice order
    with open(os.path.join(loose, "ct", "seq2", "IM%d" % (i + 1)), "wb") as out:
        out.write(slice_file(z, i + 1))

def archive(name, members, method=zipfile.ZIP_DEFLATED):
    with zipfile.ZipFile(os.path.join(top, name), "w", method) as z:
        for member, path in members:
            z.write(path, member)

femur = os.path.join(loose, "femur.stl")
archive("A.zip", [("femur.stl", femur), ("bones/femur.stl", femur)])
archive("ct.zip", [("seq2/IM%d" % i, os.path.join(loose, "ct", "seq2", "IM%d" % i)) for i in range(1, 6)])
# bad.zip: femur.stl stored, one byte of its data flipped (CRC error)
archive("bad.zip", [("femur.stl", femur)], zipfile.ZIP_STORED)
with zipfile.ZipFile(os.path.join(top, "bad.zip")) as z:
    info = z.getinfo("femur.stl")
raw = bytearray(open(os.path.join(top, "bad.zip"), "rb").read())
name_length, extra_length = struct.unpack_from("<HH", raw, info.header_offset + 26)
raw[info.header_offset + 30 + name_length + extra_length + 100] ^= 0x40
open(os.path.join(top, "bad.zip"), "wb").write(bytes(raw))
PY
check "zip fixtures written" test -s "$zipdir/A.zip" -a -s "$zipdir/ct.zip" -a -s "$zipdir/bad.zip"

out=$("$VAKHUM" mesh info "$zipdir/A.zip/femur.stl" 2>&1)
check "mesh info A.zip/femur.stl: exit 0" test $? -eq 0
check "mesh info A.zip/femur.stl names the member" test "$(head -1 <<<"$out")" = "$zipdir/A.zip/femur.stl"
loose_out=$("$VAKHUM" mesh info "$zipdir/loose/femur.stl" 2>&1)
check "mesh info of a member equals that of the loose file" test "$(tail -n +2 <<<"$out")" = "$(tail -n +2 <<<"$loose_out")"
out=$("$VAKHUM" mesh info "$zipdir/A.zip/bones/femur.stl" --json)
loose_out=$("$VAKHUM" mesh info "$zipdir/loose/femur.stl" --json)
check "mesh info --json of a member in a folder of the archive equals the loose one" python3 -c "
import json,sys; a=json.loads(sys.argv[1]); b=json.loads(sys.argv[2])
ok = a.pop('file').endswith('A.zip/bones/femur.stl') and b.pop('file').endswith('loose/femur.stl') and a == b
sys.exit(0 if ok and a['facets'] == 8 else 1)" "$out" "$loose_out"
"$VAKHUM" --quiet mesh convert "$zipdir/A.zip/femur.stl" "$zipdir/out/femur.ply" >/dev/null
out=$("$VAKHUM" mesh distance "$zipdir/A.zip/femur.stl" "$zipdir/out/femur.ply" --json)
check "mesh convert from a member keeps the geometry (distance 0)" python3 -c "
import json,sys; d=json.loads(sys.argv[1]); sys.exit(0 if d['hausdorff_mm'] < 1e-9 else 1)" "$out"
rm -f "$zipdir/out/femur.ply"

out=$("$VAKHUM" ct info "$zipdir/ct.zip" 2>&1)
check "ct info ct.zip: exit 0" test $? -eq 0
check "ct info ct.zip: 5 images, 1 dataset" contains "$out" "$zipdir/ct.zip: 5 file(s), 5 image(s), 1 dataset(s)"
loose_out=$("$VAKHUM" ct info "$zipdir/loose/ct" 2>&1)
check "ct info of the archive equals that of the loose folder" \
  test "$(sed 1d <<<"$out" | sed "s|$zipdir/ct.zip|CT|g")" = "$(sed 1d <<<"$loose_out" | sed "s|$zipdir/loose/ct|CT|g")"
# DICOM is a module loaded on first use (docs/building.md "Loadable modules"):
# without it the command fails as a broken installation (exit 1), once, and
# names the module, instead of listing every file as a problem; the start-up
# of a command without DICOM never loads it.
mkdir -p "$work/no_modules"
message=$(VAKHUM_MODULE_DIR="$work/no_modules" "$VAKHUM" ct info "$zipdir/loose/ct" 2>&1)
check "ct info without the DICOM module: exit 1" test $? -eq 1
check "ct info without the DICOM module: one line naming it" \
  test "$(grep -c . <<<"$message")" -eq 1 -a "${message#vakhum: error: DICOM needs the module $work/no_modules/vakhum_dicom.so, which cannot be loaded: }" != "$message"
check "ct info without the DICOM module: the loader's reason" contains "$message" "No such file or directory"
check "--version without the modules" env VAKHUM_MODULE_DIR="$work/no_modules" "$VAKHUM" --version
check "GDCM and libpq are not loaded at start-up" \
  test "$(LD_DEBUG=libs "$VAKHUM" --version 2>&1 | grep -c 'calling init: .*lib\(gdcm\|pq\)')" -eq 0
check "the DICOM module is found when vakhum is run from PATH" \
  env PATH="$(dirname "$VAKHUM"):$PATH" vakhum --quiet ct info "$zipdir/loose/ct"
check "GDCM is loaded for DICOM" \
  test "$(LD_DEBUG=libs "$VAKHUM" ct info "$zipdir/loose/ct" 2>&1 | grep -c 'calling init: .*libgdcmDICT')" -eq 1
check "mesh info without the modules" env VAKHUM_MODULE_DIR="$work/no_modules" "$VAKHUM" --quiet mesh info "$zipdir/loose/femur.stl"
out=$("$VAKHUM" ct info "$zipdir/ct.zip/seq2" --json 2>&1)
check "ct info on a folder inside the archive" python3 -c "
import json,sys; i=json.loads(sys.argv[1]); sys.exit(0 if i['images'] == 5 else 1)" "$out"
"$VAKHUM" --quiet ct export "$zipdir/ct.zip" -o "$zipdir/out/ct.nrrd"
"$VAKHUM" --quiet ct export "$zipdir/loose/ct" -o "$zipdir/out/loose.nrrd"
check "ct export from the archive equals the export of the loose folder" cmp -s "$zipdir/out/ct.nrrd" "$zipdir/out/loose.nrrd"
rm -f "$zipdir/out/ct.nrrd" "$zipdir/out/loose.nrrd"

message=$("$VAKHUM" mesh info "$zipdir/bad.zip/femur.stl" 2>&1)
check "damaged member: exit 3" test $? -eq 3
check "damaged member: the archive, the member and why" \
  contains "$message" "vakhum: error: $zipdir/bad.zip: member 'femur.stl': CRC error: the data are damaged"
message=$("$VAKHUM" mesh convert "$zipdir/bad.zip/femur.stl" "$zipdir/out/out.ply" 2>&1)
check "damaged member, mesh convert: exit 3" test $? -eq 3
check "damaged member, mesh convert: message names the archive and the member" \
  contains "$message" "$zipdir/bad.zip: member 'femur.stl'"
message=$("$VAKHUM" mesh decimate "$zipdir/bad.zip/femur.stl" -o "$zipdir/out/out.stl" --facets 4 2>&1)
check "damaged member, mesh decimate: exit 3" test $? -eq 3
check "damaged member, mesh decimate: message names the archive and the member" \
  contains "$message" "$zipdir/bad.zip: member 'femur.stl'"
check "damaged member: no output and no temporary file" test -z "$(ls -A "$zipdir/out")"

message=$("$VAKHUM" mesh info "$zipdir/A.zip/tibia.stl" 2>&1)
check "missing member: exit 2" test $? -eq 2
check "missing member: says so" contains "$message" "no such file (or archive member): $zipdir/A.zip/tibia.stl"
message=$("$VAKHUM" mesh info "$zipdir/A.zip/../loose/femur.stl" 2>&1)
check "'..' after an archive is refused (exit 2), not followed on the file system" test $? -eq 2
check "'..' after an archive: no such member, named" contains "$message" "no such file (or archive member): $zipdir/A.zip/../loose/femur.stl"
message=$("$VAKHUM" ct info "$zipdir/ct.zip/seq9" 2>&1)
check "missing folder inside an archive: exit 2" test $? -eq 2
check "missing folder inside an archive: the message names it" contains "$message" "$zipdir/ct.zip/seq9"

# Issue 13 §2: the CLI's promises (exit codes, outputs all or none, one error format)
p2="$work/promises"
mkdir -p "$p2"
trial="$work/anim/vakhum_example-walking.pgd"  # the example trial, all seven segments
nothing_left() { test -z "$(ls -A "$1")"; }   # no output and no staging folder

# 1. pgd info|pose|simulate refuse what is not a PGD file (exit 3, FILE:LINE); a gzipped PGD is read
echo "hello world" >"$p2/hello.pgd"
: >"$p2/empty.pgd"
printf '\x89PNG\r\n\x1a\n\0\0\0\rIHDR' >"$p2/image.pgd"
for name in hello empty image; do
  for command in info "pose --frame 1" "simulate -o $p2/out/x.csv"; do
    mkdir -p "$p2/out"
    # shellcheck disable=SC2086
    message=$("$VAKHUM" pgd $command "$p2/$name.pgd" 2>&1)
    status=$?
    check "pgd ${command%% *} $name.pgd: exit 3" test "$status" -eq 3
    check "pgd ${command%% *} $name.pgd: 'not a PGD file' with the line" contains "$message" "$name.pgd:"
    check "pgd ${command%% *} $name.pgd: says it is not a PGD file" contains "$message" "not a PGD file"
    check "pgd ${command%% *} $name.pgd: nothing written" nothing_left "$p2/out"
  done
done
message=$("$VAKHUM" pgd info "$p2/hello.pgd" 2>&1)
check "hello world: line 1, what was expected and found" \
  contains "$message" "hello.pgd:1: not a PGD file: expected a '!' record (!CAL, !URP, !DOF ...), found 'hello world'"
gzip -c "$work/guide.pgd" >"$p2/guide.pgd.gz"
out=$("$VAKHUM" pgd info "$p2/guide.pgd.gz" 2>&1)
check "a gzipped PGD is read: frames 174" contains "$out" "frames 174"
out=$("$VAKHUM" pgd pose "$p2/guide.pgd.gz" --segment RTH --frame 174 2>&1)
check "a gzipped PGD is read: d_rthigh174" contains "$out" "1821.202924"

# 2. outputs never create folders unless asked (--mkdir)
message=$("$VAKHUM" animate "$trial" -o "$p2/nonexistent/x.glb" 2>&1)
check "animate -o into a missing folder: exit 2" test $? -eq 2
check "animate -o into a missing folder: the folder is not created" test ! -e "$p2/nonexistent"
check "animate -o into a missing folder: says so, and how" contains "$message" "no such folder '$p2/nonexistent'; --mkdir creates it"
"$VAKHUM" --quiet animate "$trial" --mkdir -o "$p2/made/x.glb"
check "animate --mkdir creates the folder" test "$(head -c 4 "$p2/made/x.glb")" = "glTF"
"$VAKHUM" animate "$trial" -o "$p2/no/folder/" >/dev/null 2>&1
check "animate -o FOLDER/ in a missing folder: exit 2, nothing created" test $? -eq 2 -a ! -e "$p2/no"
"$VAKHUM" --quiet animate "$trial" -o "$p2/folder/"
check "animate -o FOLDER/: the folder itself is made, with HANIMsimulation/ in it" \
  test -s "$p2/folder/HANIMsimulation/vakhum_example-walking_seg.wrl"
rm -rf "$p2/made" "$p2/folder"

# 3. all outputs of a command are checked first and committed together, or none are
printf 'subject\tsegment\ttx\tty\ttz\tdx\tdy\tdz\nsubject006\tright_thigh\t0\t0\t0\t0\t0\t0\n' >"$p2/table3.tsv"
cp "$work/octahedron.stl" "$p2/femur_r.stl"
mkdir -p "$p2/anim"
"$VAKHUM" animate "$trial" --bones "$p2/table3.tsv" --mesh "$p2/femur_r.stl" -o "$p2/anim/bon.wrl" \
  --bake "$p2/nodir/b.bin" >/dev/null 2>&1
check "animate --bake into a missing folder: exit 2" test $? -eq 2
check "animate --bake into a missing folder: no .wrl either" nothing_left "$p2/anim"
"$VAKHUM" --quiet animate "$trial" --bones "$p2/table3.tsv" --mesh "$p2/femur_r.stl" -o "$p2/anim/bon.wrl" \
  --bake "$p2/anim/b.bin"
check "animate --bake: the .wrl and the bake, and nothing else" \
  test -s "$p2/anim/bon.wrl" -a -s "$p2/anim/b.bin" -a "$(ls -A "$p2/anim" | wc -l)" -eq 2
ct="$zipdir/loose/ct"
mkdir -p "$p2/slice"
"$VAKHUM" ct slice "$ct" --svg "$p2/nodir/x.svg" -o "$p2/slice/ok.png" >/dev/null 2>&1
check "ct slice --svg into a missing folder: exit 2" test $? -eq 2
check "ct slice --svg into a missing folder: no PNG either" nothing_left "$p2/slice"
"$VAKHUM" --quiet ct slice "$ct" --plane axial --svg "$p2/slice/x.svg" --csv "$p2/slice/x.csv" --hu16 "$p2/slice/hu.png" \
  -o "$p2/slice/ok.png"
check "ct slice: PNG, 16-bit PNG, SVG and CSV, and nothing else" test "$(ls -A "$p2/slice" | wc -l)" -eq 4
check "ct slice: the PNG is a PNG" test "$(head -c 4 "$p2/slice/ok.png" | tail -c 3)" = "PNG"
# assemble: the moved bone cannot be written as binary SURF (1e300 mm is beyond float32),
# after the upper bone's copy was made: neither is left.
"$VAKHUM" --quiet mesh convert "$work/octahedron.stl" "$p2/tibia_r.surf" --ascii
printf '1 0 0 1e300\n0 1 0 0\n0 0 1 0\n' >"$p2/far.txt"
"$VAKHUM" skeleton assemble --up "$p2/femur_r.stl" --low "$p2/tibia_r.surf" --alignment "$p2/far.txt" \
  -o "$p2/aligned" >/dev/null 2>&1
check "assemble failing on its second bone: exit 4" test $? -eq 4
check "assemble failing on its second bone: no output folder, no copy" test ! -e "$p2/aligned"
check "assemble failing: no staging folder left" test -z "$(find "$p2" -maxdepth 1 -name '.vakhum-*')"
printf '1 0 0 10\n0 1 0 0\n0 0 1 0\n' >"$p2/C.txt"
"$VAKHUM" --quiet skeleton assemble --up "$p2/femur_r.stl" --low "$p2/tibia_r.surf" --alignment "$p2/C.txt" -o "$p2/aligned"
check "assemble: both bones, in the folder it made" test -s "$p2/aligned/femur_r.stl" -a -s "$p2/aligned/tibia_r.surf"
"$VAKHUM" skeleton assemble --up "$p2/femur_r.stl" --alignment "$p2/C.txt" -o "$p2/no/aligned" >/dev/null 2>&1
check "assemble into a folder whose parent is missing: exit 2" test $? -eq 2 -a ! -e "$p2/no"
"$VAKHUM" skeleton vrml --up "$p2/femur_r.stl" --alignment "$p2/C.txt" -o "$p2/no/full.wrl" >/dev/null 2>&1
check "skeleton vrml -o into a missing folder: exit 2, nothing made" test $? -eq 2 -a ! -e "$p2/no"
"$VAKHUM" demo -o "$p2/no/demo" >/dev/null 2>&1
check "demo -o in a missing folder: exit 2, nothing made" test $? -eq 2 -a ! -e "$p2/no"
rm -rf "$p2/no"

# 7. exit codes: command-line mistakes are 2, found before any input is read
message=$("$VAKHUM" mesh convert "$work/octahedron.obj" "$p2/a.xyz" 2>&1)
check "mesh convert to .xyz: exit 2" test $? -eq 2
check "mesh convert to .xyz: names the format" contains "$message" "unknown output format '.xyz'"
"$VAKHUM" mesh convert "$work/broken.stl" "$p2/a.xyz" >/dev/null 2>&1
check "mesh convert to .xyz from a broken file: exit 2 (the output is checked first)" test $? -eq 2
"$VAKHUM" mesh convert "$work/broken.stl" "$p2/nodir/a.stl" >/dev/null 2>&1
check "mesh convert into a missing folder: exit 2 before the input is read" test $? -eq 2
"$VAKHUM" pgd simulate "$p2/hello.pgd" --assign garbage -o "$p2/x.csv" >/dev/null 2>&1
check "pgd simulate --assign garbage: exit 2 before the input is read" test $? -eq 2
"$VAKHUM" pgd info "$p2/hello.pgd" --assign garbage >/dev/null 2>&1
check "pgd info --assign garbage: exit 2" test $? -eq 2
"$VAKHUM" animate "$p2/hello.pgd" --bones "$p2/table3.tsv" --mesh "$p2/femur_r.stl" --assign garbage -o "$p2/x.glb" >/dev/null 2>&1
check "animate --assign garbage: exit 2" test $? -eq 2
"$VAKHUM" skeleton register "$p2/hello.pgd" "$p2/femur_r.stl" --assign garbage -o "$p2/reg" >/dev/null 2>&1
check "skeleton register --assign garbage: exit 2 before the table is read" test $? -eq 2 -a ! -e "$p2/reg"
"$VAKHUM" pgd pose "$p2/hello.pgd" -o "$p2/nodir/poses.csv" >/dev/null 2>&1
check "pgd pose -o into a missing folder: exit 2 before the input is read" test $? -eq 2
message=$("$VAKHUM" ct slice "$work/empty" -o "$p2/x.jpg" 2>&1)
check "ct slice -o x.jpg: exit 2 (a PNG is written, never a .jpg), before the folder is read" test $? -eq 2
check "ct slice -o x.jpg: says what is expected" contains "$message" "expected .png"
message=$("$VAKHUM" pgd pose "$work/guide.pgd" --segment XYZ --frame 1 2>&1)
check "--segment XYZ: exit 2" test $? -eq 2
check "--segment XYZ: unknown segment code" contains "$message" "unknown segment code 'XYZ'"
"$VAKHUM" mesh decimate "$work/octahedron.stl" -o "$p2/x.stl" --resolution small --bone wing >/dev/null 2>&1
check "--bone that is not in Table 2: exit 2" test $? -eq 2

# 8. one format for every command-line error: "vakhum: error: ..." and a hint, exit 2
usage_error() {  # usage_error NAME HINT_COMMAND ARGS...: exit 2, the prefix, the hint, a short message
  local name=$1 hint=$2 message status
  shift 2
  message=$("$VAKHUM" "$@" 2>&1)
  status=$?
  check "$name: exit 2" test "$status" -eq 2
  check "$name: 'vakhum: error:' first" test "${message:0:14}" = "vakhum: error:"
  check "$name: hint" contains "$message" "Run '$hint --help'"
  check "$name: short (no 300-digit limit)" test "${#message}" -lt 300
}
usage_error "--frame 0" "vakhum pgd pose" pgd pose "$work/guide.pgd" --segment RTH --frame 0
usage_error "vakhum nosuch" "vakhum" nosuch
usage_error "vakhum pgd nosuch" "vakhum pgd" pgd nosuch
usage_error "ct slice --at abc" "vakhum ct slice" ct slice "$ct" --at abc -o "$p2/x.png"
usage_error "--smooth 0" "vakhum animate" animate "$trial" --smooth 0 -o "$p2/x.glb"
usage_error "--frame without -o or a frame" "vakhum pgd pose" pgd pose "$work/guide.pgd"
usage_error "animate -o missing folder" "vakhum animate" animate "$trial" -o "$p2/nonexistent/x.glb"
check "vakhum nosuch names the word" contains "$("$VAKHUM" nosuch 2>&1)" "unknown command 'nosuch'"
check "--frame 0 says frames start at 1" contains "$("$VAKHUM" pgd pose "$work/guide.pgd" --frame 0 2>&1)" "from 1"
check "--at abc: not a number" contains "$("$VAKHUM" ct slice "$ct" --at abc -o "$p2/x.png" 2>&1)" "--at: 'abc' is not a number"

# 9. pgd pose --frame N without --segment: every segment with a DOF record
out=$("$VAKHUM" pgd pose "$trial" --frame 174)
check "pose --frame without --segment: exit 0" test $? -eq 0
check "pose --frame without --segment: all seven segments" test "$(grep -c '^segment ' <<<"$out")" -eq 7
check "pose --frame without --segment: the right thigh's d_174" contains "$out" "R_rthigh174"
out=$("$VAKHUM" pgd pose "$trial" --frame 174 --json)
check "pose --frame --json without --segment: an array of 7" python3 -c "
import json,sys; a=json.loads(sys.argv[1]); sys.exit(0 if len(a)==7 and a[1]['segment']=='RTH' else 1)" "$out"

# db: the same rules
mkdir -p "$p2/tree/DOC" "$p2/tree/DATA"
"$VAKHUM" db ls "$p2/tree" >/dev/null 2>&1
check "db ls before db index: exit 2" test $? -eq 2
"$VAKHUM" db index "$p2/tree" --catalog "$p2/nodir/c.sqlite" >/dev/null 2>&1
check "db index --catalog in a missing folder: exit 2, no folder made" test $? -eq 2 -a ! -e "$p2/nodir"
"$VAKHUM" --quiet db index "$p2/tree" >/dev/null
"$VAKHUM" db ls "$p2/tree" --side up >/dev/null 2>&1
check "db ls --side up: exit 2" test $? -eq 2
"$VAKHUM" db get "$p2/tree" DOC/x.pdf -o "$p2/nodir/x.pdf" >/dev/null 2>&1
check "db get -o into a missing folder: exit 2" test $? -eq 2

# Issue 13 §2, items 4-6 and 10-14: subjects, table frames, segments without DOF, the
# alignment's name, progress in logs, contour points, viewpoints, shells
p3="$work/promises_b"
mkdir -p "$p3"
# spheres OUT.obj CX,CY,CZ,R,RINGS,SEGMENTS...: UV spheres, one shell each, outward; with RINGS
# even, the equator ring lies exactly at z = CZ.
spheres() {
  python3 - "$@" <<'PY'
import math, sys
out, base = open(sys.argv[1], "w"), 0
for spec in sys.argv[2:]:
    cx, cy, cz, r, rings, segs = (float(x) for x in spec.split(","))
    rings, segs = int(rings), int(segs)
    verts = [(cx, cy, cz - r)]
    for j in range(1, rings):
        t = math.pi * j / rings
        z = cz if 2 * j == rings else cz - r * math.cos(t)
        verts += [(cx + r * math.sin(t) * math.cos(2 * math.pi * i / segs),
                   cy + r * math.sin(t) * math.sin(2 * math.pi * i / segs), z) for i in range(segs)]
    verts.append((cx, cy, cz + r))
    out.writelines("v %.17g %.17g %.17g\n" % v for v in verts)
    ring = lambda j, i: base + 2 + (j - 1) * segs + i % segs
    for i in range(segs):
        out.write("f %d %d %d\nf %d %d %d\n" % (base + 1, ring(1, i + 1), ring(1, i),
                                              base + len(verts), ring(rings - 1, i), ring(rings - 1, i + 1)))
    for j in range(1, rings - 1):
        for i in range(segs):
            a, b, c, d = ring(j, i), ring(j, i + 1), ring(j + 1, i + 1), ring(j + 1, i)
            out.write("f %d %d %d\nf %d %d %d\n" % (a, b, c, a, c, d))
    base += len(verts)
PY
}

# 4. skeleton table: an unknown subject is exit 4 with the table's subjects, as register says
printf 'subject\tsegment\ttx\tty\ttz\tdx\tdy\tdz\nsubject006\tpelvis\t69.2822\t-69.2822\t69.2822\t184.717\t-1483\t-220.116\nsubject001\tpelvis\t0\t0\t0\t1\t2\t3\n' >"$p3/t3.tsv"
message=$("$VAKHUM" skeleton table "$p3/t3.tsv" --subject subject002 2>&1)
check "skeleton table, unknown subject: exit 4" test $? -eq 4
check "skeleton table, unknown subject: the table's subjects" contains "$message" "$p3/t3.tsv: no subject subject002 in the registration table; its subjects: subject006 subject001"
"$VAKHUM" skeleton table "$p3/t3.tsv" --subject subject002 --tsv "$p3/t3_out.tsv" >/dev/null 2>&1
check "skeleton table --tsv, unknown subject: exit 4, nothing written" test $? -eq 4 -a ! -e "$p3/t3_out.tsv"
message=$("$VAKHUM" skeleton register "$p3/t3.tsv" --subject 2 "$work/octahedron.stl" -o "$p3" 2>&1)
check "skeleton register, unknown subject: the same rule, exit 4" test $? -eq 4
check "skeleton register, unknown subject: the same message" contains "$message" "no subject subject002 (given as 2)"
message=$("$VAKHUM" skeleton table "$p3/t3.tsv" 2>&1)
check "skeleton table, two subjects and no --subject: says so" contains "$message" "holds several subjects (subject006 subject001): choose one with --subject"
out=$("$VAKHUM" skeleton table "$p3/t3.tsv" --subject S6 --json)
check "skeleton table --subject S6: subject006's pelvis, d_CT of Table 3" python3 -c "
import json,sys; t=json.loads(sys.argv[1]); sys.exit(0 if len(t)==1 and t[0]['subject']=='subject006' and t[0]['d_CT']==[184.717,-1483,-220.116] else 1)" "$out"

# 5. landmarks reorder: a Table 6 as the input or a Table 7 as --global is refused, naming the file
message=$("$VAKHUM" landmarks reorder "$work/table6.tsv" --global "$work/table6.tsv" -o "$p3/t8.tsv" 2>&1)
check "reorder, Table 6 as the input: exit 4" test $? -eq 4
check "reorder, Table 6 as the input: the file and its frame" contains "$message" "vakhum: error: $work/table6.tsv: the table is in one global frame, not in anatomical frames"
message=$("$VAKHUM" landmarks reorder "$work/table7.tsv" --global "$work/table7.tsv" -o "$p3/t8.tsv" 2>&1)
check "reorder, Table 7 as --global: exit 4" test $? -eq 4
check "reorder, Table 7 as --global: the file and its frame" contains "$message" "vakhum: error: $work/table7.tsv: the table is in anatomical frames, not in one global frame"
"$VAKHUM" landmarks reorder "$work/table6.tsv" --global "$work/table7.tsv" -o "$p3/t8.tsv" >/dev/null 2>&1
check "reorder, the two tables swapped: exit 4" test $? -eq 4
"$VAKHUM" landmarks reorder "$work/table6.tsv" -o "$p3/t8.tsv" >/dev/null 2>&1
check "reorder, Table 6 without --global: exit 4, nothing written" test $? -eq 4 -a ! -e "$p3/t8.tsv"

# 6. a segment without its DOF record: said once per segment; exit 4 unless --allow-missing
awk '/^!/ {skip = ($0 ~ /^!DOFRSH/)} !skip' "$work/anim/vakhum_example-walking.pgd" >"$p3/no_rsh.pgd"
check "fixture: the example trial without !DOFRSH" test "$(grep -c '^!DOF' "$p3/no_rsh.pgd")" -eq 6
message=$("$VAKHUM" pgd simulate "$p3/no_rsh.pgd" -o "$p3/sim.csv" 2>&1)
check "simulate without RSH's DOF: exit 4, nothing written" test $? -eq 4 -a ! -e "$p3/sim.csv"
check "simulate without RSH's DOF: one message naming the segment" test "$(grep -c 'RSH' <<<"$message")" -eq 1
check "simulate without RSH's DOF: says what is missing and the way on" contains "$message" "segment RSH (right shank) has no DOF record (its landmarks RYT RHF RLR RMR RTT RMM RLM): it cannot move (Eq. 4-5 need both records); --allow-missing goes on without it"
message=$("$VAKHUM" pgd simulate "$p3/no_rsh.pgd" --allow-missing -o "$p3/sim.csv" 2>&1)
check "simulate --allow-missing: exit 0" test $? -eq 0
check "simulate --allow-missing: one note for the segment, none per landmark" test "$(grep -c 'RSH\|RTT' <<<"$message")" -eq 1
check "simulate --allow-missing: no RSH rows" test "$(grep -c ',RSH,' "$p3/sim.csv")" -eq 0 -a "$(grep -c ',RTH,' "$p3/sim.csv")" -gt 0
message=$("$VAKHUM" animate "$p3/no_rsh.pgd" -o "$p3/walk.glb" 2>&1)
check "animate without RSH's DOF: exit 4, nothing written (no floating foot)" test $? -eq 4 -a ! -e "$p3/walk.glb"
check "animate without RSH's DOF: names the segment" contains "$message" "segment RSH (right shank) has no DOF record"
out=$("$VAKHUM" animate "$p3/no_rsh.pgd" --allow-missing -o "$p3/walk.glb" --json 2>"$p3/animate.err")
check "animate --allow-missing: exit 0" test $? -eq 0
check "animate --allow-missing: says the segment is not drawn" contains "$(cat "$p3/animate.err")" "segment RSH (right shank) has no DOF record (its landmarks RYT RHF RLR RMR RTT RMM RLM): not drawn"
check "animate --allow-missing: no r_knee joint, the rest drawn" python3 -c "
import json,sys; j=[x['joint'] for x in json.loads(sys.argv[1])['joints']]; sys.exit(0 if 'r_knee' not in j and 'r_ankle' in j and len(j)==7 else 1)" "$out"

# 10. a non-rigid alignment is named in its error, not the output
printf '1 0 0 0\n0 1.05 0 0\n0 0 1 0\n' >"$p3/stretched.txt"
"$VAKHUM" --quiet mesh convert "$work/octahedron.obj" "$p3/tibia_r.wrl"
message=$("$VAKHUM" skeleton vrml --low "$p3/tibia_r.wrl" --alignment "$p3/stretched.txt" -o "$p3/full.wrl" 2>&1)
check "skeleton vrml, non-rigid C: exit 4, nothing written" test $? -eq 4 -a ! -e "$p3/full.wrl"
check "skeleton vrml, non-rigid C: the alignment file named" contains "$message" "vakhum: error: $p3/stretched.txt: the alignment is not rigid"
check "skeleton vrml, non-rigid C: the output not named" test "$(grep -c 'full.wrl' <<<"$message")" -eq 0

# 11. progress: whole lines in a log (a line every 10 % at most), a bar on a terminal only, nothing with --quiet
"$VAKHUM" mesh distance "$work/octahedron.obj" "$work/octahedron.obj" --samples 12000000 --threads 1 >/dev/null 2>"$p3/progress.log"
check "progress into a file: no carriage return" test "$(tr -cd '\r' <"$p3/progress.log" | wc -c)" -eq 0
check "progress into a file: whole lines, each at least 10 % past the one before" python3 -c "
import re,sys; p=[int(m) for m in re.findall(r'^mesh distance: (\d+)%$', open(sys.argv[1]).read(), re.M)]
sys.exit(0 if all(b - a >= 10 or b == 100 for a, b in zip(p, p[1:])) and len(p) == len(set(p)) else p)" "$p3/progress.log"
"$VAKHUM" --quiet mesh distance "$work/octahedron.obj" "$work/octahedron.obj" --samples 12000000 --threads 1 >/dev/null 2>"$p3/quiet.log"
check "progress with --quiet: nothing on stderr" test ! -s "$p3/quiet.log"
if command -v script >/dev/null; then
  script -qec "\"$VAKHUM\" mesh distance \"$work/octahedron.obj\" \"$work/octahedron.obj\" --samples 12000000 --threads 1 >/dev/null" /dev/null >"$p3/tty.log" 2>&1
  if [ -s "$p3/progress.log" ]; then  # long enough to show progress at all
    check "progress on a terminal: a bar redrawn in place" grep -q $'\rmesh distance: \\[' "$p3/tty.log"
  fi
fi

# 11b. threads: one global --threads (before or after the command) and VAKHUM_THREADS (io/parallel.h)
spheres "$p3/apart.obj" 0,0,0,10,24,48 1200,40,-30,8,20,40  # two balls 1.2 m apart: more than one block of work
one=$("$VAKHUM" --quiet --threads 1 mesh distance "$work/octahedron.obj" "$p3/apart.obj" --json)
three=$("$VAKHUM" --quiet mesh distance "$work/octahedron.obj" "$p3/apart.obj" --json --threads 3)
from_environment=$(VAKHUM_THREADS=2 "$VAKHUM" --quiet mesh distance "$work/octahedron.obj" "$p3/apart.obj" --json)
check "--threads 1, --threads 3 after the command and VAKHUM_THREADS=2 give the same distances" \
  test -n "$one" -a "$one" = "$three" -a "$one" = "$from_environment"
message=$(VAKHUM_THREADS=many "$VAKHUM" --quiet mesh distance "$work/octahedron.obj" "$p3/apart.obj" 2>&1)
check "VAKHUM_THREADS=many: exit 4" test $? -eq 4
check "VAKHUM_THREADS=many: the variable named" contains "$message" "vakhum: error: VAKHUM_THREADS='many'"
check "--threads x: a command-line error" exits 2 "$VAKHUM" --threads x mesh distance "$work/octahedron.obj" "$p3/apart.obj"

# 12. ct slice: a plane through mesh vertices gives each vertex once, no consecutive duplicates
spheres "$p3/ball.obj" 0,0,2,3,8,16  # its equator ring lies in the axial plane z = 2
"$VAKHUM" --quiet ct slice "$zipdir/loose/ct" --plane axial --at 2 --overlay "$p3/ball.obj" --csv "$p3/contour.csv" \
  --svg "$p3/contour.svg" -o "$p3/slice.png"
check "ct slice through mesh vertices: 16 contour points, none repeated" python3 -c "
import csv,sys; rows=list(csv.DictReader(open(sys.argv[1]))); p=[(r['contour'],r['x'],r['y'],r['z']) for r in rows]
sys.exit(0 if len(p)==16 and all(a!=b for a,b in zip(p, p[1:]+p[:1])) else '%d points: %s' % (len(p), p))" "$p3/contour.csv"
check "ct slice through mesh vertices: the SVG polygon has the 16 points" python3 -c "
import re,sys; s=open(sys.argv[1]).read(); m=re.findall(r'points=\"([^\"]*)\"', s)
sys.exit(0 if len(m)==1 and len(m[0].split())==16 else m)" "$p3/contour.svg"

# 13. every animation has a camera framing the whole motion; --ground adds a ground plane
"$VAKHUM" --quiet animate "$work/anim/vakhum_example-walking.pgd" --ground -o "$p3/walk_ground.glb"
check "animate .glb: a perspective camera node in the scene, and the ground" python3 -c "
import json,struct,sys; d=open(sys.argv[1],'rb').read(); n=struct.unpack_from('<I',d,12)[0]; j=json.loads(d[20:20+n])
cam=[i for i,x in enumerate(j['nodes']) if 'camera' in x]; ground=[i for i,x in enumerate(j['nodes']) if x.get('name')=='ground']
ok = j['cameras'][0]['type']=='perspective' and len(cam)==1 and cam[0] in j['scenes'][0]['nodes'] and len(ground)==1
sys.exit(0 if ok and ground[0] in j['scenes'][0]['nodes'] else 1)" "$p3/walk_ground.glb"
"$VAKHUM" --quiet animate "$work/anim/vakhum_example-walking.pgd" --ground -o "$p3/walk.wrl"
check "animate .wrl --ground: a Viewpoint and the ground Shape" test "$(grep -c '^Viewpoint { description "right side, the whole motion" position\|^DEF vakhum_ground Shape' "$p3/walk.wrl")" -eq 2
"$VAKHUM" --quiet animate "$work/anim/vakhum_example-walking.pgd" -o "$p3/walk.x3d"
check "animate .x3d: a Viewpoint, no ground unless asked" test "$(grep -c '<Viewpoint description="right side, the whole motion"' "$p3/walk.x3d")" -eq 1 -a "$(grep -c vakhum_ground "$p3/walk.x3d")" -eq 0
printf '1 0 0 0\n0 1 0 0\n0 0 1 0\n' >"$p3/identity.txt"
"$VAKHUM" --quiet skeleton vrml --up "$p3/tibia_r.wrl" --alignment "$p3/identity.txt" -o "$p3/skeleton.wrl"
check "skeleton vrml: a Viewpoint of the whole skeleton" grep -q '^  description "right side, the whole skeleton"' "$p3/skeleton.wrl"

# 14. --resolution on a file of two shells: each shell to its share of the file's Table 2 count
spheres "$p3/tibia_r.obj" 0,0,0,20,60,120 60,0,0,8,30,60  # 14160 + 3480 facets, a tibia and a "fibula"
out=$("$VAKHUM" mesh decimate "$p3/tibia_r.obj" -o "$p3/tibia_r_small.stl" --resolution small --json 2>"$p3/shells.err")
check "decimate --resolution, two shells: each to its share of Table 2's 3000 (tibia, small)" python3 -c "
import json,sys; d=json.loads(sys.argv[1]); s=d['shells']
ok = [(x['input_facets'], x['target_facets'], x['facets']) for x in s] == [(14160, 2408, 2408), (3480, 592, 592)]
sys.exit(0 if ok and d['facets']==3000 and d['target_facets']==3000 else s)" "$out"
check "decimate --resolution, two shells: says so, shell by shell" test "$(grep -c 'shell [12] of 2' "$p3/shells.err")" -eq 2
check "decimate --resolution, two shells: two closed shells written" python3 -c "
import json,sys; i=json.loads(sys.argv[1]); sys.exit(0 if i['facets']==3000 and i['closed'] else 1)" "$("$VAKHUM" mesh info "$p3/tibia_r_small.stl" --json)"
out=$("$VAKHUM" mesh decimate --help)
check "decimate --help: the shells are decimated one by one" contains "$out" "decimated shell by"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
