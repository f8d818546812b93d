#!/usr/bin/env python3
"""Side-by-side benchmark of the CT datasets (guide chapter II), in one run.

1. writes a 500-slice 512x512 int16 CT series with pydicom (Part-10, explicit
   VR little endian, 1 mm pixels, 1.0241 mm slice step so that a frontal
   slice at 1 mm is 512 x 512), file names shuffled;
2. load (folder -> stacked HU volume), best of N:
     vakhum   scan_dicom + group_ct_datasets + load_volume (vakhum_bench
              kernel ct_load, all cores and 1 thread)
     pydicom  dcmread every file, sort by ImagePositionPatient . normal,
              numpy.stack, RescaleSlope/Intercept to int16 HU
     VTK      vtkDICOMImageReader on the folder (python3-vtk9)
3. a 512 x 512 frontal reslice through the middle: vakhum reslice()
   (kernel ct_frontal_reslice) against scipy.ndimage.map_coordinates
   (order 1) on the same volume;
4. with --vakhum: `vakhum ct export` of a 300-slice series of the same kind
   to NRRD in --export-dir (default /dev/shm), the whole process, against
   bench/ct_export_numpy.py (pydicom + numpy, the same NRRD), run
   alternately, best of N by wall time; user and system time and peak RSS
   from wait4(); the two files' voxel bytes must be equal.

    /usr/bin/python3 bench/ct_bench.py --bench build-bench/bench/vakhum_bench --vakhum build-bench/vakhum
Goals (issue): load >= 3x pydicom, >= 2x VTK; reslice >= 3x scipy;
export >= 3x pydicom + numpy (>= 5x better), touching each page once.
Either of --bench and --vakhum may be left out, and its sections with it.
"""
import argparse
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

SLICES, SIZE, PIXEL, STEP = 500, 512, 1.0, 1.0241
EXPORT_SLICES = 300


def write_series(folder, slices=SLICES):
    folder.mkdir(parents=True, exist_ok=True)
    study, series, frame = generate_uid(), generate_uid(), generate_uid()
    y, x = np.mgrid[0:SIZE, 0:SIZE]
    r = np.hypot(x - SIZE / 2, y - SIZE / 2)
    rng = np.random.default_rng(1)
    order = list(range(slices))
    random.Random(1).shuffle(order)
    for index, k in enumerate(order):
        z = k * STEP
        hu = np.where(r < 60, 1200, np.where(r < 200, 40 + 0.5 * z, -1000)) + rng.integers(-20, 20, (SIZE, SIZE))
        meta = FileMetaDataset()
        meta.MediaStorageSOPClassUID = "1.2.840.10008.5.1.4.1.1.2"
        meta.MediaStorageSOPInstanceUID = generate_uid()
        meta.TransferSyntaxUID = ExplicitVRLittleEndian
        ds = Dataset()
        ds.file_meta = meta
        ds.is_little_endian, ds.is_implicit_VR = True, False
        ds.SOPClassUID, ds.SOPInstanceUID = meta.MediaStorageSOPClassUID, meta.MediaStorageSOPInstanceUID
        ds.Modality = "CT"
        ds.StudyInstanceUID, ds.SeriesInstanceUID, ds.FrameOfReferenceUID = study, series, frame
        ds.SeriesNumber, ds.InstanceNumber = 1, k + 1
        ds.ImagePositionPatient = [-255.5, -255.5, round(z, 4)]
        ds.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
        ds.PixelSpacing = [PIXEL, PIXEL]
        ds.SliceThickness = STEP
        ds.Rows = ds.Columns = SIZE
        ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
        ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
        ds.RescaleIntercept, ds.RescaleSlope = -1024, 1
        ds.PixelData = (hu + 1024).astype("<i2").tobytes()
        ds.save_as(folder / f"IM{index:05d}", write_like_original=False)


