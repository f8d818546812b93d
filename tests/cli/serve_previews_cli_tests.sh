#!/usr/bin/env bash
# The previews of trials, landmarks and the skeleton over HTTP (docs/api.md,
# docs/trial-previews.md), on a small tree built here: the example walking
# trial as subject006's, the guide's Table 3 and Table 6, a femur and a
# tibia of subject006, and an alignment. Checked by independent readers:
# VTK's vtkGLTFReader reads the .glb files, `vakhum pgd angles` gives the
# CSV the angles must equal, and the guide's printed Table 7 (Table 6 in the
# anatomical frames) the frames must reproduce.
# $VAKHUM is the binary. Prints "N passed, N failed".
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
data="$(cd "$(dirname "$0")/../data" && pwd)"
example="$(cd "$(dirname "$0")/../../data/example" && pwd)"
PY=/usr/bin/python3
peer() {  # peer NAME MODULE: true if MODULE imports; under CI=true a missing peer is a failure
  if "$PY" -c "import $2" 2>/dev/null; then return 0; fi
  if [ "${CI:-}" = true ]; then check "CI=true: the peer $2 is installed" false; else echo "skipped: $1 ($2 missing)"; fi
  return 1
}

# The tree, zipped by Python's zipfile.
root="$work/vakhum"
stage="$work/stage"
mkdir -p "$stage/pgd" "$stage/landmarks" "$stage/femur" "$stage/tibia"
cp "$example/vakhum_example-walking.pgd" "$stage/pgd/vakhum_subj006walking.pgd"
cp "$data/table3.tsv" "$stage/landmarks/vakhum_table3_registration.tsv"
cp "$data/table6.tsv" "$stage/landmarks/vakhum_subj002_landmarks.txt"
printf '1 0 0 12.5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$stage/landmarks/vakhum_subj006_alignment.txt"
cp "$example/vakhum_example-sphere.stl" "$stage/femur/femur_r.stl"  # centred on (0, 0, 0), radius 20 mm
"$PY" - "$stage/tibia/tibia_r.stl" <<'PY'
import sys  # a tetrahedron of box centre (105, 210, -340) mm
c = (105.0, 210.0, -340.0)
v = [(c[0] - 5, c[1] - 5, c[2] - 5), (c[0] + 5, c[1] - 5, c[2] - 5), (c[0] - 5, c[1] + 5, c[2] - 5), (c[0] - 5, c[1] - 5, c[2] + 5)]
faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
with open(sys.argv[1], "w") as f:
    f.write("solid t\n")
    for a, b, d in faces:
        f.write("facet normal 0 0 0\nouter loop\n")
        for i in (a, b, d): f.write("vertex %g %g %g\n" % v[i])
        f.write("endloop\nendfacet\n")
    f.write("endsolid t\n")
PY
"$PY" - "$stage" "$root" <<'PY'
import os, sys, zipfile
stage, root = sys.argv[1], sys.argv[2]
for folder, archive in (("pgd", "DATA/vakhum_pgd_invivo/subj006_pgd_invivo.zip"),
                        ("landmarks", "DATA/vakhum_landmarks/subj006_landmarks.zip"),
                        ("femur", "DATA/vakhum_stl/subj006_femur_r_small.zip"),
                        ("tibia", "DATA/vakhum_stl/subj006_tibia_r_small.zip")):
    target = os.path.join(root, archive)
    os.makedirs(os.path.dirname(target), exist_ok=True)
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
        for name in os.listdir(os.path.join(stage, folder)):
            z.write(os.path.join(stage, folder, name), name)
PY

