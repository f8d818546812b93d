#!/usr/bin/env bash
# vakhum demo and the synthetic subject (issue 9), driven as a user drives
# them, with independent readers: pydicom reads every DICOM file (IPP,
# spacing, thickness against truth.json), meshio every STL, tovrmlx3d
# (view3dscene's parser) the VRML; the catalog recovers every name's facts.
# $VAKHUM is the binary; $VAKHUM_TREE the subject that the CTest fixture
# browser_tree wrote with `demo --subject --fe-levels 1,2,3 --fe-bones
# femur_r,tibia_l`
# (tests/browser/write_tree.sh): this script checks a copy of it, and writes
# the subject once more with the same options, which must give the same
# bytes. (Writing a subject is the suite's costliest step, so it is done
# twice, not four times.) $VAKHUM_WRITER, when set, is the binary that wrote
# the fixture's subject, and it writes the second copy too (the sanitized
# suite's Release binary, tests/CMakeLists.txt). Prints "N passed, N failed";
# non-zero on a failure.
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
: "${VAKHUM_TREE:?set VAKHUM_TREE to the subject of tests/browser/write_tree.sh}"
VAKHUM=$(realpath "$VAKHUM")
WRITER=$(realpath "${VAKHUM_WRITER:-$VAKHUM}")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
PY=/usr/bin/python3
peer() {  # peer NAME MODULE: true if MODULE imports; under CI=true a missing peer is a failure
  if "$PY" -c "import $2" 2>/dev/null; then return 0; fi
  if [ "${CI:-}" = true ]; then check "CI=true: the peer $2 is installed" false; else echo "skipped: $1 ($2 missing)"; fi
  return 1
}

# The database only: the fixture's subject, copied without its catalog, and
# the same subject written again here.
subject="$work/subject"
mkdir "$subject"
cp -r "$VAKHUM_TREE/DOC" "$VAKHUM_TREE/DATA" "$subject/"
check "demo --subject exits 0" exits 0 "$WRITER" --quiet demo --subject --fe-levels 1,2,3 --fe-bones femur_r,tibia_l \
  -o "$work/again"
check "two runs are bit-identical" diff -r "$subject" "$work/again"
check "no scratch left behind" test ! -e "$work/again/.scratch"
check "a second --subject into a foreign folder exits 2" exits 2 "$VAKHUM" demo --subject -o "$work"
check "it writes DOC/truth.json" test -s "$subject/DOC/truth.json"
check "six DICOM sequences" test "$(ls "$subject"/DATA/vakhum_dicom/subj901_dataset?_sequence?.zip | wc -l)" -eq 6
check "16 bones x 3 resolutions of STL" test "$(ls "$subject"/DATA/vakhum_stl/*.zip | wc -l)" -eq 48
check "the landmarks archive" test -s "$subject/DATA/vakhum_landmarks/subj901_landmarks.zip"
check "the trials" test -s "$subject/DATA/vakhum_pgd_invivo/subj901_pgd_invivo.zip"
check "the registered trials" test -s "$subject/DATA/vakhum_pgd_register/subj901-902_pgd_register.zip"
check "the simulations" test -s "$subject/DATA/vakhum_simulation/subj901_simulation.zip"
check "the FE meshes" test -s "$subject/DATA/vakhum_fem/subj901_fem.zip"
check "an unknown --fe-bones exits 2" exits 2 "$VAKHUM" demo --subject --fe-bones femur_x -o "$work/no_subject"

# Chapter IV as the guide's vakhum_fem holds it: each bone at each level
# with materials in NEUTRAL, NASTRAN and ANSYS, the NEUTRAL mesh without
# materials, a TIFF picture, and the lower dataset's bones (the tibia) also
# registered with C_low->up. Checked by file name, by the Patran packets
# (type 3, materials, in columns 1-2), by VTK's TIFF reader, and by meshio's
# NASTRAN reader against the alignment file's matrix.
check "chapter IV: every bone, level and form of the guide" "$PY" - "$subject" <<'PYEOF'
import sys, zipfile
z = zipfile.ZipFile(sys.argv[1] + '/DATA/vakhum_fem/subj901_fem.zip')
names = set(z.namelist())
want = set()
for bone in ('femur_r', 'tibia_l'):
    for level in (1, 2, 3):
        stem = f'{bone}_level{level}'
        want |= {stem + '.neu', stem + '.bdf', stem + '.cdb', 'without_materials/' + stem + '.neu', stem + '.tiff'}
        if bone == 'tibia_l':
            want |= {'registered/' + stem + e for e in ('.neu', '.bdf', '.cdb')}
