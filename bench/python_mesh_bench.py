#!/usr/bin/env python3
"""Side-by-side benchmark of vakhum.read_mesh (issue 12, speed; docs/python.md).

For the VAKHUM S6 femur (../shared/reference/bones/vakhum_s6/femur_r.stl, or
the synthetic subject's femur full with --tree when it is absent) and a
synthetic closed torus of 2,000,000 facets (bench/stl_bench.py), binary STL:
  * library: read_mesh, the call the binding makes, timed in-process by
    bench/stl_read_bench read_mesh (a fresh process each run);
  * python:  vakhum.read_mesh(path) and its .vertices/.faces views, timed
    around the call in a fresh Python process each run (the imports not
    timed: numpy is imported first, as pybind11 would at the first array,
    a cost of about 0.3 s once a session and not of the read);
  * meshio:  meshio.read(path), timed the same way.
Best of --repeat runs each. Goals (not tests): Python costs <= 5 % over the
library call; vakhum.read_mesh >= 5x meshio.read.

    /usr/bin/python3 bench/python_mesh_bench.py --bench build/bench/stl_read_bench \\
        --pythonpath build/python [--tree build/tests/browser/subject901]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

from stl_bench import torus

HERE = Path(__file__).resolve().parent
FEMUR = HERE.parent.parent / "shared/reference/bones/vakhum_s6/femur_r.stl"
PY = "/usr/bin/python3"

VAKHUM_READ = """
import sys, time, numpy, vakhum  # numpy first: pybind11 imports it at the first array, once a session
t = time.perf_counter(); m = vakhum.read_mesh(sys.argv[1]); v, f = m.vertices, m.faces
print(time.perf_counter() - t, len(v), len(f))
"""
MESHIO_READ = """
import sys, time, meshio
t = time.perf_counter(); m = meshio.read(sys.argv[1], file_format='stl'); t = time.perf_counter() - t
print(t, len(m.points), sum(len(c.data) for c in m.cells))
"""


def run_py(script, path, env):
    out = subprocess.run([PY, "-c", script, str(path)], check=True, capture_output=True, text=True, env=env).stdout
    seconds, points, cells = out.split()
    return float(seconds), int(points), int(cells)


def library(bench, path):
    out = json.loads(subprocess.run([bench, "read_mesh", str(path)], check=True, capture_output=True,
                                    text=True).stdout)
    return out["seconds"], out["vertices"], out["triangles"]


def best(fn, repeat):
    return min((fn() for _ in range(repeat)), key=lambda r: r[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", required=True, help="path of the stl_read_bench executable")
    parser.add_argument("--pythonpath", required=True, help="the folder holding the vakhum package (build/python)")
    parser.add_argument("--tree", help="the synthetic subject (vakhum demo --subject), when the S6 femur is absent")
    parser.add_argument("--facets", type=int, default=2_000_000, help="facets of the synthetic torus")
    parser.add_argument("--repeat", type=int, default=11)
    args = parser.parse_args()
    env = dict(os.environ, PYTHONPATH=str(Path(args.pythonpath).resolve()))
    with tempfile.TemporaryDirectory(prefix="python_mesh_bench_") as tmp:
        tmp = Path(tmp)
        inputs = []
        if FEMUR.exists():
            inputs.append(("S6 femur", FEMUR))
        elif args.tree:
            path = tmp / "femur_r.stl"
            with zipfile.ZipFile(Path(args.tree) / "DATA/vakhum_stl/subj901_femur_r_full.zip") as z:
                path.write_bytes(z.read("femur_r.stl"))
            inputs.append(("synthetic femur", path))
        else:
            print(f"{FEMUR} absent and no --tree: femur row left out", file=sys.stderr)
        synthetic = tmp / "torus.stl"
        synthetic.write_bytes(torus(args.facets))
        inputs.append((f"torus {args.facets // 1000}k", synthetic))
        print(f"{'input':16} {'facets':>9} {'library ms':>11} {'python ms':>10} {'meshio ms':>10}"
              f" {'python/library':>15} {'meshio/python':>14}")
        for label, path in inputs:
            t_lib, vertices, facets = best(lambda: library(args.bench, path), args.repeat)
            t_py, py_vertices, py_facets = best(lambda: run_py(VAKHUM_READ, path, env), args.repeat)
            t_meshio = best(lambda: run_py(MESHIO_READ, path, env), max(1, args.repeat // 2))[0]
            assert (py_vertices, py_facets) == (vertices, facets), "the binding read another mesh"
            print(f"{label:16} {facets:9d} {1000 * t_lib:11.1f} {1000 * t_py:10.1f} {1000 * t_meshio:10.1f}"
                  f" {t_py / t_lib:14.3f}x {t_meshio / t_py:13.1f}x")
    print("goals: python/library <= 1.05 (Python costs <= 5 % over the library call); meshio/python >= 5")


if __name__ == "__main__":
    main()
