#!/usr/bin/env python3
"""Side-by-side benchmark of `vakhum ct surface`'s isosurface (docs/ct-surface.md).

1. builds a 256 x 256 x 300 int16 CT volume (0.8 mm pixels, 1 mm slices) of a
   femur-like bone: a hollow shaft (cortex 1500 HU, marrow 30 HU), a head and
   two condyles, in muscle (40 HU) in air (-1000 HU); partial volume by a
   one-voxel ramp across each signed-distance boundary, seeded Gaussian noise
   (sigma 15 HU); written as NRRD;
2. times, best of --repeat, the isosurface at --threshold (default 200 HU):
     vakhum  isosurface() in-process (bench/ct_surface_driver), all cores and 1 thread
     VTK     vtkFlyingEdges3D.Update() (python3-vtk9, its SMP backend on all cores),
             normals and scalars off (the same output: points and triangles), and
             with VTK's defaults (normals and scalars on);
             vtkMarchingCubes.Update() for reference
3. prints the times, the ratio vakhum / vtkFlyingEdges3D (goal <= 0.7), and the
   points, facets, area and volume of each surface.

    /usr/bin/python3 bench/ct_surface_bench.py --driver build-bench/bench/ct_surface_driver
"""
import argparse
import json
import os
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk

NX, NY, NZ = 256, 256, 300
PIXEL, STEP = 0.8, 1.0
ORIGIN = (-102.0, -110.0, 500.0)


def capsule_distance(p, a, b, r):
    a, b = np.asarray(a, np.float32), np.asarray(b, np.float32)
    ab = b - a
    t = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1) - r


def smooth_union(d1, d2, k):
    h = np.clip(0.5 + 0.5 * (d2 - d1) / k, 0.0, 1.0)
    return d2 * (1 - h) + d1 * h - k * h * (1 - h)


def build_volume():
    rng = np.random.default_rng(9)
    volume = np.empty((NZ, NY, NX), np.int16)
    y, x = np.mgrid[0:NY, 0:NX].astype(np.float32)
    for k in range(NZ):
        p = np.stack([ORIGIN[0] + x * PIXEL, ORIGIN[1] + y * PIXEL, np.full_like(x, ORIGIN[2] + k * STEP)], axis=-1)
        shaft = capsule_distance(p, (0, 0, 560), (6, 4, 740), 14.0)
        head = np.linalg.norm(p - np.array([-28, -2, 770], np.float32), axis=-1) - 23.0
        neck = capsule_distance(p, (-28, -2, 770), (4, 3, 745), 13.0)
        condyles = np.minimum(np.linalg.norm((p - np.array([-20, 5, 545], np.float32)) / [1, 1.4, 1.1], axis=-1) - 19,
                              np.linalg.norm((p - np.array([20, 5, 545], np.float32)) / [1, 1.4, 1.1], axis=-1) - 19)
        bone = smooth_union(smooth_union(smooth_union(shaft, head, 8.0), neck, 8.0), condyles, 12.0)
        marrow = capsule_distance(p, (0, 0, 590), (6, 4, 720), 8.0)
        muscle = np.linalg.norm(p[..., :2] - [0, 0], axis=-1) - 70.0
        inside = lambda d: np.clip(0.5 - d / PIXEL, 0.0, 1.0)
        hu = -1000 + 1040 * inside(muscle)
        hu = hu + (1500 - hu) * inside(bone)
        hu = hu + (30 - hu) * inside(marrow)
        volume[k] = np.rint(hu + rng.normal(0, 15, hu.shape)).astype(np.int16)
    return volume


def write_nrrd(volume, path):
    header = (f"NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: {NX} {NY} {NZ}\n"
              f"space directions: ({PIXEL},0,0) (0,{PIXEL},0) (0,0,{STEP})\nendian: little\nencoding: raw\n"
              f"space origin: ({ORIGIN[0]},{ORIGIN[1]},{ORIGIN[2]})\n\n")
    with open(path, "wb") as out:
        out.write(header.encode())
        out.write(volume.astype("<i2").tobytes())