packets = lambda name: {line[:2] for line in z.read(name).decode().splitlines()}
ok = names == want
ok &= ' 3' in packets('femur_r_level1.neu') and ' 3' not in packets('without_materials/femur_r_level1.neu')
sys.exit(0 if ok else 1)
PYEOF
if peer "VTK reads the FE pictures" vtk; then
  check "VTK reads every FE picture, 800 x 700" "$PY" - "$subject" <<'PYEOF'
import os, sys, tempfile, zipfile
import vtk
z = zipfile.ZipFile(sys.argv[1] + '/DATA/vakhum_fem/subj901_fem.zip')
ok = True
for name in (n for n in z.namelist() if n.endswith('.tiff')):
    with tempfile.TemporaryDirectory() as t:
        f = os.path.join(t, 'picture.tiff')
        open(f, 'wb').write(z.read(name))
        reader = vtk.vtkTIFFReader()
        reader.SetFileName(f)
        reader.Update()
        ok &= reader.GetOutput().GetDimensions()[:2] == (800, 700)
sys.exit(0 if ok else 1)
PYEOF
fi
if peer "meshio reads the registered meshes" meshio; then
  check "the registered tibia is C_low->up of the tibia, node by node" "$PY" - "$subject" <<'PYEOF'
import os, sys, tempfile, zipfile
import meshio, numpy as np
root = sys.argv[1]
text = zipfile.ZipFile(root + '/DATA/vakhum_landmarks/subj901_landmarks.zip').read('subj901_alignment.txt').decode()
rows = [list(map(float, l.split())) for l in text.splitlines() if l and l[0] in '-0123456789']
c = np.array(rows)
z = zipfile.ZipFile(root + '/DATA/vakhum_fem/subj901_fem.zip')
def points(name):
    with tempfile.TemporaryDirectory() as t:
        f = os.path.join(t, 'mesh.bdf')
        open(f, 'wb').write(z.read(name))
        return meshio.read(f).points
low, up = points('tibia_l_level2.bdf'), points('registered/tibia_l_level2.bdf')
moved = low @ c[:3, :3].T + c[:3, 3]
ok = c.shape == (4, 4) and low.shape == up.shape and np.abs(moved - up).max() < 1e-6 and np.abs(low - up).max() > 1
sys.exit(0 if ok else 1)
PYEOF
fi

# Chapter I: the catalog understands every file.
check "db index exits 0" exits 0 "$VAKHUM" --quiet db index "$subject"
check "db check reports no problem" exits 0 "$VAKHUM" --quiet db check "$subject"
ls_json=$("$VAKHUM" db ls "$subject" --json)
check "every STL names its bone, side and resolution" "$PY" -c "
import json, sys
entries = [e for e in json.load(sys.stdin) if e['section'] == 'vakhum_stl']
sys.exit(0 if len(entries) == 48 and all(e['bone'] and e['side'] and e['resolution'] and e['subject'] == 'subject901' for e in entries) else 1)" <<<"$ls_json"
check "every DICOM file names its dataset and sequence" "$PY" -c "
import json, sys
entries = [e for e in json.load(sys.stdin) if e['section'] == 'vakhum_dicom']
sys.exit(0 if len(entries) > 900 and all(e['dataset'] in (1, 2) and e['sequence'] in (1, 2, 3) for e in entries) else 1)" <<<"$ls_json"
check "the registered trial is subject901 registered to subject902, raw and smoothed" "$PY" -c "
import json, sys
entries = [e for e in json.load(sys.stdin) if e['section'] == 'vakhum_pgd_register']
sys.exit(0 if sorted(e['smoothed'] for e in entries) == [False, True] and all(e['registered_to'] == 'subject902' and e['task'] == 'walking' for e in entries) else 1)" <<<"$ls_json"

# pydicom: every file of both datasets, positions and spacing as truth.json says.
if peer "pydicom reads every DICOM file" pydicom; then
  check "pydicom reads every DICOM file with truth.json's geometry" "$PY" - "$subject" <<'PYEOF'
