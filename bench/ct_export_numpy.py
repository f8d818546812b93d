#!/usr/bin/python3
"""pydicom + numpy peer of `vakhum ct export FOLDER -o OUT.nrrd` (bench/ct_bench.py).

    ct_export_numpy.py FOLDER OUT.nrrd

Reads every file of FOLDER with pydicom, sorts the slices by
ImagePositionPatient . normal, decodes each into its place in one
preallocated int16 volume (Modality LUT: HU = slope * stored + intercept) and
writes the NRRD that vakhum writes (type short, space
left-posterior-superior, space directions = spacing x direction cosines,
space origin = the first slice's IPP, raw little-endian) with one write of
the volume's own memory. Evenly spaced slices only (the bench series is).
"""
import sys
from pathlib import Path

import numpy as np
import pydicom


def shortest(value):
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def vector(v):
    return "(" + ",".join(shortest(x) for x in v) + ")"


def main(folder, out):
    datasets = [pydicom.dcmread(str(f)) for f in sorted(Path(folder).iterdir()) if f.is_file()]
    row = np.array([float(v) for v in datasets[0].ImageOrientationPatient[:3]])
    column = np.array([float(v) for v in datasets[0].ImageOrientationPatient[3:]])
    normal = np.cross(row, column)
    normal /= np.linalg.norm(normal)
    datasets.sort(key=lambda d: float(np.dot(normal, [float(v) for v in d.ImagePositionPatient])))
    positions = np.array([np.dot(normal, [float(v) for v in d.ImagePositionPatient]) for d in datasets])
    first = datasets[0]
    rows, columns = int(first.Rows), int(first.Columns)
    volume = np.empty((len(datasets), rows, columns), "<i2")
    for k, d in enumerate(datasets):
        slope, intercept = float(d.RescaleSlope), float(d.RescaleIntercept)
        pixels = d.pixel_array
        if slope == 1 and intercept == int(intercept):
            np.add(pixels, int(intercept), out=volume[k], casting="unsafe")
        else:
            volume[k] = np.clip(np.rint(pixels * slope + intercept), -32768, 32767)
    step = (positions[-1] - positions[0]) / (len(positions) - 1) if len(positions) > 1 else 1.0
    row_spacing, column_spacing = (float(v) for v in first.PixelSpacing)
    origin = [float(v) for v in first.ImagePositionPatient]
    header = ("NRRD0004\n# pydicom + numpy CT volume\ntype: short\ndimension: 3\nspace: left-posterior-superior\n"
              f"sizes: {columns} {rows} {len(datasets)}\n"
              f"space directions: {vector(row * column_spacing)} {vector(column * row_spacing)} {vector(normal * step)}\n"
              "kinds: domain domain domain\nendian: little\nencoding: raw\nspace units: \"mm\" \"mm\" \"mm\"\n"
              f"space origin: {vector(origin)}\n\n")
    with open(out, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(memoryview(volume).cast("B"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
