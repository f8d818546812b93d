#!/usr/bin/env bash
# The vakhum command line driven as a user drives it. $VAKHUM is the binary.
# Prints "N passed, N failed" and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $name" >&2; fi
}
contains() { grep -qF -- "$2" <<<"$1"; }
near() { python3 -c "import sys; sys.exit(0 if abs(float('$1') - float('$2')) <= float('$3') else 1)"; }

# The guide's §6.2-6.3 right-thigh example, rows 3-172 elided (repeat row 2).
{
  echo '!URPRTH -3 -2'
  echo '1.057835 -13.833795 2.395315 -46.152181 -521.877798 98.028080'
  echo '!DOFRTH -3 -2;174; 0.010; 3.020'
  echo ' 6.112831 -7.009994 22.348749 115.525369 -485.816173 73.284135'
  for _ in $(seq 2 172); do echo ' 6.134987 -6.881068 21.554710 121.827937 -485.868031 74.007106'; done
  echo ' 7.180192 -8.968958 -5.947205 1701.579097 -518.151016 69.901975'
  echo ' 6.644667 -9.409499 -5.690935 1714.160635 -520.214528 71.098829'
  echo '!CALRLE'
  echo '271.5 52.7 27.7'
  echo '!CALRME'
  echo '289 25.9 119.7'
} >"$work/guide.pgd"

# rotation
out=$("$VAKHUM" rotation 1.057835 -13.833795 2.395315)
check "rotation prints R_URPRTH" contains "$out" " 0.97012898"
check "rotation prints 3 rows" test "$(wc -l <<<"$out")" -eq 3
out=$("$VAKHUM" rotation 0 0 1.5707963267948966 --rad --json)
check "rotation --rad --json" python3 -c "
import json,sys; r=json.loads(sys.argv[1])['rotation']
sys.exit(0 if abs(r[0][1]+1)<1e-12 and abs(r[1][0]-1)<1e-12 else 1)" "$out"

# pgd pose, the guide's d_rthigh174
out=$("$VAKHUM" pgd pose "$work/guide.pgd" --segment RTH --frame 174 --json)
check "pose --json keys in contract order" contains "$out" '{"segment":"RTH","frame":174,"rotation":[['
check "pose --json d_rthigh174" python3 -c "
import json,sys; p=json.loads(sys.argv[1]); d=p['translation']; R=p['rotation']
ok = all(abs(a-b) <= 1e-4 for a,b in zip(d, (1821.202924, -0.063822, 25.479140)))
ok = ok and all(abs(a-b) <= 1e-4 for a,b in zip(R[1], (-0.1223, 0.9856, -0.1165)))
sys.exit(0 if ok else 1)" "$out"
out=$("$VAKHUM" pgd pose "$work/guide.pgd" --segment RTH --frame 174)
check "pose text names R_rthigh174" contains "$out" "R_rthigh174"
check "pose text d_rthigh174" contains "$out" "1821.202924"

# pgd pose -o: every frame
"$VAKHUM" pgd pose "$work/guide.pgd" -o "$work/poses.csv" --quiet
check "pose csv header" test "$(head -1 "$work/poses.csv")" = "frame,time,segment,r11,r12,r13,r21,r22,r23,r31,r32,r33,dx,dy,dz"
check "pose csv rows" test "$(wc -l <"$work/poses.csv")" -eq 175
row=$(grep '^174,' "$work/poses.csv")
check "pose csv frame 174 time" contains "$row" "174,1.730000,RTH,"
check "pose csv frame 174 dx" near "$(cut -d, -f13 <<<"$row")" 1821.202924 1e-4

# pgd simulate
"$VAKHUM" pgd simulate "$work/guide.pgd" -o "$work/sim.csv" --quiet
check "simulate header" test "$(head -1 "$work/sim.csv")" = "frame,time,segment,landmark,x,y,z"
check "simulate rows" test "$(wc -l <"$work/sim.csv")" -eq $((1 + 174 * 2))
check "simulate order RLE before RME" test "$(sed -n 2p "$work/sim.csv" | cut -d, -f4)" = "RLE"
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
  check "$name: simulate no output" test ! -e "$work/bad.csv"
}
printf '!URPRTH\n1 2 3 4 5 6\n!DOFRTH;3; 0.01; 0\n 1 2 3 4 5 6\n' | bad truncated "bad.pgd:3: record !DOFRTH declares 3 frames but only 1 rows follow"
printf '!URPRTH\n1 2 3 4 5 6\n!DOFRTH;1; 0.01; 0\n 1 2 x 4 5 6\n' | bad non-numeric "bad.pgd:4: record !DOFRTH: field 3 'x' is not a finite number"
printf '!URPRTH\n1 2 3 4 5 6\n!DOFRTH;9; 0.01; 0\n 1 2 3 4 5 6\n!CALRLE\n1 2 3\n' | bad count-too-large "bad.pgd:3: record !DOFRTH declares 9 frames"
printf '!URPRTH\n1 2 3 4 5 6\n!URPRTH\n1 2 3 4 5 6\n' | bad duplicated "bad.pgd:3: duplicate record !URPRTH (first defined at line 1)"
printf '!URPRTH\n1 2 3 4 5 NaN\n' | bad nan "bad.pgd:2: record !URPRTH: field 6 'NaN' is not a finite number"

