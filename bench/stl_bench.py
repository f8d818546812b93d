#!/usr/bin/env python3
"""Side-by-side benchmark of STL reading and writing (docs/surface-formats.md).

For the VAKHUM femur (../shared/reference/bones/vakhum_s6/femur_r.stl) and a
synthetic closed torus of 2,000,000 facets, in binary and ASCII:
  * read:  vakhum (bench/stl_read_bench, timed in-process) vs VTK
           vtkSTLReader (python3-vtk9, in-process, merging on as by default)
           vs meshio (in-process) vs `cat FILE > /dev/null` (whole process);
  * write: vakhum write_stl vs vtkSTLWriter vs meshio.write;
  * peak RSS of our read (VmHWM, whole process) vs the in-memory
    mesh (24 B a vertex + 12 B a triangle);
  * with --vakhum: the whole process `vakhum mesh info --quick FILE` (read,
    weld, counts, box, area, volume) vs `cat FILE > /dev/null`, interleaved,
    and its peak RSS by /usr/bin/time -v.
Best of --repeat runs each. Goals (issue 14, not tests): ASCII read >= 3x
VTK, binary `mesh info --quick` within 3x of cat, peak memory <= 2.5x the
mesh.

    /usr/bin/python3 bench/stl_bench.py --bench build/bench/stl_read_bench --vakhum build/vakhum
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
FEMUR = HERE.parent.parent / "shared/reference/bones/vakhum_s6/femur_r.stl"
PY = "/usr/bin/python3"

VTK_READ = """
import sys, time, vtk
r = vtk.vtkSTLReader(); r.SetFileName(sys.argv[1])
t = time.perf_counter(); r.Update(); t = time.perf_counter() - t
o = r.GetOutput(); print(t, o.GetNumberOfPoints(), o.GetNumberOfCells())
"""
VTK_WRITE = """
import sys, time, vtk
r = vtk.vtkSTLReader(); r.SetFileName(sys.argv[1]); r.Update()
w = vtk.vtkSTLWriter(); w.SetInputData(r.GetOutput()); w.SetFileName(sys.argv[2])
w.SetFileTypeToASCII() if sys.argv[3] == 'ascii' else w.SetFileTypeToBinary()
t = time.perf_counter(); w.Write(); print(time.perf_counter() - t)
"""
MESHIO_READ = """
import sys, time, meshio
t = time.perf_counter(); m = meshio.read(sys.argv[1], file_format='stl'); t = time.perf_counter() - t
print(t, len(m.points), sum(len(c.data) for c in m.cells))
"""
MESHIO_WRITE = """
import sys, time, meshio
m = meshio.read(sys.argv[1], file_format='stl')
t = time.perf_counter(); meshio.write(sys.argv[2], m, file_format='stl', binary=sys.argv[3] != 'ascii')
print(time.perf_counter() - t)
"""


def torus(facets):
    """A closed torus of `facets` triangles (n x n quads), binary STL bytes."""
    n = int(round((facets / 2) ** 0.5))
    u = np.linspace(0, 2 * np.pi, n, endpoint=False)
    uu, vv = np.meshgrid(u, u, indexing="ij")
    R, r = 60.0, 17.0
    p = np.stack([(R + r * np.cos(vv)) * np.cos(uu), (R + r * np.cos(vv)) * np.sin(uu), r * np.sin(vv)], -1)
    p = p.astype(np.float32).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a, b = i * n + j, ((i + 1) % n) * n + j
    c, d = ((i + 1) % n) * n + (j + 1) % n, i * n + (j + 1) % n
    tri = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    rec = np.zeros(len(tri), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    rec["v"] = p[tri]
    e1, e2 = rec["v"][:, 1] - rec["v"][:, 0], rec["v"][:, 2] - rec["v"][:, 0]
    nrm = np.cross(e1, e2)
    rec["n"] = nrm / np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-30)
    header = b"synthetic torus for bench/stl_bench.py".ljust(80, b" ")
    return header + np.uint32(len(tri)).tobytes() + rec.tobytes()


def best(fn, repeat):
    runs = [fn() for _ in range(repeat)]
    return min(runs, key=lambda r: r[0])


def run_py(script, *args):
    out = subprocess.run([PY, "-c", script, *map(str, args)], check=True, capture_output=True, text=True).stdout.split()
    return [float(out[0])] + [int(x) for x in out[1:]]


def ours(bench, *args):
    out = json.loads(subprocess.run([bench, *map(str, args)], check=True, capture_output=True, text=True).stdout)
    return [out["seconds"], out]


def cat(path):
    start = time.perf_counter()
    subprocess.run(f"cat '{path}' > /dev/null", shell=True, check=True)
    return [time.perf_counter() - start]


def quick_info(vakhum, path):
    """`vakhum mesh info --quick`, the whole process: [seconds, peak RSS bytes]."""
    start = time.perf_counter()
    done = subprocess.run(["/usr/bin/time", "-v", vakhum, "mesh", "info", "--quick", str(path)],
                          check=True, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    rss = next(int(line.split(":")[1]) for line in done.stderr.splitlines() if "Maximum resident" in line)
    return [seconds, rss * 1024]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", required=True, help="path of the stl_read_bench executable")
    parser.add_argument("--vakhum", help="path of the vakhum executable: times `mesh info --quick` against cat")
    parser.add_argument("--facets", type=int, default=2_000_000, help="facets of the synthetic torus")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--no-meshio-ascii", action="store_true", help="skip meshio on the big ASCII file (slow)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="stl_bench_") as tmp:
        tmp = Path(tmp)
        inputs = []
        if FEMUR.exists():
            inputs.append(("femur", FEMUR))
        else:
            print(f"{FEMUR} absent: femur rows left out", file=sys.stderr)
        synthetic = tmp / "torus.stl"
        synthetic.write_bytes(torus(args.facets))
        inputs.append((f"torus {args.facets // 1000}k", synthetic))
        rows = []
        quick_rows = []
        for label, binary in inputs:
            ascii_path = tmp / (binary.stem + "_ascii.stl")
            ours(args.bench, "write", binary, ascii_path, "ascii")  # the ASCII input, written by us
            for encoding, path in (("binary", binary), ("ascii", ascii_path)):
                size = path.stat().st_size
                t_cat = best(lambda: cat(path), args.repeat)[0]
                t_us, info = best(lambda: ours(args.bench, "read", path), args.repeat)
                t_vtk, vtk_points, vtk_cells = best(lambda: run_py(VTK_READ, path), args.repeat)
                skip_meshio = encoding == "ascii" and args.no_meshio_ascii
                t_meshio = None if skip_meshio else best(lambda: run_py(MESHIO_READ, path), 1)[0]
                if (vtk_points, vtk_cells) != (info["vertices"], info["triangles"]):
                    print(f"{label} {encoding}: VTK reads {vtk_points}/{vtk_cells}, we {info['vertices']}/{info['triangles']}")
                out = tmp / "out.stl"
                w_us = best(lambda: ours(args.bench, "write", binary, out, encoding), args.repeat)[0]
                w_vtk = best(lambda: run_py(VTK_WRITE, binary, out, encoding), args.repeat)[0]
                w_meshio = None if skip_meshio else best(lambda: run_py(MESHIO_WRITE, binary, out, encoding), 1)[0]
                rows.append((label, encoding, size, info, t_cat, t_us, t_vtk, t_meshio, w_us, w_vtk, w_meshio))
                if args.vakhum:
                    runs = [(cat(path)[0], *quick_info(args.vakhum, path)) for _ in range(args.repeat)]  # interleaved
                    quick_rows.append((label, encoding, min(r[0] for r in runs), min(r[1] for r in runs),
                                       min(r[2] for r in runs), info["mesh_bytes"]))

    def ms(t):
        return "-" if t is None else f"{1000 * t:9.1f}"

    def ratio(a, b):
        return "-" if a is None or b is None else f"{a / b:6.2f}x"

    print(f"\nread (ms, best of {args.repeat}; meshio best of 1)")
    print(f"{'file':<14}{'enc':<7}{'MB':>7}{'cat':>10}{'vakhum':>10}{'VTK':>10}{'meshio':>10}"
          f"{'VTK/us':>9}{'meshio/us':>10}{'us/cat':>8}{'peakRSS/mesh':>14}")
    for label, enc, size, info, t_cat, t_us, t_vtk, t_meshio, *_ in rows:
        print(f"{label:<14}{enc:<7}{size / 1e6:7.1f}{ms(t_cat):>10}{ms(t_us):>10}{ms(t_vtk):>10}{ms(t_meshio):>10}"
              f"{ratio(t_vtk, t_us):>9}{ratio(t_meshio, t_us):>10}{ratio(t_us, t_cat):>8}"
              f"{info['peak_rss_bytes'] / info['mesh_bytes']:13.2f}x")
    print("\nwrite (ms)")
    print(f"{'file':<14}{'enc':<7}{'vakhum':>10}{'VTK':>10}{'meshio':>10}{'VTK/us':>9}{'meshio/us':>10}")
    for label, enc, _, _, _, _, _, _, w_us, w_vtk, w_meshio in rows:
        print(f"{label:<14}{enc:<7}{ms(w_us):>10}{ms(w_vtk):>10}{ms(w_meshio):>10}{ratio(w_vtk, w_us):>9}"
              f"{ratio(w_meshio, w_us):>10}")
    if quick_rows:
        print(f"\n`vakhum mesh info --quick`, whole process (ms, best of {args.repeat}, interleaved with cat)")
        print(f"{'file':<14}{'enc':<7}{'cat':>10}{'--quick':>10}{'quick/cat':>10}{'peakRSS/mesh':>14}")
        for label, enc, t_cat, t_quick, rss, mesh_bytes in quick_rows:
            print(f"{label:<14}{enc:<7}{ms(t_cat):>10}{ms(t_quick):>10}{ratio(t_quick, t_cat):>10}"
                  f"{rss / mesh_bytes:13.2f}x")
    print(f"\nload average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores at the end")
    print("\nmesh: 24 B a vertex + 12 B a triangle; peak RSS: VmHWM of the whole reading process (/proc/self/status)")


if __name__ == "__main__":
    main()
