#!/usr/bin/env bash
# vakhum ct fiducials and vakhum skeleton align driven as a user drives
# them, on two small DICOM datasets written here (1 mm and 3 mm slices,
# aluminium balls with partial volume and noise), the lower one in its own
# CT frame related to the upper by a known C_low->up. Prints
# "N passed, N failed" and exits non-zero on any failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits

# The truth: C_low->up (4 degrees about a tilted axis, a few mm) and the
# balls in each frame, written by the same script as the DICOM files.
PYTHONPATH="$(dirname "${BASH_SOURCE[0]}")" python3 - "$work" <<'PY'
import dicom_fixture, json, math, os, random, struct, sys
top = sys.argv[1]
random.seed(11)

def rotation(axis, degrees):
    n = math.sqrt(sum(a * a for a in axis)); x, y, z = (a / n for a in axis)
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees)); t = 1 - c
    return [[t*x*x + c, t*x*y - s*z, t*x*z + s*y], [t*x*y + s*z, t*y*y + c, t*y*z - s*x], [t*x*z - s*y, t*y*z + s*x, t*z*z + c]]
R, d = rotation((0.2, -0.3, 1.0), 4.0), (2.5, -1.5, 3.0)
def low_to_up(p): return [sum(R[i][j] * p[j] for j in range(3)) + d[i] for i in range(3)]
def up_to_low(p): q = [p[i] - d[i] for i in range(3)]; return [sum(R[j][i] * q[j] for j in range(3)) for i in range(3)]

# Balls in the up frame (r mm); the last of each list is seen by that dataset only.
common = [((-8.0, -6.2, 5.3), 2.5), ((7.2, -5.1, 9.6), 2.5), ((-3.3, 8.4, 12.7), 3.0), ((5.5, 6.1, 27.4), 3.0)]
up_balls = common + [((-10.0, 9.0, 30.0), 2.5)]
low_balls = [(tuple(up_to_low(c)), r) for c, r in common] + [((9.0, -9.0, 4.0), 2.5)]
slices = [(z, 1.0) for z in range(0, 15)] + [(z, 3.0) for z in range(17, 36, 3)]  # 1 mm, then 3 mm

def hu(p, balls):
    for c, r in balls:
        if sum((p[i] - c[i]) ** 2 for i in range(3)) <= r * r: return 2500.0
    return 1500.0 if p[0] < -14 else 40.0  # a slab of bone along one side

def write_dataset(name, balls, root):
    os.makedirs(os.path.join(top, name))
    size, corner = 40, -19.5
    for index, (z, thickness) in enumerate(slices):
        pixels = []
        for row in range(size):
            for column in range(size):
                p = (corner + column, corner + row, z)
                near = any(abs(math.dist(p, c) - r) < 2.0 for c, r in balls) or abs(p[0] + 14) < 1
                if near:
                    n = 4
                    value = sum(hu((p[0] + (a + 0.5) / n - 0.5, p[1] + (b + 0.5) / n - 0.5, p[2] + ((e + 0.5) / n - 0.5) * thickness), balls)
                                for a in range(n) for b in range(n) for e in range(n)) / n ** 3
                else:
                    value = hu(p, balls)
                pixels.append(struct.pack("<h", round(value + random.gauss(0, 15)) + 1024))
        series = root + (".21" if thickness == 1 else ".23")
        image = dicom_fixture.ct_slice("%s.3.%d" % (root, index + 1), root + ".1", series, root + ".4",
                                       1 if thickness == 1 else 2, index + 1, (corner, corner, z), size, 1, thickness,
                                       b"".join(pixels))
        with open(os.path.join(top, name, "IM%d" % (len(slices) - index)), "wb") as out:  # names not in slice order
            out.write(image)

write_dataset("up", up_balls, "1.2.826.0.1.3680043.2.1125.81")
write_dataset("low", low_balls, "1.2.826.0.1.3680043.2.1125.82")
json.dump({"R": R, "d": d, "up": [c for c, _ in up_balls], "low": [c for c, _ in low_balls]},
          open(os.path.join(top, "truth.json"), "w"))
PY
check "DICOM fixtures written" test -s "$work/up/IM1" -a -s "$work/low/IM1" -a -s "$work/truth.json"

# --- ct fiducials ---
check "ct fiducials --help has a runnable example" contains "$("$VAKHUM" ct fiducials --help)" \
  "Example: vakhum ct fiducials dicom/dataset1 -o up.tsv"