# an existing output survives a failed run
echo "keep me" >"$work/keep.csv"
"$VAKHUM" pgd pose "$work/bad.pgd" -o "$work/keep.csv" 2>/dev/null
check "failed run leaves an existing output untouched" test "$(cat "$work/keep.csv")" = "keep me"

# format: canonical round trip
"$VAKHUM" pgd format "$work/guide.pgd" -o "$work/canonical.pgd"
"$VAKHUM" pgd format "$work/canonical.pgd" -o "$work/again.pgd"
check "format is idempotent" cmp -s "$work/canonical.pgd" "$work/again.pgd"

# usage errors and help
"$VAKHUM" pgd pose "$work/guide.pgd" --frame 3 >/dev/null 2>&1
check "--frame without --segment: exit 2" test $? -eq 2
"$VAKHUM" nonsense >/dev/null 2>&1
check "unknown command: exit 2" test $? -eq 2
for command in "" "rotation" "pgd" "pgd info" "pgd pose" "pgd simulate" "pgd format" "demo"; do
  # shellcheck disable=SC2086
  out=$("$VAKHUM" $command --help 2>&1)
  check "help '$command' exits 0" test $? -eq 0
  if [ -n "$command" ] && [ "$command" != "pgd" ]; then check "help '$command' has an example" contains "$out" "xample"; fi
done

# demo: the main job
out=$(cd "$work" && "$VAKHUM" demo -o demo)
check "demo prints the right thigh's d_rthigh174" contains "$out" "1821.202924"
check "demo writes the landmark CSV" test -s "$work/demo/vakhum_example-walking_landmarks.csv"
"$VAKHUM" pgd format "$work/demo/vakhum_example-walking.pgd" -o "$work/demo_again.pgd"
check "demo writes the trial in canonical form" cmp -s "$work/demo_again.pgd" "$work/demo/vakhum_example-walking.pgd"

# landmarks: the guide's Table 6 -> Table 7 (skipped without the seed)
seed="$(dirname "$0")/../../../shared/seed/000_94877b2e59114233.txt"
if [ -f "$seed" ]; then
  # Table 6 as printed: from its header line to the line before its caption.
  awk '/^N\tName\tB\tX\tY\tZ$/ {on=1} /Table 6\. Global Frame/ {on=0} on' "$seed" >"$work/table6.tsv"
  check "seed Table 6 extracted" test "$(grep -c . "$work/table6.tsv")" -eq 79
  "$VAKHUM" landmarks reframe "$work/table6.tsv" -o "$work/table7.tsv"
  check "reframe: virtual protocol inferred, RAS at (0, 0, 132.053)" contains "$(grep -P '\tRAS\t' "$work/table7.tsv")" $'1\tRAS\t1\t0\t0\t132.053'
  check "reframe: RFH on the thigh's y axis" contains "$(grep -P '\tRFH\t' "$work/table7.tsv")" $'17\tRFH\t2\t0\t411.658'
  out=$("$VAKHUM" landmarks frames "$work/table6.tsv" --json)
  check "frames --json has 9 bodies" python3 -c "
import json,sys; f=json.loads(sys.argv[1]); f=f['frames'] if isinstance(f,dict) else f
sys.exit(0 if len(f)==9 else 1)" "$out"
  "$VAKHUM" landmarks reorder "$work/table7.tsv" --global "$work/table6.tsv" -o "$work/table8.tsv" 2>/dev/null
  check "reorder: Table 8 layout with status" test "$(head -1 "$work/table8.tsv")" = $'N\tName\tB\tS\tX\tY\tZ'
  check "reorder: 77 rows" test "$(($(wc -l <"$work/table8.tsv") - 1))" -eq 77
  sed 's/^40\tLAS/40\tLAS\tx/' "$work/table6.tsv" >"$work/bad6.tsv"
  "$VAKHUM" landmarks reframe "$work/bad6.tsv" -o "$work/bad7.tsv" 2>/dev/null
  check "malformed table: exit 3, nothing written" test $? -eq 3 -a ! -e "$work/bad7.tsv"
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
"$VAKHUM" --quiet demo -o "$work/anim" >/dev/null
"$VAKHUM" --quiet animate "$work/anim/vakhum_example-walking.pgd" -o "$work/anim/walking_seg.glb"
check "animate writes a glTF binary (magic glTF, version 2)" test "$(head -c 4 "$work/anim/walking_seg.glb")" = "glTF"
"$VAKHUM" --quiet animate "$work/anim/vakhum_example-walking.pgd" --smooth -o "$work/anim"
check "animate --smooth into a folder: HANIMsimulation/<trial>_seg_sm.wrl" \
  test -s "$work/anim/HANIMsimulation/vakhum_example-walking_seg_sm.wrl"
