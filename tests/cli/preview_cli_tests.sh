#!/usr/bin/env bash
# The previews of `vakhum serve` (docs/api.md): a mesh's and an FE mesh's
# preview.glb, a CT dataset's dataset.json and slice.png, driven over HTTP
# by Python's http.client on a small tree: the femur tetrahedron of
# small_tree.sh, two hexahedra with two materials (Abaqus), and a CT
# dataset of two sequence archives written byte by byte (dicom_fixture.py).
# The .glb is read back by VTK's vtkGLTFReader, the PNG's header by struct.
# $VAKHUM is the binary. Prints "N passed, N failed".
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
here="$(dirname "${BASH_SOURCE[0]}")"
source "$here/cli_support.sh"  # $work, check, contains, exits
source "$here/small_tree.sh"   # make_small_tree
root="$work/vakhum"
make_small_tree "$root" "$work/stage" "$here/../../data/example/vakhum_example-walking.pgd"

# dataset1: 8 x 8 slices of 1 mm, z 0-4 (sequence1) and 5-9 (sequence2), bone
# (1000 HU) in the middle 4 x 4, air around; the FE mesh: two 10 mm cubes
# stacked in z, E 850.5 and 17250 MPa.
PYTHONPATH="$here" /usr/bin/python3 - "$root" <<'PY'
import dicom_fixture, os, struct, sys, zipfile
root = sys.argv[1]
uid = "1.2.826.0.1.3680043.2.1125.91"
pixels = b"".join(struct.pack("<h", 2024 if 2 <= r < 6 and 2 <= c < 6 else 24) for r in range(8) for c in range(8))
os.makedirs(os.path.join(root, "DATA/vakhum_dicom"), exist_ok=True)
for sequence, zs in ((1, range(0, 5)), (2, range(5, 10))):
    with zipfile.ZipFile(os.path.join(root, "DATA/vakhum_dicom/subj006_dataset1_sequence%d.zip" % sequence), "w") as z:
        for z_mm in zs:
            z.writestr("IM%d" % z_mm, dicom_fixture.ct_slice("%s.3.%d" % (uid, z_mm), uid + ".1", "%s.2.%d" % (uid, sequence),
                                                           uid + ".4", sequence, z_mm + 1, (-3.5, -3.5, z_mm), 8, 1, 1, pixels))
nodes = [(x, y, z) for z in (0, 10, 20) for (x, y) in ((0, 0), (10, 0), (10, 10), (0, 10))]
inp = "*HEADING\ntwo hexahedra\n*NODE\n" + "".join("%d, %g, %g, %g\n" % ((i + 1,) + p) for i, p in enumerate(nodes))
inp += "*ELEMENT, TYPE=C3D8, ELSET=SOFT\n1, 1, 2, 3, 4, 5, 6, 7, 8\n*ELEMENT, TYPE=C3D8, ELSET=HARD\n2, 5, 6, 7, 8, 9, 10, 11, 12\n"
inp += "*SOLID SECTION, ELSET=SOFT, MATERIAL=M1\n*SOLID SECTION, ELSET=HARD, MATERIAL=M2\n"
inp += "*MATERIAL, NAME=M1\n*ELASTIC\n850.5, 0.3\n*MATERIAL, NAME=M2\n*ELASTIC\n17250, 0.3\n"
os.makedirs(os.path.join(root, "DATA/vakhum_fem"), exist_ok=True)
with zipfile.ZipFile(os.path.join(root, "DATA/vakhum_fem/subj006_fem.zip"), "w", zipfile.ZIP_DEFLATED) as z:
    z.writestr("femur_r_level1.inp", inp)
PY

"$VAKHUM" serve "$root" --port 0 --quiet >"$work/serve.out" 2>"$work/serve.err" &
server=$!
trap 'kill $server 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do grep -q "http://" "$work/serve.out" && break; sleep 0.1; done
port=$(grep -o 'http://[^ ]*' "$work/serve.out" | sed 's,/$,,; s,.*:,,')
check "serve prints its URL" test -n "$port"

py() { /usr/bin/python3 - "$port" "$work" "$@"; }
cat >"$work/client.py" <<'PY'
import http.client, json, struct, sys
port = int(sys.argv[1])
def get(path, headers={}):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    c.request("GET", path, headers=headers)
    r = c.getresponse()
    return r.status, dict((k.lower(), v) for k, v in r.getheaders()), r.read()
def entry(**facts):
    s, h, b = get("/api/entries?" + "&".join("%s=%s" % kv for kv in facts.items()))
    assert s == 200, (s, b)
    return json.loads(b)[0]
def glb_json(b):
    assert b[:4] == b"glTF" and struct.unpack("<I", b[4:8])[0] == 2, b[:12]
    n = struct.unpack("<I", b[12:16])[0]
    return json.loads(b[20:20 + n])
def png_header(b):  # width, height, bit depth, colour type (PNG's IHDR)
    assert b[:8] == b"\x89PNG\r\n\x1a\n" and b[12:16] == b"IHDR", b[:16]
    return struct.unpack(">IIBB", b[16:26])
PY

