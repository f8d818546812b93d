#!/usr/bin/env bash
# vakhum skeleton assemble (guide §5.2, D_low->up = C . D_low) with landmark
# tables: the lower dataset's Table 6 rows moved by C, the upper ones copied,
# checked against numpy's C @ p on the table as typed into tests/data; every
# file or none when one input is bad; --assign as a comma-separated list.
set -u
source "$(dirname "$0")/cli_support.sh"
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
PY=/usr/bin/python3
data=$(cd "$(dirname "$0")/../data" && pwd)
example=$(cd "$(dirname "$0")/../../data/example" && pwd)

if ! "$PY" -c "import numpy" 2>/dev/null; then
  if [[ ${CI:-} == true ]]; then
    echo "FAILED: CI=true and /usr/bin/python3 has no numpy" >&2
    exit 1
  fi
  echo "skipped: /usr/bin/python3 has no numpy" >&2
  exit 77
fi

# C_low->up: 30 deg about z and a translation, as the alignment file holds it.
cat >"$work/C.txt" <<'EOF'
0.8660254037844387 -0.5 0 12.5
0.5 0.8660254037844387 0 -40
0 0 1 310.25
EOF
cp "$data/table6.tsv" "$work/low_landmarks.tsv"
cp "$data/table6.tsv" "$work/up_landmarks.tsv"
cp "$example/vakhum_example-sphere.stl" "$work/femur_r.stl"
cp "$example/vakhum_example-sphere.stl" "$work/tibia_r.stl"

"$VAKHUM" --quiet skeleton assemble --up "$work/femur_r.stl" --low "$work/tibia_r.stl" \
  --up-landmarks "$work/up_landmarks.tsv" --low-landmarks "$work/low_landmarks.tsv" \
  --alignment "$work/C.txt" -o "$work/aligned" --json >"$work/assemble.json"
check "assemble with landmarks: exit 0" test $? -eq 0
check "assemble: the upper landmarks are copied byte for byte" cmp -s "$work/up_landmarks.tsv" "$work/aligned/up_landmarks.tsv"
check "assemble: the upper bone is copied byte for byte" cmp -s "$work/femur_r.stl" "$work/aligned/femur_r.stl"
check "assemble: the lower landmarks are C . p (numpy), rows and names kept" "$PY" - "$work/C.txt" "$data/table6.tsv" \
  "$work/aligned/low_landmarks.tsv" <<'EOF'
import sys, numpy as np
c = np.vstack([np.loadtxt(sys.argv[1]), [0, 0, 0, 1]])
def rows(path):
    lines = [l.split("\t") for l in open(path).read().splitlines() if l.strip()]
    head = lines[0]
    return {int(l[head.index("N")]): (l[head.index("Name")], int(l[head.index("B")]),
            np.array([float(l[head.index(k)]) for k in "XYZ"])) for l in lines[1:]}
given, moved = rows(sys.argv[2]), rows(sys.argv[3])
assert given.keys() == moved.keys(), "the same rows"
worst = 0.0
for n, (name, body, p) in given.items():
    assert moved[n][:2] == (name, body), n
    worst = max(worst, np.abs(c[:3, :3] @ p + c[:3, 3] - moved[n][2]).max())
sys.exit(0 if worst <= 1e-6 else 1)  # the writer rounds to 1e-6 mm
EOF
check "assemble --json lists the four files written" "$PY" -c "
import json, sys
d = json.load(open('$work/assemble.json'))
sys.exit(0 if [p.rsplit('/', 1)[1] for p in d['written']] == ['femur_r.stl', 'tibia_r.stl', 'up_landmarks.tsv', 'low_landmarks.tsv'] else 1)"

# A bad lower landmark table: exit 3 naming it, and none of the files is written.
printf 'N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t0\t0\n' >"$work/bad.tsv"
message=$("$VAKHUM" skeleton assemble --up "$work/femur_r.stl" --low "$work/tibia_r.stl" \
  --low-landmarks "$work/bad.tsv" --alignment "$work/C.txt" -o "$work/none" 2>&1)
check "assemble with a malformed landmark table: exit 3" test $? -eq 3
check "assemble with a malformed landmark table: the message names it" contains "$message" "$work/bad.tsv:2:"
check "assemble with a malformed landmark table: nothing written" test ! -e "$work/none"
check "assemble failing: no staging folder left" test -z "$(find "$work" -maxdepth 1 -name '.vakhum-*')"

# Two inputs of one name: refused before anything is read or written.
mkdir -p "$work/other"
cp "$data/table6.tsv" "$work/other/low_landmarks.tsv"
"$VAKHUM" skeleton assemble --up "$work/femur_r.stl" --low-landmarks "$work/low_landmarks.tsv" \
  "$work/other/low_landmarks.tsv" --alignment "$work/C.txt" -o "$work/twice" >/dev/null 2>&1
check "assemble with two landmark tables of one name: exit 4, nothing written" test $? -eq 4 -a ! -e "$work/twice"

# --assign as a comma-separated list (CLI11's delimiter) for files whose names say nothing.
printf 'subject\tsegment\ttx\tty\ttz\tdx\tdy\tdz\ns6\tright_shank\t0\t0\t0\t1\t2\t3\ns6\tleft_foot\t0\t0\t0\t4\t5\t6\n' \
  >"$work/t3.tsv"
cp "$example/vakhum_example-sphere.stl" "$work/bone7.stl"
cp "$example/vakhum_example-sphere.stl" "$work/bone8.stl"
"$VAKHUM" --quiet skeleton register "$work/t3.tsv" "$work/bone7.stl" "$work/bone8.stl" \
  --assign bone7.stl=right_shank,bone8.stl=left_foot -o "$work/registered" --json >"$work/register.json"
check "register --assign A=X,B=Y: each file gets its own segment" "$PY" -c "
import json, sys
d = {e['file'].rsplit('/', 1)[1]: e['table3_segment'] for e in json.load(open('$work/register.json'))}
sys.exit(0 if d == {'bone7.stl': 'right_shank', 'bone8.stl': 'left_foot'} else 1)"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