def vtk_image(volume):
    image = vtk.vtkImageData()
    image.SetDimensions(NX, NY, NZ)
    image.SetSpacing(PIXEL, PIXEL, STEP)
    image.SetOrigin(*ORIGIN)
    image.GetPointData().SetScalars(numpy_to_vtk(volume.ravel(), deep=True, array_type=vtk.VTK_SHORT))
    return image


def time_vtk(make, image, threshold, repeat, **settings):
    times, out = [], None
    for _ in range(repeat):
        f = make()
        f.SetInputData(image)
        f.SetValue(0, threshold)
        for name, value in settings.items():
            getattr(f, name)(value)
        start = time.perf_counter()
        f.Update()
        times.append(time.perf_counter() - start)
        out = f.GetOutput()
    mass = vtk.vtkMassProperties()
    mass.SetInputData(out)
    mass.Update()
    return {"seconds": min(times), "vertices": out.GetNumberOfPoints(), "facets": out.GetNumberOfCells(),
            "area_mm2": mass.GetSurfaceArea(), "volume_mm3": mass.GetVolume()}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--driver", required=True, help="bench/ct_surface_driver")
    parser.add_argument("--threshold", type=float, default=200.0)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--workdir", help="keep the volume there")
    args = parser.parse_args()

    work = Path(args.workdir or tempfile.mkdtemp(prefix="vakhum-ct-surface-"))
    work.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    volume = build_volume()
    nrrd = work / "femur.nrrd"
    write_nrrd(volume, nrrd)
    print(f"volume: {NX} x {NY} x {NZ} int16 ({volume.nbytes / 2**20:.0f} MiB), built in "
          f"{time.perf_counter() - start:.1f} s; threshold {args.threshold} HU; best of {args.repeat}")

    def ours(threads):
        out = subprocess.run([args.driver, str(nrrd), str(args.threshold), str(args.repeat), str(threads)],
                             check=True, capture_output=True, text=True).stdout
        return json.loads(out)

    rows = [("vakhum isosurface, all cores", ours(0)), ("vakhum isosurface, 1 thread", ours(1))]
    image = vtk_image(volume)
    rows.append(("vtkFlyingEdges3D, no normals/scalars",
                 time_vtk(vtk.vtkFlyingEdges3D, image, args.threshold, args.repeat, SetComputeNormals=0,
                          SetComputeScalars=0)))
    rows.append(("vtkFlyingEdges3D, VTK defaults", time_vtk(vtk.vtkFlyingEdges3D, image, args.threshold, args.repeat)))
    rows.append(("vtkMarchingCubes, no normals/scalars",
                 time_vtk(vtk.vtkMarchingCubes, image, args.threshold, max(1, args.repeat // 2), SetComputeNormals=0,
                          SetComputeScalars=0)))
    backend = vtk.vtkSMPTools.GetBackend()
    print(f"VTK {vtk.vtkVersion.GetVTKVersion()}, SMP backend {backend} with "
          f"{vtk.vtkSMPTools.GetEstimatedNumberOfThreads()} threads; {os.cpu_count()} cores")
    print(f"{'':38} {'seconds':>9} {'vertices':>10} {'facets':>10} {'area mm2':>12} {'volume mm3':>13}")
    for name, r in rows:
        print(f"{name:38} {r['seconds']:9.4f} {r['vertices']:10d} {r['facets']:10d} {r['area_mm2']:12.1f} "
              f"{r['volume_mm3']:13.1f}")
    flying = rows[2][1]["seconds"]
    print(f"ratio vakhum (all cores) / vtkFlyingEdges3D (no normals): {rows[0][1]['seconds'] / flying:.2f} "
          f"(goal <= 0.7)")
    print(f"ratio vakhum (all cores) / vtkFlyingEdges3D (defaults):   {rows[0][1]['seconds'] / rows[3][1]['seconds']:.2f}")
    print(f"ratio vakhum (1 thread)  / vtkFlyingEdges3D (no normals): {rows[1][1]['seconds'] / flying:.2f}")
    print(f"vakhum surface closed: {rows[0][1]['closed']}, manifold: {rows[0][1]['manifold']}")


if __name__ == "__main__":
    main()
