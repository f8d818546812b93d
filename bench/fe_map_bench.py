#!/usr/bin/python3
"""BONEMAT material mapping, side by side with py_bonemat_abaqus.

Writes a synthetic bone-like CT as DICOM (pydicom: orientation [1,0,0,0,1,0],
SpacingBetweenSlices, as py_bonemat needs) and a distorted hexahedral mesh of
it as an Abaqus .inp with *Part/*Assembly, runs py_bonemat_abaqus (the peer,
GPL, run only) and vakhum (bench/fe_map_driver, the same parameter file) for
V2 (integration = HU) and V3 (integration = E) on hexahedra and V1
(integration = None), V2 and V3 on tetrahedra, with gapValue = 0, and prints
the per-element agreement of E and the wall times. (V1 is defined
differently: py_bonemat gives each voxel to the first tetrahedron that
claims it, vakhum to every element that contains its centre.) `--large` adds a
half-pelvis-sized case (vakhum only).

    /usr/bin/python3 bench/fe_map_bench.py --driver build/bench/fe_map_driver
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np
import pydicom
from pydicom.dataset import FileDataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

PEER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "peers", "py_bonemat_abaqus")


def bone_hu(x, y, z):
    """A femoral-shaft-like phantom (mm -> HU): air, soft tissue, a cortical
    shell whose thickness varies along z, trabecular bone with a smooth
    pattern, marrow in the middle."""
    r = np.hypot(x - 2.0 * np.sin(z / 40.0), y)
    outer = 14.0 + 2.0 * np.cos(z / 25.0)
    inner = outer - (3.0 + 1.5 * np.sin(z / 17.0))
    cortex = 1500.0 + 150.0 * np.sin(x / 3.0 + z / 11.0)
    trabecular = 350.0 + 200.0 * np.sin(x / 2.3) * np.cos(y / 1.9) * np.sin(z / 3.1)
    hu = np.where(r < outer + 8, 40.0, -1000.0)  # soft tissue, air
    hu = np.where(r < outer, cortex, hu)
    hu = np.where(r < inner, trabecular, hu)
    hu = np.where(r < 0.45 * inner, 20.0, hu)    # marrow
    return np.round(hu)


def write_ct(folder, size, pixel, slices, spacing):
    os.makedirs(folder, exist_ok=True)
    study, series, frame = generate_uid(), generate_uid(), generate_uid()
    corner = -0.5 * pixel * (size - 1)
    xs = corner + pixel * np.arange(size)
    X, Y = np.meshgrid(xs, xs)  # X varies along columns
    for k in range(slices):
        z = k * spacing
        meta = FileMetaDataset()
        meta.MediaStorageSOPClassUID = "1.2.840.10008.5.1.4.1.1.2"
        meta.MediaStorageSOPInstanceUID = generate_uid()
        meta.TransferSyntaxUID = ExplicitVRLittleEndian
        ds = FileDataset(None, {}, file_meta=meta, preamble=b"\0" * 128)
        ds.SOPClassUID = meta.MediaStorageSOPClassUID
        ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
        ds.Modality = "CT"
        ds.StudyInstanceUID, ds.SeriesInstanceUID, ds.FrameOfReferenceUID = study, series, frame
        ds.SeriesNumber, ds.InstanceNumber = 1, k + 1
        ds.Rows = ds.Columns = size
        ds.PixelSpacing = [pixel, pixel]
        ds.SliceThickness = spacing
        ds.SpacingBetweenSlices = spacing
        ds.ImagePositionPatient = [corner, corner, z]
        ds.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
        ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
        ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 0
        ds.RescaleIntercept, ds.RescaleSlope = -1024, 1
        ds.PixelData = (bone_hu(X, Y, np.full_like(X, z)) + 1024).astype("<u2").tobytes()
        ds.is_little_endian, ds.is_implicit_VR = True, False
        ds.save_as(os.path.join(folder, "CT%04d.dcm" % k), write_like_original=False)


def hex_mesh(cells, low, high, jitter, seed=1):
    """A structured hex grid on the box [low, high] with interior nodes moved
    at random by up to `jitter` of a cell (distorted, still valid)."""
    n = np.array(cells) + 1
    axes = [np.linspace(low[i], high[i], n[i]) for i in range(3)]
    Z, Y, X = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    nodes = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    step = (np.array(high) - np.array(low)) / np.array(cells)
    interior = np.ones(X.shape, bool)
    interior[[0, -1], :, :] = interior[:, [0, -1], :] = interior[:, :, [0, -1]] = False
    rng = np.random.default_rng(seed)
    nodes[interior.ravel()] += rng.uniform(-jitter, jitter, (interior.sum(), 3)) * step
    nid = lambda i, j, k: 1 + i + n[0] * (j + n[1] * k)
    elements = []
    for k in range(cells[2]):
        for j in range(cells[1]):
            for i in range(cells[0]):
                elements.append([nid(i, j, k), nid(i + 1, j, k), nid(i + 1, j + 1, k), nid(i, j + 1, k),
                                 nid(i, j, k + 1), nid(i + 1, j, k + 1), nid(i + 1, j + 1, k + 1), nid(i, j + 1, k + 1)])
    return nodes, elements


def tetra_mesh(nodes, hexes):
    """Each hexahedron split into 6 tetrahedra about its diagonal 0-6 (Kuhn),
    each ordered with a positive volume (0-1-2 counter-clockwise seen from 3)."""
    tetras = []
    for h in hexes:
        for a, b in ((1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1)):
            t = [h[0], h[a], h[b], h[6]]
            x = [nodes[v - 1] for v in t]
            if np.dot(np.cross(x[1] - x[0], x[2] - x[0]), x[3] - x[0]) < 0:
                t[1], t[2] = t[2], t[1]
            tetras.append(t)
    return tetras


def write_inp(path, nodes, elements):
    with open(path, "w") as f:
        f.write("*Heading\n** synthetic bone mesh\n*Part, name=Bone\n*Node\n")
        for i, p in enumerate(nodes):
            f.write("%d, %.9f, %.9f, %.9f\n" % (i + 1, p[0], p[1], p[2]))
        f.write("*Element, type=%s\n" % ("C3D8" if len(elements[0]) == 8 else "C3D4"))
        for e, element in enumerate(elements):
            f.write("%d, %s\n" % (e + 1, ", ".join(str(v) for v in element)))
        f.write("*End Part\n**\n*Assembly, name=Assembly\n*Instance, name=Bone-1, part=Bone\n*End Instance\n"
                "**\n*End Assembly\n")


def write_driver_mesh(path, nodes, elements):
    with open(path, "w") as f:
        f.write("nodes %d\n" % len(nodes))
        for i, p in enumerate(nodes):
            f.write("%d %.9f %.9f %.9f\n" % (i + 1, p[0], p[1], p[2]))
        f.write("elements %d\n" % len(elements))
        for e, element in enumerate(elements):
            f.write("%d %s\n" % (e + 1, " ".join(str(v) for v in element)))


PARAMETERS = """# Pegg & Gill 2016, VAKHUM half pelvis
integration = {integration}
gapValue = 0
groupingDensity = mean
intSteps = {steps}
rhoQCTa = -0.021075
rhoQCTb = 0.000786
calibrationCorrect = False
numEparam = single
Ea1 = 0
Eb1 = 2017.3
Ec1 = 2.46
minVal = 0.000001
poisson = 0.3
"""


def peer_moduli(mat_inp):
    """Per-element E from py_bonemat's <mesh>MAT.inp: elsets -> sections -> materials."""
    text = open(mat_inp).read()
    elsets = {}
    for name, body in re.findall(r"\*Elset, elset=(\S+)\n([^*]*)", text):
        elsets[name] = [int(v) for v in re.split(r"[,\s]+", body.strip()) if v]
    sections = dict(re.findall(r"\*Solid Section, elset=(\S+), material=(\S+)", text))
    materials = {name: float(e) for name, e in re.findall(r"\*Material, name=(\S+)\n\*Elastic\n([^,]+),", text)}
    moduli = {}
    for elset, material in sections.items():
        for element in elsets[elset]:
            moduli[element] = materials[material]
    return moduli


