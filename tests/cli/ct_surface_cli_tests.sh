#!/usr/bin/env bash
# vakhum ct surface driven as a user drives it, on a DICOM dataset written
# here with pydicom: two sequences (1 mm, then 3 mm slices) through a ball of
# radius 8 mm (the "bone", 1200 HU in 40 HU, partial volume by 4^3
# supersampling), a ball of radius 4 mm beside it. The truth is analytic;
# meshio (an independent STL reader) reads what was written. Needs
# /usr/bin/python3 with pydicom, numpy and meshio: skipped without them,
# failed without them when CI=true. Prints "N passed, N failed".
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
PY=/usr/bin/python3
require_python_modules pydicom numpy meshio
json_number() {  # json_number JSON KEY: the first number after "KEY":
  sed -n "s/.*\"$2\": \([-0-9.e+]*\).*/\1/p" <<<"$1" | head -1
}
near() {  # near VALUE TRUTH RELATIVE: |VALUE/TRUTH - 1| <= RELATIVE
  awk -v v="$1" -v t="$2" -v r="$3" 'BEGIN { d = v / t - 1; if (d < 0) d = -d; exit !(d <= r) }'
}

$PY - "$work/dicom" <<'PY'
import sys, os
import numpy as np
import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid
folder = sys.argv[1]
study, frame = generate_uid(), generate_uid()
series_uids = {1: generate_uid(), 2: generate_uid()}
N, PIXEL, ORIGIN = 32, 0.9, (-14.0, -12.0, 100.0)
big, small = (np.array([0.5, 1.0, 115.0]), 8.0), (np.array([-8.5, -6.0, 104.0]), 4.0)
def hu_slice(z, thickness):
    s = (np.arange(4) + 0.5) / 4 - 0.5
    j, i = np.mgrid[0:N, 0:N]
    hits = np.zeros((N, N))
    for a in s:
        for b in s:
            for c in s:
                p = np.stack([ORIGIN[0] + (i + a) * PIXEL, ORIGIN[1] + (j + b) * PIXEL, np.full((N, N), z + c * thickness)], -1)
                hits += (np.linalg.norm(p - big[0], axis=-1) <= big[1]) | (np.linalg.norm(p - small[0], axis=-1) <= small[1])
    return np.rint(40 + 1160 * hits / 64).astype(np.int16)
positions = [(1, 100.0 + k, 1.0) for k in range(16)] + [(2, 118.0 + 3 * k, 3.0) for k in range(5)]
for n, (series, z, thickness) in enumerate(positions):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = "1.2.840.10008.5.1.4.1.1.2"
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = Dataset()
    ds.file_meta = meta
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.SOPClassUID, ds.SOPInstanceUID = meta.MediaStorageSOPClassUID, meta.MediaStorageSOPInstanceUID
    ds.Modality = "CT"
    ds.StudyInstanceUID, ds.FrameOfReferenceUID = study, frame
    ds.SeriesInstanceUID = series_uids[series]
    ds.SeriesNumber, ds.InstanceNumber = series, n + 1
    ds.ImagePositionPatient = [ORIGIN[0], ORIGIN[1], z]
    ds.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
    ds.PixelSpacing = [PIXEL, PIXEL]
    ds.SliceThickness = thickness
    ds.Rows = ds.Columns = N
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
    ds.RescaleIntercept, ds.RescaleSlope = 0, 1
    ds.PixelData = hu_slice(z, thickness).astype("<i2").tobytes()
    os.makedirs(os.path.join(folder, "seq%d" % series), exist_ok=True)
    ds.save_as(os.path.join(folder, "seq%d" % series, "IM%03d" % n), write_like_original=False)
PY
check "DICOM fixture written" test -d "$work/dicom/seq2"
big_volume=$(awk 'BEGIN { printf "%.3f", 4 / 3 * 3.14159265358979 * 8^3 }')
small_volume=$(awk 'BEGIN { printf "%.3f", 4 / 3 * 3.14159265358979 * 4^3 }')

help=$("$VAKHUM" ct surface --help)
check "ct surface --help has an Example line" contains "$help" "Example: vakhum ct surface"

