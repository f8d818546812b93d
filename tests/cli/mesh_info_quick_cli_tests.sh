#!/usr/bin/env bash
# vakhum mesh info --quick driven as a user drives it: its counts, box, area
# and volume against independent values: a 10 x 20 x 30 mm box written here
# (area 2200 mm^2, volume 6000 mm^3, analytic) and a VTK sphere written by
# vtkSTLWriter, measured by vtkMassProperties and vtkSTLReader (python3-vtk9
# in /usr/bin/python3). $VAKHUM is the binary. Prints "N passed, N failed"
# and exits non-zero on any failure; without VTK the sphere checks are a
# skip (exit 77), a failure when CI=true.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
PY=/usr/bin/python3

# near JSON KEY EXPECTED TOLERANCE: the number at KEY (a.b.0 path) of JSON is EXPECTED within TOLERANCE.
near() {
  $PY -c '
import json, sys
value = json.loads(sys.argv[1])
for part in sys.argv[2].split("."):
    value = value[int(part)] if part.isdigit() else value[part]
sys.exit(0 if abs(float(value) - float(sys.argv[3])) <= float(sys.argv[4]) else 1)' "$@"
}

# The box, binary STL, 12 facets wound outward, its corners shuffled into
# facets by hand (struct only: no vakhum code writes it).
$PY - "$work/box.stl" <<'PY'
import struct, sys
x, y, z = 10.0, 20.0, 30.0
p = [(i * x, j * y, k * z) for i in (0, 1) for j in (0, 1) for k in (0, 1)]  # index 4i + 2j + k
quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
facets = [f for a, b, c, d in quads for f in ((a, b, c), (a, c, d))]
with open(sys.argv[1], "wb") as out:
    out.write(b"box".ljust(80, b" ") + struct.pack("<I", len(facets)))
    for f in facets:
        out.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p[v]) for v in f) + b"\0\0")
PY
out=$("$VAKHUM" mesh info "$work/box.stl" --quick --json)
check "box: 8 vertices" contains "$out" '"vertices": 8'
check "box: 12 facets" contains "$out" '"facets": 12'
check "box: area 2200 mm^2" near "$out" area_mm2 2200 1e-9
check "box: volume 6000 mm^3" near "$out" volume_mm3 6000 1e-9
check "box: signed volume positive (outward)" near "$out" signed_volume_mm3 6000 1e-9
check "box: box max x 10" near "$out" bounding_box.max.0 10 0
check "box: box max z 30" near "$out" bounding_box.max.2 30 0
check "box: box min y 0" near "$out" bounding_box.min.1 0 0
check "--quick leaves out the topology" bash -c '! grep -q "closed\|self_intersections" <<<"$1"' _ "$out"
text=$("$VAKHUM" mesh info "$work/box.stl" --quick)
check "text: counts" contains "$text" "8 vertices, 12 facets"
check "text: area" contains "$text" "area             2200.000 mm^2"
check "text: says closedness is unchecked" contains "$text" "which --quick does not check"
full=$("$VAKHUM" mesh info "$work/box.stl" --json)
check "the full report has the same area" near "$full" area_mm2 2200 1e-9
check "--quick with --max-intersections is a usage error" exits 2 "$VAKHUM" mesh info "$work/box.stl" --quick --max-intersections 5
check "--help has an example of --quick" contains "$("$VAKHUM" mesh info --help)" "vakhum mesh info femur_r.stl --quick"
check "a truncated file exits 3" bash -c 'head -c 200 "$1" > "$2"; "$3" mesh info "$2" --quick >/dev/null 2>&1; [[ $? -eq 3 ]]' _ \
  "$work/box.stl" "$work/cut.stl" "$VAKHUM"

# The sphere: VTK writes it and measures it.
if ! $PY -c "import vtk" 2>/dev/null; then
  echo "/usr/bin/python3 has no vtk (python3-vtk9): the sphere checks are skipped"
  echo "$passed passed, $failed failed"
  [[ ${CI:-} == true ]] && exit 1
  [[ $failed -eq 0 ]] || exit 1
  exit 77
fi
expected=$($PY - "$work/sphere.stl" <<'PY'
import json, sys, vtk
s = vtk.vtkSphereSource(); s.SetRadius(12.5); s.SetCenter(3, -4, 5)
s.SetThetaResolution(300); s.SetPhiResolution(300); s.Update()
w = vtk.vtkSTLWriter(); w.SetInputData(s.GetOutput()); w.SetFileName(sys.argv[1]); w.SetFileTypeToBinary(); w.Write()
r = vtk.vtkSTLReader(); r.SetFileName(sys.argv[1]); r.Update()
m = vtk.vtkMassProperties(); m.SetInputData(r.GetOutput()); m.Update()
print(json.dumps({"points": r.GetOutput().GetNumberOfPoints(), "cells": r.GetOutput().GetNumberOfCells(),
                  "area": m.GetSurfaceArea(), "volume": m.GetVolume(), "bounds": r.GetOutput().GetBounds()}))
PY
)
out=$("$VAKHUM" mesh info "$work/sphere.stl" --quick --json)
field() { $PY -c 'import json, sys; v = json.loads(sys.argv[1])[sys.argv[2]]; print(v[int(sys.argv[3])] if len(sys.argv) > 3 else v)' "$expected" "$@"; }
check "sphere: the vertices VTK welds" contains "$out" "\"vertices\": $(field points)"
check "sphere: the facets VTK reads" contains "$out" "\"facets\": $(field cells)"
check "sphere: vtkMassProperties' area" near "$out" area_mm2 "$(field area)" 1e-6
check "sphere: vtkMassProperties' volume" near "$out" volume_mm3 "$(field volume)" 1e-6
check "sphere: VTK's x min" near "$out" bounding_box.min.0 "$(field bounds 0)" 1e-9
check "sphere: VTK's z max" near "$out" bounding_box.max.2 "$(field bounds 5)" 1e-9
echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