check "ct fiducials up -o up.tsv: exit 0" exits 0 "$VAKHUM" ct fiducials "$work/up" -o "$work/up.tsv"
check "ct fiducials -o: says what it wrote" contains "$(cat "$work/stderr")" "wrote 5 ball(s) to $work/up.tsv"
check "ct fiducials low -o low.tsv: exit 0" exits 0 "$VAKHUM" --quiet ct fiducials "$work/low" -o "$work/low.tsv"
check "the tables hold the header and 5 balls" test "$(grep -vc '^#' "$work/up.tsv")" -eq 6 -a "$(grep -vc '^#' "$work/low.tsv")" -eq 6
check "the table's header" grep -qx $'n\tx\ty\tz\tradius\tpeak_hu\tvoxels' "$work/up.tsv"
check "every ball of both tables within 0.2 mm of the truth, radius within 0.3 mm" python3 - "$work" <<'PY'
import json, math, sys
top = sys.argv[1]
truth = json.load(open(top + "/truth.json"))
for name in ("up", "low"):
    rows = [l.split("\t") for l in open("%s/%s.tsv" % (top, name)).read().splitlines() if l and not l.startswith("#")][1:]
    found = [tuple(map(float, r[1:4])) for r in rows]
    for centre in truth[name]:
        error = min(math.dist(centre, f) for f in found)
        if error > 0.2: sys.exit("%s ball %s: %.3f mm" % (name, centre, error))
    for r in rows:
        if not (2.2 <= float(r[4]) <= 3.3 and 2000 <= float(r[5]) <= 2600 and int(r[6]) > 0): sys.exit("row " + str(r))
PY
out=$("$VAKHUM" --quiet ct fiducials "$work/up")
check "without -o or --json the table is printed" test "$out" = "$(cat "$work/up.tsv")"
out=$("$VAKHUM" --quiet ct fiducials "$work/up" --json)
check "ct fiducials --json: 5 balls, numbered, with centre, radius, peak, voxels" python3 -c "
import json, sys; d = json.loads(sys.argv[1]); f = d['fiducials']
ok = len(f) == 5 and [b['n'] for b in f] == [1, 2, 3, 4, 5] and all(len(b['centre_mm']) == 3 and b['radius_mm'] > 2 and b['peak_hu'] > 2000 and b['voxels'] > 0 for b in f)
sys.exit(0 if ok and d['rejected'] == [] and d['min_hu'] == 2000 and d['frame_of_reference_uid'] == '1.2.826.0.1.3680043.2.1125.81.4' else 1)" "$out"
check "ct fiducials --min-hu 3000: exit 4" exits 4 "$VAKHUM" ct fiducials "$work/up" --min-hu 3000
check "--min-hu 3000: says why" contains "$(cat "$work/stderr")" "vakhum: error: $work/up: no fiducial ball found: no voxel at or above 3000 HU (--min-hu)"
check "ct fiducials -o into a missing folder: exit 2, before any input is read" exits 2 \
  "$VAKHUM" ct fiducials "$work/up" -o "$work/nodir/up.tsv"
check "ct fiducials on a folder without DICOM: exit 4" exits 4 "$VAKHUM" ct fiducials "$(mktemp -d -p "$work")"

# --- skeleton align ---
check "skeleton align --help has a runnable example" contains "$("$VAKHUM" skeleton align --help)" \
  "Example: vakhum skeleton align --up up.tsv --low low.tsv -o C.txt"
check "skeleton align: exit 0" exits 0 "$VAKHUM" skeleton align --up "$work/up.tsv" --low "$work/low.tsv" -o "$work/C.txt"
check "skeleton align: 4 balls matched, with the RMS" contains "$(cat "$work/stdout")" "4 balls matched (distances within 1 mm); residual RMS"
check "skeleton align: the balls seen by one dataset only" contains "$(cat "$work/stdout")" "seen in one dataset only: low "
check "C.txt is an alignment file from low to up" grep -qx "from low to up" "$work/C.txt"
check "C.txt recovers C_low->up: rotation within 0.1 degree, the balls within 0.2 mm" python3 - "$work" <<'PY'
import json, math, sys
top = sys.argv[1]
truth = json.load(open(top + "/truth.json"))
rows = [list(map(float, l.split())) for l in open(top + "/C.txt") if l.strip() and not l.startswith("#") and not l.startswith("from")]
R, d = [r[:3] for r in rows[:3]], [r[3] for r in rows[:3]]
T = truth["R"]
trace = sum(R[i][j] * T[i][j] for i in range(3) for j in range(3))  # trace(R T^T)
angle = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1) / 2))))
worst = 0.0
for p in truth["low"][:4]:
    mine = [sum(R[i][j] * p[j] for j in range(3)) + d[i] for i in range(3)]
    true = [sum(T[i][j] * p[j] for j in range(3)) + truth["d"][i] for i in range(3)]
    worst = max(worst, math.dist(mine, true))