def best_of(function, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def load_pydicom(folder):
    datasets = [pydicom.dcmread(str(f)) for f in folder.iterdir()]
    normal = np.cross(datasets[0].ImageOrientationPatient[:3], datasets[0].ImageOrientationPatient[3:])
    datasets.sort(key=lambda d: float(np.dot(normal, [float(v) for v in d.ImagePositionPatient])))
    volume = np.stack([d.pixel_array for d in datasets])
    slope, intercept = float(datasets[0].RescaleSlope), float(datasets[0].RescaleIntercept)
    return (volume * slope + intercept).astype(np.int16) if slope != 1 else (volume + int(intercept)).astype(np.int16)


def load_vtk(folder):
    from vtkmodules.vtkIOImage import vtkDICOMImageReader
    reader = vtkDICOMImageReader()
    reader.SetDirectoryName(str(folder))
    reader.Update()
    return reader.GetOutput()


def frontal_scipy(volume):
    from scipy.ndimage import map_coordinates
    rows, columns = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    z_extent = (SLICES - 1) * STEP
    # Row r is z = z_extent - r (head up), column c is x index c; y at the centre (255.5).
    coordinates = np.stack([(z_extent - rows * PIXEL) / STEP, np.full_like(rows, (SIZE - 1) / 2), columns])
    return map_coordinates(volume, coordinates, order=1)


def kernels(bench, folder, repeat):
    env = dict(os.environ, VAKHUM_CT_BENCH_DIR=str(folder))
    out = subprocess.run([bench, "--benchmark_filter=ct_", "--benchmark_format=json",
                          f"--benchmark_repetitions={repeat}", "--benchmark_report_aggregates_only=false"],
                         check=True, env=env, capture_output=True, text=True).stdout
    best = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration" or "error_occurred" in b:
            continue
        best[b["name"]] = min(best.get(b["name"], float("inf")), b["real_time"] / 1000.0)  # ms -> s
    return best


def timed_process(command):
    """Wall, user and system seconds and peak RSS (bytes) of one process, by
    /usr/bin/time: wait4() here would report this script's own peak, which a
    forked child inherits through exec."""
    process = subprocess.run(["/usr/bin/time", "-f", "TIME %e %U %S %M"] + command, stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
    if process.returncode != 0:
        sys.exit(f"failed ({process.returncode}): {' '.join(command)}\n{process.stderr}")
    fields = [line for line in process.stderr.splitlines() if line.startswith("TIME ")][-1].split()
    return {"wall": float(fields[1]), "user": float(fields[2]), "sys": float(fields[3]), "rss": int(fields[4]) * 1024}


def nrrd_data(path):
    data = Path(path).read_bytes()
    return data[data.index(b"\n\n") + 2:]


def export_section(vakhum, folder, out_dir, repeat):
    ours_out, peer_out = os.path.join(out_dir, "vakhum-bench-ours.nrrd"), os.path.join(out_dir, "vakhum-bench-numpy.nrrd")
    peer = [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "ct_export_numpy.py")]
    runs = {"vakhum": [], "numpy": []}
    try:
        for _ in range(repeat):  # alternately, so that the load falls on both
            for name, command, out in (("vakhum", [vakhum, "--quiet", "ct", "export", str(folder), "-o", ours_out], ours_out),
                                       ("numpy", peer + [str(folder), peer_out], peer_out)):
                if os.path.exists(out):
                    os.remove(out)  # each run writes a new file, as a user's first export does
                runs[name].append(timed_process(command))
        same = nrrd_data(ours_out) == nrrd_data(peer_out)
        volume_mb = os.path.getsize(ours_out) / 1e6
    finally:
        for out in (ours_out, peer_out):
            if os.path.exists(out):
                os.remove(out)
    best = {name: min(r, key=lambda x: x["wall"]) for name, r in runs.items()}
    print(f"ct export: {EXPORT_SLICES} slices {SIZE}x{SIZE} -> NRRD in {out_dir} ({volume_mb:.0f} MB), whole process, "
          f"best of {repeat}, load average {os.getloadavg()[0]:.1f}")
    for name in ("vakhum", "numpy"):
        b = best[name]
        print(f"  {name:7s} wall {b['wall'] * 1000:7.0f} ms  user {b['user'] * 1000:6.0f} ms  sys {b['sys'] * 1000:6.0f} ms"
              f"  peak RSS {b['rss'] / 1e6:6.0f} MB")
    ratio = best["numpy"]["wall"] / best["vakhum"]["wall"]
    print(f"  ratio {ratio:5.2f}x (goal >= 3x, >= 5x better); voxel data {'identical' if same else 'DIFFER'}")
    if not same:
        sys.exit("the exported voxels differ")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", help="vakhum_bench executable (-DVAKHUM_BUILD_BENCH=ON): load and reslice")
    parser.add_argument("--vakhum", help="vakhum executable: ct export")
    parser.add_argument("--export-dir", default="/dev/shm", help="where ct export writes (default /dev/shm)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--keep", help="write the series here and keep it")
    args = parser.parse_args()
    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="vakhum-ct-bench-"))
    folder = work / "series"
    try:
        if args.vakhum:
            export_folder = work / "export-series"
            if not export_folder.exists():
                print(f"writing {EXPORT_SLICES} slices of {SIZE}x{SIZE} into {export_folder} ...", file=sys.stderr)
                write_series(export_folder, EXPORT_SLICES)
            load_pydicom(export_folder)  # warm the page cache for both
            export_section(args.vakhum, export_folder, args.export_dir, args.repeat)
        if not args.bench:
            return
        if not folder.exists():
            print(f"writing {SLICES} slices of {SIZE}x{SIZE} into {folder} ...", file=sys.stderr)
            write_series(folder)
        load_pydicom(folder)  # warm the page cache for everyone
        ours = kernels(args.bench, folder, args.repeat)
        t_pydicom, volume = best_of(lambda: load_pydicom(folder), args.repeat)
        t_vtk, image = best_of(lambda: load_vtk(folder), args.repeat)
        t_scipy, frontal = best_of(lambda: frontal_scipy(volume), args.repeat)
        assert volume.shape == (SLICES, SIZE, SIZE) and image.GetDimensions() == (SIZE, SIZE, SLICES)
        t_load, t_load1 = ours["ct_load/0/real_time"], ours["ct_load/1/real_time"]
        t_reslice = ours["ct_frontal_reslice/real_time"]
        cores = os.cpu_count()
        print(f"CT load: {SLICES} slices {SIZE}x{SIZE} int16 ({SLICES * SIZE * SIZE * 2 / 2**20:.0f} MiB), "
              f"best of {args.repeat}, {cores} cores")
        print(f"  vakhum ({cores} threads)  {t_load * 1000:8.1f} ms")
        print(f"  vakhum (1 thread)   {t_load1 * 1000:8.1f} ms")
        print(f"  pydicom + numpy     {t_pydicom * 1000:8.1f} ms   ratio {t_pydicom / t_load:5.2f}x (goal >= 3x); "
              f"1 thread {t_pydicom / t_load1:5.2f}x")
        print(f"  VTK DICOMImageReader {t_vtk * 1000:7.1f} ms   ratio {t_vtk / t_load:5.2f}x (goal >= 2x); "
              f"1 thread {t_vtk / t_load1:5.2f}x")
        print(f"frontal reslice {frontal.shape[1]}x{frontal.shape[0]}, trilinear")
        print(f"  vakhum reslice      {t_reslice * 1000:8.2f} ms")
        print(f"  scipy map_coordinates(order=1) {t_scipy * 1000:8.2f} ms   ratio {t_scipy / t_reslice:5.2f}x (goal >= 3x)")
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