check "a mesh's preview.glb: glTF 2.0 binary, cached by content (same ETag, 304), read by VTK in metres" py <<'PY'
import sys; sys.path.insert(0, sys.argv[2]); from client import *
femur = entry(kind="mesh", bone="femur")
s, h, b = get("/api/entries/%d/preview.glb" % femur["id"])
assert s == 200 and h["content-type"] == "model/gltf-binary", (s, h)
j = glb_json(b)
position = j["accessors"][j["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
assert position["count"] == 4 and all(abs(a - e) < 1e-7 for a, e in zip(position["max"], (0.01, 0.02, 0.03))), position
assert j["scenes"][0]["extras"]["vakhum_mesh"]["triangles"] == 4, j["scenes"]
s2, h2, b2 = get("/api/entries/%d/preview.glb" % femur["id"])
assert b2 == b and h2["etag"] == h["etag"], (h, h2)
s3, _, _ = get("/api/entries/%d/preview.glb" % femur["id"], {"If-None-Match": h["etag"]})
assert s3 == 304, s3
open(sys.argv[2] + "/femur.glb", "wb").write(b)
try:
    import vtk
except ImportError:
    sys.exit(0)  # checked on its own below
r = vtk.vtkGLTFReader(); r.SetFileName(sys.argv[2] + "/femur.glb"); r.Update()
it = r.GetOutput().NewIterator(); it.InitTraversal(); poly = it.GetCurrentDataObject()
bounds = poly.GetBounds()
assert poly.GetNumberOfPoints() == 4 and all(abs(a - e) < 1e-7 for a, e in zip(bounds, (0, 0.01, 0, 0.02, 0, 0.03))), bounds
PY
if [[ "${CI:-}" == true ]]; then
  check "CI: /usr/bin/python3 has vtk for the .glb check" /usr/bin/python3 -c "import vtk"
fi

check "an FE mesh's preview.glb by E and by material, the legend the materials' E range" py <<'PY'
import sys; sys.path.insert(0, sys.argv[2]); from client import *
fe = entry(kind="fe")
s, h, b = get("/api/entries/%d/preview.glb" % fe["id"])
assert s == 200, (s, b)
legend = glb_json(b)["scenes"][0]["extras"]["vakhum_legend"]
assert legend["quantity"] == "E" and legend["unit"] == "MPa" and legend["min"] == 850.5 and legend["max"] == 17250, legend
s, h, b = get("/api/entries/%d/preview.glb?color=material" % fe["id"])
legend = glb_json(b)["scenes"][0]["extras"]["vakhum_legend"]
assert legend["quantity"] == "material" and [m["E"] for m in legend["materials"]] == [850.5, 17250], legend
s, h, b = get("/api/entries/%d/preview.glb?color=density" % fe["id"])
assert s == 400 and "expected E or material" in json.loads(b)["error"], (s, b)
PY

check "dataset.json: both sequences stacked, the planes' ranges, the femur as an overlay" py <<'PY'
import sys; sys.path.insert(0, sys.argv[2]); from client import *
ct = entry(kind="ct", sequence=2)
femur = entry(kind="mesh", bone="femur")
s, h, b = get("/api/ct/%d/dataset.json" % ct["id"])
assert s == 200 and h["content-type"] == "application/json", (s, h, b)
d = json.loads(b)
assert d["size"] == [8, 8, 10] and d["subject"] == "subject006" and d["dataset"] == 1 and d["entries"] == 10, d
assert d["planes"]["axial"] == {"min": 0, "max": 9, "step": 1, "centre": 4.5}, d["planes"]
assert d["planes"]["sagittal"]["min"] == -3.5 and d["planes"]["sagittal"]["max"] == 3.5, d["planes"]
assert [o["id"] for o in d["overlays"]] == [femur["id"]], d["overlays"]
PY

check "slice.png: grey 8 x 8 axial, RGB with an overlay, coronal 8 x 10, cached, errors" py <<'PY'
import sys; sys.path.insert(0, sys.argv[2]); from client import *
ct = entry(kind="ct", sequence=1)
femur = entry(kind="mesh", bone="femur")
s, h, b = get("/api/ct/%d/slice.png" % ct["id"])
assert s == 200 and h["content-type"] == "image/png" and png_header(b) == (8, 8, 8, 0), (s, h, b[:32])
s, h, b = get("/api/ct/%d/slice.png?plane=axial&at=2&window=soft&overlay=%d" % (ct["id"], femur["id"]))
assert s == 200 and png_header(b) == (8, 8, 8, 2), (s, b[:40])
s2, h2, b2 = get("/api/ct/%d/slice.png?plane=axial&at=2&window=soft&overlay=%d" % (ct["id"], femur["id"]))
assert b2 == b and h2["etag"] == h["etag"], (h, h2)
s, h, b = get("/api/ct/%d/slice.png?plane=coronal&at=0&window=400,1800" % ct["id"])
assert s == 200 and png_header(b)[:2] == (8, 10), (s, b[:40])
for query, status in (("at=50", 400), ("at=abc", 400), ("plane=oblique", 400), ("window=wide", 400),
                      ("overlay=%d" % ct["id"], 400), ("overlay=999999", 404), ("colour=red", 400)):
    s, h, b = get("/api/ct/%d/slice.png?%s" % (ct["id"], query))
    assert s == status and "error" in json.loads(b), (query, s, b)
s, h, b = get("/api/ct/%d/slice.png" % femur["id"])
assert s == 404, (s, b)
s, h, b = get("/api/entries/%d/preview.glb" % ct["id"])
assert s == 404, (s, b)
PY

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
