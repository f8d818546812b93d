#!/usr/bin/env python3
"""The Python module's speed (issue 12), side by side in one run:

  poses from PGD: vakhum.read_pgd(path) + Trial.poses(code) of every segment
    (a) against the same library calls in C++ (bench/poses_driver): the
        cost of going through Python; goal <= 5 %;
    (b) against numpy/scipy doing the same work (bench/pgd_numpy.py's parse
        and Eq. 5: np.fromstring, Rotation.from_rotvec, batched matmul);
        goal >= 20x;
  on the example trial (174 frames) and on a 100,000-frame synthetic trial
  (bench/make_synthetic_pgd.py). Best of --repeat runs each, in-process for
  Python and numpy, the driver's own best for C++.

    /usr/bin/python3 bench/python_bench.py --build build-bench
"""
import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))


def best_of(repeat, call):
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        call()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build-bench", help="build folder with python/ and bench/poses_driver")
    parser.add_argument("--frames", type=int, default=100000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    build = Path(args.build).resolve()
    sys.path.insert(0, str(build / "python"))
    import vakhum  # noqa: E402
    import pgd_numpy  # noqa: E402

    def python_poses(path):
        trial = vakhum.read_pgd(path)
        return [trial.poses(s) for s in trial.segments]

    def numpy_poses(path):
        _, urp, dof = pgd_numpy.parse_pgd(path)
        return [pgd_numpy.motions(urp[s], dof[s][0]) for s in pgd_numpy.ordered_segments(urp, dof) if s in dof]

    with tempfile.TemporaryDirectory() as work:
        big = Path(work) / "trial.pgd"
        subprocess.run([sys.executable, HERE / "make_synthetic_pgd.py", "--frames", str(args.frames), "-o", big],
                       check=True, cwd=HERE, stdout=subprocess.DEVNULL)
        trials = {"example trial (174 frames)": HERE.parent / "data" / "example" / "vakhum_example-walking.pgd",
                  f"synthetic trial ({args.frames} frames)": big}
        print("poses from PGD: read_pgd + Eq. 5 of the 7 segments, best of", args.repeat)
        print(f"{'trial':36} {'C++ lib':>10} {'Python':>10} {'numpy':>10} {'overhead':>9} {'vs numpy':>9}")
        for name, path in trials.items():
            repeat = args.repeat * (200 if "example" in name else 1)
            driver = subprocess.run([build / "bench" / "poses_driver", path, str(repeat)], check=True,
                                    capture_output=True, text=True)
            library = json.loads(driver.stdout)["seconds"]
            python = best_of(repeat, lambda: python_poses(path))
            peer = best_of(max(1, repeat // 5) if "example" in name else args.repeat, lambda: numpy_poses(path))
            print(f"{name:36} {library * 1e3:8.2f}ms {python * 1e3:8.2f}ms {peer * 1e3:8.2f}ms "
                  f"{(python / library - 1) * 100:8.1f}% {peer / python:8.1f}x")
        print("goals: overhead <= 5 %, vs numpy >= 20x")


if __name__ == "__main__":
    main()