# Everything, then the largest component, then the one around a seed.
all=$("$VAKHUM" --quiet ct surface "$work/dicom" --threshold 620 -o "$work/all.stl" --json)
check "all: exit 0 and an STL" test -s "$work/all.stl"
check "all: two components found and kept" test "$(json_number "$all" components_found)/$(json_number "$all" components_kept)" = "2/2"
check "all: closed" contains "$all" '"closed": true'
check "all: manifold" contains "$all" '"manifold": true'
check "all: volume of both balls within 3 %" near "$(json_number "$all" volume_mm3)" \
  "$(awk -v a="$big_volume" -v b="$small_volume" 'BEGIN { print a + b }')" 0.03
big=$("$VAKHUM" --quiet ct surface "$work/dicom" --threshold 620 --largest 1 -o "$work/big.stl" --json)
check "--largest 1 keeps one of two" test "$(json_number "$big" components_found)/$(json_number "$big" components_kept)" = "2/1"
check "--largest 1 is the big ball (volume within 3 %)" near "$(json_number "$big" volume_mm3)" "$big_volume" 0.03
small=$("$VAKHUM" --quiet ct surface "$work/dicom" --threshold 620 --seed=-8.5,-6,104 -o "$work/small.ply" --json)
check "--seed in the small ball keeps it (volume within 5 %)" near "$(json_number "$small" volume_mm3)" "$small_volume" 0.05
check "meshio reads the STL with the counts of --json" $PY -c "
import json, sys, meshio
m = meshio.read(sys.argv[1]); j = json.loads(sys.argv[2])
tri = sum(len(c.data) for c in m.cells if c.type == 'triangle')
# meshio's STL reader keeps 3 points a facet unless merged: compare unique points
import numpy as np
sys.exit(0 if tri == j['facets'] and len(np.unique(m.points, axis=0)) == j['vertices'] else 1)" "$work/big.stl" "$big"
check "the big ball's centre and radius (meshio points within 0.3 mm of r = 8)" $PY -c "
import sys, meshio, numpy as np
p = meshio.read(sys.argv[1]).points; r = np.linalg.norm(p - [0.5, 1.0, 115.0], axis=1)
sys.exit(0 if abs(r - 8).max() < 0.3 else 1)" "$work/big.stl"
smooth=$("$VAKHUM" --quiet ct surface "$work/dicom" --threshold 620 --largest 1 --smooth 10 -o "$work/smooth.stl" --json)
check "--smooth 10 keeps the volume within 1 %" near "$(json_number "$smooth" volume_mm3)" "$(json_number "$big" volume_mm3)" 0.01
check "--smooth 10 stays closed" contains "$smooth" '"closed": true'
text=$("$VAKHUM" --quiet ct surface "$work/dicom" --threshold 620 --largest 1 -o "$work/big.wrl")
check "text summary names the output and says closed" contains "$text" "$work/big.wrl: "
check "text summary says closed and manifold" contains "$text" "closed, manifold"

# Mistakes: exit 2 before any work, exit 4 for an empty surface; nothing written.
check "--seed with --largest exits 2" exits 2 "$VAKHUM" ct surface "$work/dicom" --threshold 620 --seed 0,0,0 --largest 1 -o "$work/x.stl"
check "--seed with two numbers exits 2" exits 2 "$VAKHUM" ct surface "$work/dicom" --threshold 620 --seed 0,0 -o "$work/x.stl"
check "a threshold at the air padding exits 2" exits 2 "$VAKHUM" ct surface "$work/dicom" --threshold -1024 -o "$work/x.stl"
check "an output that is no surface format exits 2" exits 2 "$VAKHUM" ct surface "$work/dicom" --threshold 620 -o "$work/x.txt"
check "no threshold exits 2" exits 2 "$VAKHUM" ct surface "$work/dicom" -o "$work/x.stl"
check "a threshold above every voxel exits 4" exits 4 "$VAKHUM" ct surface "$work/dicom" --threshold 3000 -o "$work/x.stl"
check "the failures wrote nothing" test ! -e "$work/x.stl" -a ! -e "$work/x.txt"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
