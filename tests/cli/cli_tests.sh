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

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