check "the H-Anim file reads back as a mesh" "$VAKHUM" --quiet mesh info "$work/anim/HANIMsimulation/vakhum_example-walking_seg_sm.wrl"
"$VAKHUM" animate "$work/anim/vakhum_example-walking.pgd" -o "$work/anim/walking.obj" >/dev/null 2>&1
check "animate to an unknown format: exit 2, nothing written" test $? -eq 2 -a ! -e "$work/anim/walking.obj"

for command in "mesh info" "mesh distance" "mesh convert" "mesh decimate" "ct info" "ct slice" "ct export" \
               "landmarks frames" "landmarks reframe" "landmarks reorder" "skeleton vrml" "skeleton assemble" \
               "skeleton register" "animate"; do
  # shellcheck disable=SC2086
  out=$("$VAKHUM" $command --help 2>&1)
  check "help '$command' has an example" contains "$out" "xample"
done

# zip archives read in place: ARCHIVE.zip/MEMBER for a file, an archive (or a folder in one) for a folder
zipdir="$work/zip"
mkdir -p "$zipdir/loose/ct/seq2" "$zipdir/out"
"$VAKHUM" --quiet mesh convert "$work/octahedron.obj" "$zipdir/loose/femur.stl" >/dev/null
python3 - "$zipdir" <<'PY'
import os, struct, sys, zipfile
top = sys.argv[1]
loose = os.path.join(top, "loose")

def element(group, number, vr, value):  # explicit VR little endian
    if isinstance(value, str):
        value = value.encode()
        value += (b"\0" if vr == "UI" else b" ") if len(value) % 2 else b""
    if vr in ("OB", "OW"):
        return struct.pack("<HH2sHI", group, number, vr.encode(), 0, len(value)) + value
    return struct.pack("<HH2sH", group, number, vr.encode(), len(value)) + value

def slice_file(z, instance):  # an 8 x 8 CT image at z, bone (1000 HU) in the middle
    root, sop = "1.2.826.0.1.3680043.2.1125.77", "1.2.826.0.1.3680043.2.1125.77.3.%d" % instance
    meta = element(2, 1, "OB", b"\0\1") + element(2, 2, "UI", "1.2.840.10008.5.1.4.1.1.2") + \
        element(2, 3, "UI", sop) + element(2, 0x10, "UI", "1.2.840.10008.1.2.1")
    pixels = b"".join(struct.pack("<h", 2024 if 2 <= r < 6 and 2 <= c < 6 else 24) for r in range(8) for c in range(8))
    data = [element(8, 0x16, "UI", "1.2.840.10008.5.1.4.1.1.2"), element(8, 0x18, "UI", sop),
            element(8, 0x60, "CS", "CT"), element(0x18, 0x50, "DS", "1"),
            element(0x20, 0x0D, "UI", root + ".1"), element(0x20, 0x0E, "UI", root + ".2"),
            element(0x20, 0x11, "IS", "2"), element(0x20, 0x13, "IS", str(instance)),
            element(0x20, 0x32, "DS", "-3.5\\-3.5\\%d" % z), element(0x20, 0x37, "DS", "1\\0\\0\\0\\1\\0"),
            element(0x20, 0x52, "UI", root + ".4"), element(0x28, 2, "US", struct.pack("<H", 1)),
            element(0x28, 4, "CS", "MONOCHROME2"), element(0x28, 0x10, "US", struct.pack("<H", 8)),
            element(0x28, 0x11, "US", struct.pack("<H", 8)), element(0x28, 0x30, "DS", "1\\1"),
            element(0x28, 0x100, "US", struct.pack("<H", 16)), element(0x28, 0x101, "US", struct.pack("<H", 16)),
            element(0x28, 0x102, "US", struct.pack("<H", 15)), element(0x28, 0x103, "US", struct.pack("<H", 1)),
            element(0x28, 0x1052, "DS", "-1024"), element(0x28, 0x1053, "DS", "1"),
            element(0x7FE0, 0x10, "OW", pixels)]
    return b"\0" * 128 + b"DICM" + element(2, 0, "UL", struct.pack("<I", len(meta))) + meta + b"".join(data)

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
"$VAKHUM" mesh decimate "$zipdir/bad.zip/femur.stl" -o "$zipdir/out/out.stl" --facets 4 >/dev/null 2>&1
check "damaged member, mesh decimate: exit 3" test $? -eq 3
check "damaged member: no output and no temporary file" test -z "$(ls -A "$zipdir/out")"

message=$("$VAKHUM" mesh info "$zipdir/A.zip/tibia.stl" 2>&1)
check "missing member: exit 2" test $? -eq 2
check "missing member: says so" contains "$message" "no such file (or archive member): $zipdir/A.zip/tibia.stl"
"$VAKHUM" mesh info "$zipdir/A.zip/../loose/femur.stl" >/dev/null 2>&1
check "'..' after an archive is refused (exit 2), not followed on the file system" test $? -eq 2
message=$("$VAKHUM" ct info "$zipdir/ct.zip/seq9" 2>&1)
check "missing folder inside an archive: exit 2" test $? -eq 2

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
