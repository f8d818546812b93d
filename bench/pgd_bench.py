#!/usr/bin/env python3
"""Side-by-side benchmark of the PGD kinematics (bench/README.md).

1. writes a synthetic trial (make_synthetic_pgd.py, 100,000 frames);
2. times `vakhum pgd pose -o poses.csv`, `-o poses.npy` and `vakhum pgd
   simulate --landmarks all` against pgd_numpy.py (the same CSV, or np.save
   of the same array), best of N wall times each, end to end (process
   start, parse, Eq. 1-8, file written);
3. checks the two outputs agree: for a CSV the same rows, same text columns,
   max |difference| of every numeric column (expected <= 1e-6, the output
   rounding); for the .npy both read by np.load, the same fields and shape,
   max |difference| per segment (expected <= 1e-9: last bits of scipy vs vakhum); and whether the files
   are byte-identical;
4. runs the Google Benchmark kernels (vakhum_bench) on the same trial and
   prints the parse_pgd / std::from_chars throughput ratio.

    python3 bench/pgd_bench.py --vakhum build-bench/vakhum
"""
import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
POSE_TEXT = (2,)
SIM_TEXT = (2, 3)


def peer_env():
    """numpy is timed with the BLAS defaults: these two tuning variables unset."""
    env = dict(os.environ)
    env.pop("OPENBLAS_CORETYPE", None)
    env.pop("OPENBLAS_L2_SIZE", None)
    return env


def best_of(command, repeat, env=None):
    """-> (best wall s, best CPU s, all wall times). CPU = user + sys of the child,
    which stays meaningful when other jobs share the machine."""
    walls, cpus = [], []
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(command, check=True, env=env, stdout=subprocess.DEVNULL)
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return min(walls), min(cpus), walls


def compare_csv(a, b, text_columns):
    """-> (rows, {column: max abs diff}, text columns equal)."""
    with open(a) as f:
        header = f.readline().strip().split(",")
    with open(b) as f:
        if f.readline().strip().split(",") != header:
            raise SystemExit(f"{a} and {b}: different headers")
    numeric = tuple(i for i in range(len(header)) if i not in text_columns)
    x = np.loadtxt(a, delimiter=",", skiprows=1, usecols=numeric, ndmin=2)
    y = np.loadtxt(b, delimiter=",", skiprows=1, usecols=numeric, ndmin=2)
    if x.shape != y.shape:
        raise SystemExit(f"{a}: {x.shape[0]} rows, {b}: {y.shape[0]} rows")
    diffs = {header[c]: float(np.max(np.abs(x[:, j] - y[:, j]))) if x.size else 0.0 for j, c in enumerate(numeric)}
    del x, y
    sa = np.loadtxt(a, delimiter=",", skiprows=1, usecols=text_columns, dtype=str, ndmin=2)
    sb = np.loadtxt(b, delimiter=",", skiprows=1, usecols=text_columns, dtype=str, ndmin=2)
    return sa.shape[0], diffs, bool(np.array_equal(sa, sb))


def compare_npy(a, b):
    """Both read by np.load -> (frames, {segment: max abs diff}, same fields and shape)."""
    x, y = np.load(a), np.load(b)
    if x.dtype != y.dtype or x.shape != y.shape:
        return x.shape[0], {"all": float("inf")}, False
    return x.shape[0], {s: float(np.max(np.abs(x[s] - y[s]))) if x.size else 0.0 for s in x.dtype.names}, True


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        while True:
            x, y = fa.read(1 << 22), fb.read(1 << 22)
            if x != y:
                return False
            if not x:
                return True