def run_peer(work, params, ct, inp):
    code = "from py_bonemat_abaqus.run import run; run(%r, %r, %r)" % (params, ct, inp)
    env = dict(os.environ, PYTHONPATH=PEER)
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", code], cwd=work, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit("py_bonemat failed:\n" + done.stdout[-2000:] + done.stderr[-2000:])
    return peer_moduli(inp[:-4] + "MAT.inp"), seconds


def run_ours(driver, params, ct, mesh, out, repeat=3):
    """The best of `repeat` runs (the machine is shared), with the stages of that run."""
    best = None
    for _ in range(repeat):
        start = time.perf_counter()
        done = subprocess.run([driver, params, ct, mesh, out], capture_output=True, text=True)
        seconds = time.perf_counter() - start
        if done.returncode != 0:
            sys.exit("fe_map_driver failed:\n" + done.stderr)
        if best is None or seconds < best[0]:
            best = (seconds, done.stdout)
    seconds = best[0]
    stages = dict((k, float(v)) for k, v in (line.split() for line in best[1].split("\n") if line))
    moduli = {}
    for line in open(out):
        fields = line.split()
        moduli[int(fields[0])] = float(fields[3])
    return moduli, seconds, stages


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--driver", default="build/bench/fe_map_driver")
    parser.add_argument("--cells", type=int, nargs=3, default=[12, 12, 16], help="hex cells of the peer case")
    parser.add_argument("--steps", type=int, default=4)
    parser.add_argument("--large", action="store_true", help="also a half-pelvis-sized case, vakhum only")
    parser.add_argument("--workdir", help="keep the files here")
    args = parser.parse_args()
    work = args.workdir or tempfile.mkdtemp(prefix="fe_map_bench-")
    os.makedirs(work, exist_ok=True)

    ct = os.path.join(work, "ct")
    if not os.path.isdir(ct):
        write_ct(ct, size=96, pixel=0.5, slices=80, spacing=1.0)  # 48 x 48 x 79 mm
    nodes, elements = hex_mesh(args.cells, (-18, -18, 4), (18, 18, 74), jitter=0.2)
    inp, mesh = os.path.join(work, "bone.inp"), os.path.join(work, "bone.txt")
    write_inp(inp, nodes, elements)
    write_driver_mesh(mesh, nodes, elements)
    tetras = tetra_mesh(*hex_mesh([5, 5, 5], (-5, -5, 30), (5, 5, 40), jitter=0.2))
    cases = [("hexa8", nodes, elements, (("V2", "HU"), ("V3", "E"))),
             ("tetra4", hex_mesh([5, 5, 5], (-5, -5, 30), (5, 5, 40), jitter=0.2)[0], tetras,
              (("V1", "None"), ("V2", "HU"), ("V3", "E")))]
    print("CT 96 x 96 x 80 (0.5 x 0.5 x 1 mm); n = %d; gap 0" % args.steps)
    print("E per element, vakhum vs py_bonemat_abaqus; wall times of the whole run (vakhum: best of 3)")
    print("%-14s %12s %12s %10s %10s %10s %9s %12s" % ("", "max rel diff", "mean rel", "<= 0.5 %", "peer s",
                                                        "vakhum s", "speed-up", "map only s"))
    for shape, case_nodes, case_elements, methods in cases:
        write_inp(inp, case_nodes, case_elements)
        write_driver_mesh(mesh, case_nodes, case_elements)
        for method, integration in methods:
            params = os.path.join(work, "params_%s.txt" % integration)
            with open(params, "w") as f:
                f.write(PARAMETERS.format(integration=integration, steps=args.steps))
            peer, peer_seconds = run_peer(work, params, ct, inp)
            ours, our_seconds, stages = run_ours(args.driver, params, ct, mesh,
                                                 os.path.join(work, "ours_%s_%s.txt" % (shape, method)))
            ids = sorted(ours)
            a = np.array([ours[i] for i in ids])
            b = np.array([peer[i] for i in ids])
            # py_bonemat's V1 is NaN for a tetrahedron left without a voxel of its own.
            known = np.isfinite(b)
            rel = np.abs(a[known] - b[known]) / np.abs(b[known])
            label = "%s %d %s" % (shape, len(case_elements), method)
            within = "%d/%d" % ((rel <= 0.005).sum(), len(rel))
            print("%-14s %11.2e%% %11.2e%% %10s %10.2f %10.3f %8.0fx %12.4f%s" % (
                label, 100 * rel.max(), 100 * rel.mean(), within, peer_seconds, our_seconds, peer_seconds / our_seconds,
                stages["map_materials"], "" if known.all() else "  (%d peer NaN left out)" % (~known).sum()))
    if args.large:
        large_ct = os.path.join(work, "ct_large")
        if not os.path.isdir(large_ct):
            write_ct(large_ct, size=512, pixel=0.4, slices=200, spacing=1.0)  # 205 x 205 x 199 mm
        nodes, elements = hex_mesh([50, 50, 40], (-18, -18, 4), (18, 18, 190), jitter=0.2)
        write_driver_mesh(mesh, nodes, elements)
        for method, integration in (("V2", "HU"), ("V3", "E")):
            params = os.path.join(work, "params_%s.txt" % integration)
            _, seconds, stages = run_ours(args.driver, params, large_ct, mesh, os.path.join(work, "large.txt"))
            print("large %s: CT 512 x 512 x 200, %d hexa8: %.2f s in all, load CT %.2f s, map %.3f s" %
                  (method, len(elements), seconds, stages["load_ct"], stages["map_materials"]))


if __name__ == "__main__":
    main()
