#!/usr/bin/env python3
"""Side-by-side benchmark of the decimation (issue "Bone surface models", §3).

On the real femur (168,162 facets) to the Table 2 medium and small counts
(85,000 and 3,000 facets), in one run:

  vakhum     `vakhum mesh decimate IN -o OUT --facets N --json`: the
             decimation time it reports (no file I/O), and the whole
             command's wall time;
  vtk        vtkQuadricDecimation (python3-vtk9), TargetReduction set to
             reach the same count, VolumePreservation off and on; the time
             of Update() alone, and with the STL read and write;
  meshopt    meshopt_simplify (libmeshoptimizer 0.18) through
             bench/meshopt_decimate: weld, simplify, its own time.

Each output is measured against the original with `vakhum mesh distance`
(symmetric Hausdorff and RMS, area-sampled, Metro style). Times are the
best of --repeat runs; CPU time is shown too, since the machine may be
shared. Ratios are against vtk with VolumePreservation off.

    /usr/bin/python3 bench/decimate_bench.py --vakhum build-bench/vakhum \\
        --meshopt build-bench/bench/meshopt_decimate
"""
import argparse
import json
import resource
import subprocess
import tempfile
import time
from pathlib import Path

import vtk

HERE = Path(__file__).resolve().parent
FEMUR = HERE.parent.parent / "shared/reference/bones/vakhum_s6/femur_r.stl"


def child_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_json(command):
    """-> (parsed JSON of stdout, wall seconds, CPU seconds of the child)."""
    cpu = child_cpu()
    start = time.perf_counter()
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    wall = time.perf_counter() - start
    return json.loads(done.stdout), wall, child_cpu() - cpu


def best(runs):
    """The run of least algorithm time among (result, algorithm s, wall s, cpu s)."""
    return min(runs, key=lambda run: run[1])


def vakhum_run(args, source, target, out):
    def once():
        result, wall, cpu = run_json([args.vakhum, "mesh", "decimate", str(source), "-o", str(out),
                                      "--facets", str(target), "--json", "--quiet"])
        return result["facets"], result["seconds"], wall, cpu
    return best([once() for _ in range(args.repeat)])


def meshopt_run(args, source, target, out):
    def once():
        result, wall, cpu = run_json([args.meshopt, str(source), str(out), str(target), str(args.meshopt_error)])
        return result["facets"], result["seconds"], wall, cpu
    return best([once() for _ in range(args.repeat)])


def vtk_run(args, source, target, preserve_volume, out):
    def once():
        cpu = time.process_time()
        start = time.perf_counter()
        reader = vtk.vtkSTLReader()
        reader.SetFileName(str(source))
        reader.Update()
        mesh = reader.GetOutput()
        decimation = vtk.vtkQuadricDecimation()
        decimation.SetInputData(mesh)
        decimation.SetTargetReduction(1.0 - target / mesh.GetNumberOfPolys())
        decimation.SetVolumePreservation(preserve_volume)
        update_start = time.perf_counter()
        decimation.Update()
        update = time.perf_counter() - update_start
        writer = vtk.vtkSTLWriter()
        writer.SetFileName(str(out))
        writer.SetFileTypeToBinary()
        writer.SetInputData(decimation.GetOutput())
        writer.Write()
        return (decimation.GetOutput().GetNumberOfPolys(), update, time.perf_counter() - start,
                time.process_time() - cpu)
    return best([once() for _ in range(args.repeat)])


def distance(args, source, out):
    result, _, _ = run_json([args.vakhum, "mesh", "distance", str(source), str(out), "--json", "--quiet",
                             "--samples", str(args.samples)])
    return result["hausdorff_mm"], result["rms_mm"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--vakhum", required=True, help="the vakhum executable")
    parser.add_argument("--meshopt", required=True, help="bench/meshopt_decimate executable")
    parser.add_argument("--input", default=str(FEMUR), help="STL to decimate (default: the VAKHUM S6 femur)")
    parser.add_argument("--targets", default="85000,3000", help="facet counts (default: Table 2 femur medium, small)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each, the best is kept")
    parser.add_argument("--samples", type=int, default=1000000, help="area samples of `vakhum mesh distance`")
    parser.add_argument("--meshopt-error", type=float, default=1.0,
                        help="meshopt_simplify target_error, relative to the extent (default 1: no limit)")
    parser.add_argument("--workdir", help="keep the outputs here (default: a temporary directory)")
    args = parser.parse_args()

    source = Path(args.input)
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(args.workdir or scratch)
        work.mkdir(parents=True, exist_ok=True)
        rows = []
        for target in (int(t) for t in args.targets.split(",")):
            peers = [
                ("vakhum", lambda out: vakhum_run(args, source, target, out)),
                ("vtk", lambda out: vtk_run(args, source, target, 0, out)),
                ("vtk VolumePreservation", lambda out: vtk_run(args, source, target, 1, out)),
                ("meshopt_simplify", lambda out: meshopt_run(args, source, target, out)),
            ]
            results = {}
            for name, function in peers:
                out = work / f"{name.replace(' ', '_')}_{target}.stl"
                facets, seconds, wall, cpu = function(out)
                hausdorff, rms = distance(args, source, out)
                results[name] = (facets, seconds, wall, cpu, hausdorff, rms)
            rows.append((target, results))

    print(f"{source.name}: decimation, best of {args.repeat}; distances to the original by `vakhum mesh distance` "
          f"({args.samples} samples per surface)")
    print("  time: the decimation alone (vakhum's --json seconds, vtk Update(), meshopt weld + simplify);\n"
          "  wall: the whole run with STL read and write; cpu: its CPU time. Ratios: / vtk (VolumePreservation off).")
    header = (f"{'target':>7} {'program':<24} {'facets':>7} {'time s':>8} {'wall s':>8} {'cpu s':>7} "
              f"{'Hausdorff mm':>12} {'RMS mm':>9} {'time/vtk':>8} {'Hd/vtk':>7} {'RMS/vtk':>8}")
    print(header)
    for target, results in rows:
        vtk_facets, vtk_seconds, _, _, vtk_hausdorff, vtk_rms = results["vtk"]
        for name, (facets, seconds, wall, cpu, hausdorff, rms) in results.items():
            print(f"{target:>7} {name:<24} {facets:>7} {seconds:>8.3f} {wall:>8.3f} {cpu:>7.3f} {hausdorff:>12.4f} "
                  f"{rms:>9.5f} {seconds / vtk_seconds:>8.2f} {hausdorff / vtk_hausdorff:>7.2f} "
                  f"{rms / vtk_rms:>8.2f}")


if __name__ == "__main__":
    main()