print("rotation error %.4f deg, largest displacement error %.4f mm" % (angle, worst))
sys.exit(0 if angle < 0.1 and worst < 0.2 else 1)
PY
out=$("$VAKHUM" skeleton align --up "$work/up.tsv" --low "$work/low.tsv" -o "$work/C2.txt" --json)
check "skeleton align --json: the right pairs, residuals, unmatched balls, C" python3 - "$work" "$out" <<'PY'
import json, math, sys
top, d = sys.argv[1], json.loads(sys.argv[2])
truth = json.load(open(top + "/truth.json"))
def truth_index(name):  # table number -> index of the nearest true ball (0-3 common, 4 one dataset only)
    rows = [l.split("\t") for l in open("%s/%s.tsv" % (top, name)).read().splitlines() if l and not l.startswith("#")][1:]
    return {int(r[0]): min(range(5), key=lambda k: math.dist(truth[name][k], tuple(map(float, r[1:4])))) for r in rows}
low, up = truth_index("low"), truth_index("up")
ok = d["matched"] == 4 and all(low[p["low"]] == up[p["up"]] < 4 for p in d["pairs"])
ok = ok and [low[n] for n in d["unmatched_low"]] == [4] and [up[n] for n in d["unmatched_up"]] == [4]
ok = ok and 0 < d["rms_mm"] < 0.2 and all(p["residual_mm"] < 0.3 for p in d["pairs"]) and abs(d["rotation_deg"] - 4) < 0.1
ok = ok and len(d["low_to_up"]) == 4 and d["low_to_up"][3] == [0, 0, 0, 1] and d["output"] == top + "/C2.txt"
sys.exit(0 if ok else 1)
PY
check "the --json run writes the same C" cmp -s "$work/C.txt" "$work/C2.txt"

# Refusals, exit 4, nothing written.
printf 'x\ty\tz\n0\t0\t0\n10\t0\t0\n' >"$work/two.tsv"
check "two balls: exit 4" exits 4 "$VAKHUM" skeleton align --up "$work/up.tsv" --low "$work/two.tsv" -o "$work/bad.txt"
check "two balls: says what is needed" contains "$(cat "$work/stderr")" \
  "vakhum: error: --low $work/two.tsv, --up $work/up.tsv: the low dataset has 2 fiducial ball(s); at least 3 balls seen by both datasets, not on one line, are needed"
printf 'x y z\n0 0 0\n0 0 17\n0 0 41\n0 0 88\n' >"$work/line_up.tsv"
printf 'x y z\n5 5 5\n5 5 22\n5 5 46\n5 5 93\n' >"$work/line_low.tsv"
check "balls on one line: exit 4" exits 4 "$VAKHUM" skeleton align --up "$work/line_up.tsv" --low "$work/line_low.tsv" -o "$work/bad.txt"
check "balls on one line: says so" contains "$(cat "$work/stderr")" "but they lie on one line"
printf 'x y z\n0 0 0\n40 0 0\n40 60 0\n0 60 0\n' >"$work/square_up.tsv"
printf 'x y z\n1 2 3\n41 2 3\n41 62 3\n1 62 3\n' >"$work/square_low.tsv"
check "a symmetric layout: exit 4" exits 4 "$VAKHUM" skeleton align --up "$work/square_up.tsv" --low "$work/square_low.tsv" -o "$work/bad.txt"
check "a symmetric layout: says it matches two ways" contains "$(cat "$work/stderr")" "the balls match in more than one way"
check "no alignment file after a refusal" test ! -e "$work/bad.txt"
printf 'x y\n1 2\n' >"$work/malformed.tsv"
check "a malformed table: exit 3" exits 3 "$VAKHUM" skeleton align --up "$work/malformed.tsv" --low "$work/low.tsv" -o "$work/bad.txt"
check "a malformed table: file and line" contains "$(cat "$work/stderr")" "$work/malformed.tsv:1: the header has no column 'z'"
check "skeleton align without -o: exit 2" exits 2 "$VAKHUM" skeleton align --up "$work/up.tsv" --low "$work/low.tsv"
check "skeleton align --tolerance 0: exit 2" exits 2 "$VAKHUM" skeleton align --up "$work/up.tsv" --low "$work/low.tsv" -o "$work/bad.txt" --tolerance 0

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
