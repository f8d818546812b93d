#!/usr/bin/python3
"""Times `vakhum animate` writing the node-animated .glb and the H-Anim VRML
(and the X3D) of a 1,000-frame trial (issue: simulations, Speed: "well under a
second"). The trial comes from bench/make_synthetic_pgd.py. Each output is
written --repeat times; the best wall-clock time of the whole command (PGD
read, Eq. 5 at every frame, the file) is reported. There is no peer to
compare with: the goal is an absolute one.

Usage: /usr/bin/python3 bench/animate_bench.py --vakhum build/vakhum [--frames 1000]
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def best_time(command, repeat):
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vakhum", required=True, help="the vakhum executable")
    parser.add_argument("--frames", type=int, default=1000, help="frames of the synthetic trial (default 1000)")
    parser.add_argument("--repeat", type=int, default=5, help="runs of each command (default 5)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        trial = os.path.join(scratch, "synthetic.pgd")
        subprocess.run([sys.executable, os.path.join(HERE, "make_synthetic_pgd.py"), "--frames", str(args.frames),
                        "-o", trial], check=True, stdout=subprocess.DEVNULL)
        print(f"trial: {args.frames} frames, 7 segments; best of {args.repeat} runs of the whole command")
        baseline = best_time([args.vakhum, "pgd", "info", trial], args.repeat)
        print(f"  {'pgd info (read only)':24s} {baseline * 1000:8.1f} ms")
        for extension in ("glb", "wrl", "x3d"):
            out = os.path.join(scratch, f"synthetic_seg.{extension}")
            seconds = best_time([args.vakhum, "--quiet", "animate", trial, "-o", out], args.repeat)
            size = os.path.getsize(out) / 1e6
            verdict = "ok" if seconds < 1.0 else "SLOW (goal: well under 1 s)"
            print(f"  animate -> .{extension:19s} {seconds * 1000:8.1f} ms  {size:6.2f} MB  {verdict}")


if __name__ == "__main__":
    main()