"$VAKHUM" serve "$root" --port 0 --quiet >"$work/serve.out" 2>"$work/serve.err" &
server=$!
trap 'kill $server 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 300); do grep -q "http://" "$work/serve.out" && break; sleep 0.1; done
url=$(grep -o 'http://[^ ]*' "$work/serve.out" | sed 's,/$,,')
check "serve prints its URL" contains "$url" "http://127.0.0.1:"
get() { curl -s --max-time 60 "$url$1"; }
id_of() {  # id_of QUERY: the id of the only entry the query lists
  get "/api/entries?$1" | "$PY" -c "import json, sys; e = json.load(sys.stdin); assert len(e) == 1, e; print(e[0]['id'])"
}
trial=$(id_of "kind=pgd")
landmarks=$(id_of "kind=landmarks")
check "the tree has its trial and its landmark table" test -n "$trial" -a -n "$landmarks"

# angles.json: the numbers of `vakhum pgd angles` on the same file.
"$VAKHUM" --quiet pgd angles "$stage/pgd/vakhum_subj006walking.pgd" -o "$work/angles.csv"
get "/api/pgd/$trial/angles.json" >"$work/angles.json"
check "angles.json equals the pgd angles CSV, frame by frame, within 1e-6 deg" "$PY" - "$work/angles.json" "$work/angles.csv" <<'PY'
import csv, json, sys
doc = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert doc["units"] == "degrees" and len(doc["time_s"]) == doc["frames"], doc.keys()
assert sorted(doc["joints"]) == sorted(j + s for j in ("hip", "knee", "ankle") for s in ("_r", "_l")), doc["joints"].keys()
assert len(rows) == 6 * doc["frames"], (len(rows), doc["frames"])
for r in rows:
    n = int(r["frame"]) - 1
    series = doc["joints"][r["joint"] + ("_r" if r["side"] == "right" else "_l")]
    assert abs(doc["time_s"][n] - float(r["time"])) < 1e-9, r
    for k in ("flexion", "adduction", "rotation"):
        assert abs(series[k][n] - float(r[k])) <= 1e-6, (r, k, series[k][n])
PY
check "angles.json of a landmark entry: 404" test "$(curl -s -o /dev/null -w '%{http_code}' "$url/api/pgd/$landmarks/angles.json")" = 404
check "angles.json with a parameter it does not take: 400" \
  test "$(curl -s -o /dev/null -w '%{http_code}' "$url/api/pgd/$trial/angles.json?side=r")" = 400

# landmarks.json: Table 6's points, and frames that take them to the guide's Table 7.
get "/api/entries/$landmarks/landmarks.json" >"$work/landmarks.json"
check "landmarks.json: Table 6 through its frames gives the printed Table 7 within 0.002 mm" \
  "$PY" - "$work/landmarks.json" "$data/table6.tsv" "$data/table7.tsv" <<'PY'
import csv, json, sys
doc = json.load(open(sys.argv[1]))
t6 = {r["Name"]: r for r in csv.DictReader(open(sys.argv[2]), delimiter="\t")}
t7 = {r["Name"]: r for r in csv.DictReader(open(sys.argv[3]), delimiter="\t")}
assert doc["protocol"] == "virtual" and doc["frame"] == "ct" and doc["units"] == "mm", doc["protocol"]
assert len(doc["points"]) == len(t6) == 78, len(doc["points"])
assert not doc["not_computed"], doc["not_computed"]
frames = {f["body"]: f for f in doc["frames"]}
assert sorted(frames) == list(range(1, 10)), sorted(frames)
worst = 0
for p in doc["points"]:
    assert [float(t6[p["name"]][k]) for k in "XYZ"] == p["position"], p
    f = frames[p["body"]]
    d = [p["position"][k] - f["origin"][k] for k in range(3)]
    local = [sum(d[k] * f[axis][k] for k in range(3)) for axis in "xyz"]  # Rot_AF^T (p - origin)
    worst = max([worst] + [abs(local[k] - float(t7[p["name"]]["XYZ"[k]])) for k in range(3)])
assert worst < 0.002, worst
PY
check "landmarks.json of a trial: 404" \
  test "$(curl -s -o /dev/null -w '%{http_code}' "$url/api/entries/$trial/landmarks.json")" = 404