def run_kernels(bench, trial, workdir, min_time, repetitions):
    """Runs vakhum_bench; -> {name: best repetition} (highest throughput, i.e. least CPU time)."""
    out = workdir / "kernels.json"
    env = dict(os.environ, VAKHUM_BENCH_PGD=str(trial), VAKHUM_BENCH_TMP=str(workdir))
    subprocess.run([str(bench), f"--benchmark_min_time={min_time}", f"--benchmark_repetitions={repetitions}",
                    "--benchmark_report_aggregates_only=false", "--benchmark_format=console",
                    f"--benchmark_out={out}", "--benchmark_out_format=json"], check=True, env=env)
    with open(out) as f:
        runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
    best = {}
    for b in runs:
        if b["name"] not in best or b["cpu_time"] < best[b["name"]]["cpu_time"]:
            best[b["name"]] = b
    return best


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vakhum", default="build-bench/vakhum", help="vakhum CLI (default build-bench/vakhum)")
    parser.add_argument("--bench", help="vakhum_bench binary (default: bench/vakhum_bench next to --vakhum)")
    parser.add_argument("--frames", type=int, default=100_000)
    parser.add_argument("--repeat", type=int, default=3, help="runs per command; the best is kept (default 3)")
    parser.add_argument("--python", default=sys.executable, help="python with numpy/scipy for the peer")
    parser.add_argument("--workdir", help="where the trial and CSVs go (default: a temporary directory)")
    parser.add_argument("--keep", action="store_true", help="keep the work directory")
    parser.add_argument("--no-kernels", action="store_true", help="skip the Google Benchmark kernels")
    parser.add_argument("--no-simulate", action="store_true", help="time pgd pose only (.csv and .npy)")
    parser.add_argument("--min-time", default="0.5", help="--benchmark_min_time of the kernels, s (default 0.5)")
    parser.add_argument("--repetitions", type=int, default=3, help="kernel repetitions, the best is kept (default 3)")
    args = parser.parse_args(argv)

    vakhum = Path(args.vakhum).resolve()
    bench = Path(args.bench).resolve() if args.bench else vakhum.parent / "bench" / "vakhum_bench"
    if not vakhum.exists():
        raise SystemExit(f"{vakhum}: no such file (build with -DVAKHUM_BUILD_BENCH=ON, see bench/README.md)")
    workdir = Path(args.workdir) if args.workdir else Path(tempfile.mkdtemp(prefix="vakhum-bench-"))
    workdir.mkdir(parents=True, exist_ok=True)
    try:
        trial = workdir / f"synthetic_{args.frames}.pgd"
        start = time.perf_counter()
        subprocess.run([args.python, str(HERE / "make_synthetic_pgd.py"), "--frames", str(args.frames),
                        "-o", str(trial)], check=True)
        size = trial.stat().st_size
        print(f"trial: {trial} ({args.frames} frames x 7 segments, {size / 1e6:.1f} MB, "
              f"written in {time.perf_counter() - start:.2f} s)")

        peer = [args.python, str(HERE / "pgd_numpy.py")]
        cases = [  # name, vakhum arguments, peer arguments, output extension, text columns of the CSV
            ("pose", ["pgd", "pose", str(trial)], ["pose", str(trial)], ".csv", POSE_TEXT),
            ("pose .npy", ["pgd", "pose", str(trial)], ["pose", str(trial)], ".npy", None),
            ("simulate", ["pgd", "simulate", str(trial), "--landmarks", "all"],
             ["simulate", str(trial), "--landmarks", "all"], ".csv", SIM_TEXT),
        ]
        if args.no_simulate:
            cases = [case for case in cases if case[0] != "simulate"]
        results = []
        for name, vk_args, np_args, extension, text_columns in cases:
            stem = name.replace(" .", "_")
            out_vk, out_np = workdir / f"{stem}_vakhum{extension}", workdir / f"{stem}_numpy{extension}"
            t_vk, c_vk, all_vk = best_of([str(vakhum), "--quiet", *vk_args, "-o", str(out_vk)], args.repeat)
            t_np, c_np, all_np = best_of([*peer, *np_args, "-o", str(out_np)], args.repeat, env=peer_env())
            if extension == ".npy":
                rows, diffs, text_equal = compare_npy(out_vk, out_np)
            else:
                rows, diffs, text_equal = compare_csv(out_vk, out_np, text_columns)
            identical = same_bytes(out_vk, out_np)
            results.append((name, t_vk, t_np, c_vk, c_np, rows, out_vk.stat().st_size, diffs, text_equal, identical))
            print(f"{name}: vakhum {', '.join(f'{t:.3f}' for t in all_vk)} s; "
                  f"numpy {', '.join(f'{t:.3f}' for t in all_np)} s")
            for path in (out_vk, out_np):
                path.unlink()

        print()
        load = os.getloadavg()[0]
        print(f"End to end, best of {args.repeat} ({args.frames} frames, {size / 1e6:.1f} MB PGD in; "
              f"load average {load:.1f} on {os.cpu_count()} CPUs)")
        print(f"{'command':<28} {'rows':>8} {'MB out':>7} | {'wall: vakhum':>12} {'numpy':>7} {'speed-up':>8} "
              f"| {'CPU: vakhum':>11} {'numpy':>7} {'speed-up':>8} | goal 20x (wall)")
        ok = True
        for name, t_vk, t_np, c_vk, c_np, rows, csv_size, diffs, text_equal, identical in results:
            ratio = t_np / t_vk
            label = {"simulate": "pgd simulate --landmarks all", "pose .npy": "pgd pose -o .npy (np.save)"}
            print(f"{label.get(name, 'pgd ' + name):<28} {rows:>8} "
                  f"{csv_size / 1e6:>7.1f} | {t_vk:>11.3f}s {t_np:>6.3f}s {ratio:>7.1f}x "
                  f"| {c_vk:>10.3f}s {c_np:>6.3f}s {c_np / c_vk:>7.1f}x | {'met' if ratio >= 20 else 'MISSED'}")
        times = {r[0]: r[1] for r in results}
        print(f"pgd pose -o .npy takes {times['pose .npy'] / times['pose']:.2f} of the time of -o .csv "
              f"({times['pose'] / times['pose .npy']:.1f}x faster)")
        print()
        print("Agreement (max |vakhum - numpy| per numeric column, or per segment of the .npy; "
              "text columns compared exactly)")
        for name, _, _, _, _, rows, _, diffs, text_equal, identical in results:
            worst = max(diffs.values())
            good = worst <= (1e-9 if name.endswith(".npy") else 1e-6) and text_equal
            ok = ok and good
            print(f"  {name}: " + " ".join(f"{c}={d:.1e}" for c, d in diffs.items()))
            what = "fields and shape" if name.endswith(".npy") else "text columns"
            print(f"  {name}: max {worst:.1e}, {what} {'equal' if text_equal else 'DIFFER'}, "
                  f"files {'byte-identical' if identical else 'not byte-identical'} -> {'OK' if good else 'FAIL'}")

        if not args.no_kernels:
            if not bench.exists():
                raise SystemExit(f"{bench}: no such file (target vakhum_bench)")
            print()
            k = run_kernels(bench, trial, workdir, args.min_time, args.repetitions)
            parse = k["parse_pgd"]["bytes_per_second"]
            floor = k["from_chars_baseline"]["bytes_per_second"]
            print()
            print(f"Kernels (best of {args.repetitions} repetitions, CPU time; Google Benchmark's MB/s are 2^20 B/s)")
            for name in ("parse_pgd", "from_chars_baseline"):
                print(f"  {name:<28} {k[name]['bytes_per_second'] / 2**20:8.1f} MB/s  ({k[name]['cpu_time']:.1f} ms)")
            print(f"  parse ratio parse_pgd / from_chars = {100 * parse / floor:.0f}%  "
                  f"(goal >= 40%: {'met' if parse / floor >= 0.4 else 'MISSED'})")
            seg = k["segment_motions"]
            print(f"  {'segment_motions':<28} {1e9 / seg['items_per_second']:8.1f} ns/frame  "
                  f"({seg['cpu_time']:.2f} ms for {int(seg['frames'])} frames, Eq. 5)")
            print(f"  {'rotation_matrix_from_vector':<28} {k['rotation_matrix_from_vector']['cpu_time']:8.1f} ns")
            for name in ("write_pose_table_csv", "write_landmark_trajectories_csv"):
                print(f"  {name:<32} {k[name]['cpu_time']:6.0f} ms  ({k[name]['bytes_per_second'] / 2**20:.0f} MB/s of CSV)")
            for d in (6, 9):
                a = k[f"append_fixed/{d}"]
                print(f"  append_fixed/{d:<15} {1e9 / a['items_per_second']:8.1f} ns/number")
        return 0 if ok else 1
    finally:
        if args.keep or args.workdir:
            print(f"(files kept in {workdir})")
        else:
            shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
