#!/usr/bin/env bash
# vakhum ct info|export|slice given one NRRD or NIfTI volume file instead of
# a DICOM folder (imaging/volume_file.h). The truth is a volume made here:
# HU = i + 20 j + 7 k - 500 on a 20 x 16 x 12 grid of 0.8 x 0.6 x 1.5 mm,
# voxel (0,0,0) at (-10, 5, 100) mm (LPS). The NRRD input is written by hand
# from the format's specification, the NIfTI input and the check of the
# NIfTI output by nibabel (an independent reader and writer). Needs
# /usr/bin/python3 with numpy and nibabel: skipped without them, failed
# without them when CI=true. Prints "N passed, N failed".
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
PY=/usr/bin/python3
require_python_modules numpy nibabel

TRUTH='
import numpy as np
NX, NY, NZ = 20, 16, 12
SPACING = (0.8, 0.6, 1.5)
ORIGIN = (-10.0, 5.0, 100.0)
k, j, i = np.mgrid[0:NZ, 0:NY, 0:NX]
HU = (i + 20 * j + 7 * k - 500).astype(np.int16)  # (z, y, x)
'
$PY - "$work" <<PY
import sys
import nibabel
$TRUTH
work = sys.argv[1]
header = ("NRRD0004\ntype: int16\ndimension: 3\nspace: left-posterior-superior\nsizes: %d %d %d\n"
          "space directions: (%r,0,0) (0,%r,0) (0,0,%r)\nkinds: domain domain domain\nendian: little\n"
          "encoding: raw\nspace origin: (%r,%r,%r)\n\n" % ((NX, NY, NZ) + SPACING + ORIGIN))
with open(work + "/in.nrrd", "wb") as f:
    f.write(header.encode("ascii"))
    f.write(HU.astype("<i2").tobytes())
# NIfTI is RAS: x and y change sign; data are (x, y, z).
affine = np.diag([-SPACING[0], -SPACING[1], SPACING[2], 1.0])
affine[:3, 3] = (-ORIGIN[0], -ORIGIN[1], ORIGIN[2])
image = nibabel.Nifti1Image(np.ascontiguousarray(HU.transpose(2, 1, 0)), affine)
image.set_sform(affine, code=1)
image.set_qform(affine, code=1)
nibabel.save(image, work + "/in.nii.gz")
PY

geometry_is_truth() {  # geometry_is_truth JSON: ct info --json of a volume gives the truth's grid
  $PY - "$1" <<PY
import json, sys
$TRUTH
info = json.loads(sys.argv[1])
assert info["size"] == [NX, NY, NZ], info["size"]
assert all(abs(a - b) < 1e-5 for a, b in zip(info["spacing"], SPACING)), info["spacing"]
assert all(abs(a - b) < 1e-4 for a, b in zip(info["origin"], ORIGIN)), info["origin"]
last = [ORIGIN[a] + ((NX, NY, NZ)[a] - 1) * SPACING[a] for a in range(3)]
assert all(abs(a - b) < 1e-4 for a, b in zip(info["last_voxel"], last)), info["last_voxel"]
assert abs(info["coverage"] - (NZ - 1) * SPACING[2]) < 1e-4
PY
}

for input in in.nrrd in.nii.gz; do
  out=$("$VAKHUM" ct info "$work/$input" --json 2>"$work/stderr")
  check "ct info $input --json: exit 0" test $? -eq 0
  check "ct info $input --json: the grid of the truth in LPS" geometry_is_truth "$out"
  out=$("$VAKHUM" ct info "$work/$input" 2>&1)
  check "ct info $input: size and spacing" contains "$out" "volume of 20 x 16 x 12 voxels, 0.800 x 0.600 x 1.500 mm"
done

# NRRD in, NIfTI out: nibabel reads the voxels and the affine of the truth.
"$VAKHUM" --quiet ct export "$work/in.nrrd" -o "$work/out.nii"
check "ct export in.nrrd -o out.nii: exit 0" test $? -eq 0
check "ct export in.nrrd -o out.nii: nibabel reads the truth" $PY - "$work/out.nii" <<PY
import sys
import nibabel
$TRUTH
image = nibabel.load(sys.argv[1])
assert image.shape == (NX, NY, NZ), image.shape
assert (np.asarray(image.dataobj).transpose(2, 1, 0) == HU).all()
affine = np.diag([-SPACING[0], -SPACING[1], SPACING[2], 1.0])
affine[:3, 3] = (-ORIGIN[0], -ORIGIN[1], ORIGIN[2])
assert np.allclose(image.affine, affine, atol=1e-4), image.affine
PY

# NIfTI in, NRRD out: the raw data after the header are the truth's bytes.
"$VAKHUM" --quiet ct export "$work/in.nii.gz" -o "$work/out.nrrd"
check "ct export in.nii.gz -o out.nrrd: exit 0" test $? -eq 0
check "ct export in.nii.gz -o out.nrrd: the voxels of the truth" $PY - "$work/out.nrrd" <<PY
import sys
$TRUTH
data = open(sys.argv[1], "rb").read()
header, raw = data.split(b"\n\n", 1)
assert b"sizes: 20 16 12" in header and b"encoding: raw" in header and b"endian: little" in header, header
assert raw == HU.astype("<i2").tobytes()
PY

# ct slice reads it too; a volume file is one dataset.
exits 0 "$VAKHUM" --quiet ct slice "$work/in.nrrd" --plane axial --at 107.5 -o "$work/axial.png"
check "ct slice in.nrrd: exit 0" test $? -eq 0
check "ct slice in.nrrd: a PNG" test "$(magic "$work/axial.png" 4)" = 89504e47
check "ct export of a volume file with --dataset 2: exit 2" \
  exits 2 "$VAKHUM" ct export "$work/in.nrrd" --dataset 2 -o "$work/two.nrrd"
check "ct export with --dataset 2: says there is one dataset" contains "$(cat "$work/stderr")" "only dataset 1"
check "ct export with --dataset 2: no output" test ! -e "$work/two.nrrd"
printf 'NRRD0004\ntype: short\ndimension: 3\n' >"$work/bad.nrrd"
check "ct info of a damaged NRRD: exit 3 (ParseError)" exits 3 "$VAKHUM" ct info "$work/bad.nrrd"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