if peer "VTK reads the .glb previews" vtk; then
  vtk_scene() {  # vtk_scene FILE TIME: nodes, animations, then each primitive's box centre in mm
    "$PY" - "$1" "$2" <<'PY'
import json, struct, sys, vtk
data = open(sys.argv[1], "rb").read()
doc = json.loads(data[20:20 + struct.unpack_from("<I", data, 12)[0]])
r = vtk.vtkGLTFReader()
r.SetFileName(sys.argv[1])
r.UpdateInformation()
for a in range(r.GetNumberOfAnimations()): r.EnableAnimation(a)
r.UpdateTimeStep(float(sys.argv[2]))
it = r.GetOutput().NewIterator(); it.InitTraversal()
print(len(doc["nodes"]), r.GetNumberOfAnimations())
while not it.IsDoneWithTraversal():
    b = it.GetCurrentDataObject().GetBounds()
    print(" ".join("%.4f" % ((b[2 * k] + b[2 * k + 1]) * 500) for k in range(3)))
    it.GoToNextItem()
PY
  }
  curl -s -D "$work/anim.headers" -o "$work/seg.glb" "$url/api/pgd/$trial/animation.glb"
  check "animation.glb: model/gltf-binary with a strong ETag" \
    grep -qi '^content-type: model/gltf-binary' "$work/anim.headers"
  etag=$(grep -i '^etag:' "$work/anim.headers" | cut -d' ' -f2 | tr -d '\r')
  check "animation.glb revalidates: 304" \
    test "$(curl -s -o /dev/null -w '%{http_code}' -H "If-None-Match: $etag" "$url/api/pgd/$trial/animation.glb")" = 304
  out=$(vtk_scene "$work/seg.glb" 0)
  check "animation.glb (segments): VTK reads 8 joints + a camera, one animation, 7 segments" \
    test "$(head -1 <<<"$out")" = "9 1" -a "$(tail -n +2 <<<"$out" | wc -l)" -eq 7
  curl -s -o "$work/seg_sm.glb" "$url/api/pgd/$trial/animation.glb?smooth=6"
  check "smooth=6 gives another animation" test -s "$work/seg_sm.glb" -a "$(cmp -s "$work/seg.glb" "$work/seg_sm.glb"; echo $?)" = 1
  curl -s -o "$work/bon.glb" "$url/api/pgd/$trial/animation.glb?bones=1"
  first=$(vtk_scene "$work/bon.glb" 0)
  later=$(vtk_scene "$work/bon.glb" 1)
  check "animation.glb?bones=1: subject006's two bones, moving" \
    test "$(tail -n +2 <<<"$first" | wc -l)" -eq 2 -a "$first" != "$later"
  check "smooth=-1 is refused: 400" \
    test "$(curl -s -o /dev/null -w '%{http_code}' "$url/api/pgd/$trial/animation.glb?smooth=-1")" = 400

  # The skeleton: the femur (D_up) as it is, the tibia moved by C (12.5 mm along the CT x),
  # both turned from LPS to y up: (x, y, z) = (-y, z, -x)_CT.
  curl -s -o "$work/skeleton.glb" "$url/api/subjects/subj006/skeleton.glb"
  out=$(vtk_scene "$work/skeleton.glb" 0)
  check "skeleton.glb: root, two bones, camera; femur at (0, 0, 0), tibia at (-210, -340, -117.5) mm" "$PY" - "$out" <<'PY'
import sys
lines = sys.argv[1].split("\n")
assert lines[0].split()[0] == "4", lines
centres = sorted(tuple(float(v) for v in l.split()) for l in lines[1:])
expected = sorted([(0.0, 0.0, 0.0), (-210.0, -340.0, -117.5)])
assert len(centres) == 2 and all(abs(a - b) < 0.01 for c, e in zip(centres, expected) for a, b in zip(c, e)), centres
PY
  check "skeleton.glb of a subject the tree lacks: 404" \
    test "$(curl -s -o /dev/null -w '%{http_code}' "$url/api/subjects/subject777/skeleton.glb")" = 404
fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