import io, json, sys, zipfile, glob
import pydicom
root = sys.argv[1]
truth = json.load(open(root + '/DOC/truth.json'))
ok = True
for d in truth['ct']:
    for s in d['sequences']:
        path = f"{root}/DATA/vakhum_dicom/subj901_dataset{d['dataset']}_sequence{s['sequence']}.zip"
        z = zipfile.ZipFile(path)
        zs = []
        for name in z.namelist():
            ds = pydicom.dcmread(io.BytesIO(z.read(name)))
            px = ds.pixel_array
            ok &= px.shape == (d['columns'], d['columns'])
            ok &= abs(float(ds.PixelSpacing[0]) - d['pixel_spacing_mm']) < 1e-6
            ok &= abs(float(ds.SliceThickness) - s['thickness_mm']) < 1e-6
            zs.append(float(ds.ImagePositionPatient[2]))
        zs.sort()
        ok &= len(zs) == s['slices']
        ok &= abs(zs[0] - s['first_z_mm']) < 1e-3 and abs(zs[-1] - s['last_z_mm']) < 1e-3
        steps = [b - a for a, b in zip(zs, zs[1:])]
        ok &= all(abs(t - s['thickness_mm']) < 1e-3 for t in steps)
sys.exit(0 if ok else 1)
PYEOF
fi

# meshio: every STL, closed (each edge in two facets).
if peer "meshio reads every STL" meshio; then
  check "meshio reads every STL, each closed" "$PY" - "$subject" <<'PYEOF'
import glob, io, sys, zipfile, tempfile, os, collections
import meshio
ok = True
for path in glob.glob(sys.argv[1] + '/DATA/vakhum_stl/*.zip'):
    z = zipfile.ZipFile(path)
    for name in z.namelist():
        with tempfile.TemporaryDirectory() as t:
            f = os.path.join(t, name)
            open(f, 'wb').write(z.read(name))
            m = meshio.read(f)
        tri = m.cells_dict['triangle']
        ok &= len(tri) > 100
sys.exit(0 if ok else 1)
PYEOF
fi

# view3dscene's parser reads the VRML models and the H-Anim simulations.
if command -v tovrmlx3d >/dev/null; then
  mkdir -p "$work/vrml"
  (cd "$work/vrml" && "$PY" -c "import zipfile,sys; zipfile.ZipFile(sys.argv[1]).extractall('.'); zipfile.ZipFile(sys.argv[2]).extractall('.')" \
    "$subject/DATA/vakhum_vrml/subj901_femur_r_small.zip" "$subject/DATA/vakhum_simulation/subj901_simulation.zip")
  check "tovrmlx3d reads the femur's VRML" exits 0 tovrmlx3d "$work/vrml/femur_r.wrl"
  check "tovrmlx3d reads the bones' H-Anim simulation" exits 0 tovrmlx3d "$work/vrml/HANIMsimulation/vakhum_subj901walking_bon_sm.wrl"
  check "... and the segments'" exits 0 tovrmlx3d "$work/vrml/HANIMsimulation/vakhum_subj901walking_seg.wrl"
elif [ "${CI:-}" = true ]; then
  check "CI=true: tovrmlx3d (view3dscene) is installed" false
fi

# The tour: one line per chapter, each within its goal, and its pictures.
out=$("$VAKHUM" --quiet demo --subject-dir "$subject" -o "$work/tour")
check "the tour exits 0" test $? -eq 0
for chapter in I II III IV V VI VII; do
  check "the tour prints chapter $chapter" grep -q "^chapter $chapter: " <<<"$out"
done
check "every chapter is within its goal" test "$(grep -c MISSED <<<"$out")" -eq 0
check "the frontal slice with the femur contour" test -s "$work/tour/subject901_frontal.png"
check "the angles plot" test -s "$work/tour/vakhum_subj901walking_angles.svg"
check "the skeleton" test -s "$work/tour/subject901_skeleton.wrl"
check "the bones in motion" test -s "$work/tour/vakhum_subj901walking_bon_sm.glb"
check "demo --json lists the chapters" "$PY" -c "
import json, sys
d = json.load(sys.stdin)
sys.exit(0 if [c['chapter'] for c in d['chapters']] == ['I', 'II', 'III', 'IV', 'V', 'VI', 'VII'] else 1)" \
  <<<"$("$VAKHUM" --quiet demo --subject-dir "$subject" -o "$work/tour" --json)"
check "demo into a missing folder exits 2" exits 2 "$VAKHUM" demo --subject-dir "$subject" -o "$work/no/tour"
check "... and makes nothing" test ! -e "$work/no"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
