#!/usr/bin/python3
"""Bake benchmark (issue 5 §6): ours (bench/bake_driver) against a numpy peer
(bench/bake_numpy.py) in one run, same input, same output layout.

Skeleton (>= 600,000 vertices): the VAKHUM S6 bones (femur_r, tibia_r,
patella_r, talus_r; 178,649 vertices) at full resolution plus mirrored left
copies (x -> -x in the CT frame, triangles flipped), and the TLEM2 bones
(femur_r, talus_r, pelvis) refined once by midpoint subdivision (each
triangle into 4), with mirrored left femur and talus: 675,366 vertices,
1,350,692 triangles in 13 bones. Meshes are read with meshio (points merged)
and written as binary PLY so that both programs see the same vertex order.
Eq. 9 uses Table 3 subject006 (the S6 subject) for every bone: pelvis row
for the pelvis, thigh/patella rows for femur/patella, shank/foot rows for
tibia/talus. Trial: bench/make_synthetic_pgd.py --frames 1000 (100 Hz).

Both write float32 LE (8.1 MB a frame, 8.1 GB for 1,000 frames) into --dir,
one after the other; 21 frames of each output are kept and compared value by
value, and the output deleted before the next run (two would not fit in
/dev/shm). Times and peak RSS of each process come from /usr/bin/time.
With --disk, `dd if=/dev/zero bs=1M conv=fdatasync` of the same size runs
after each bake, and the bake is timed with an fdatasync at the end (the
same work dd's conv=fdatasync does). Needs ../shared/reference.

    bench/bake_bench.py --driver build/bench/bake_driver --dir /dev/shm            # in memory
    bench/bake_bench.py --driver build/bench/bake_driver --dir /var/tmp --disk     # on disk
Goals (issue 14): in memory >= 5x numpy; on disk >= 80 % of dd's rate; peak
RSS <= the static meshes + 4 frames.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import meshio
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "..", "..", "shared", "reference", "bones")

# Table 3, subject006: theta_CT (deg), d_CT (mm).
PELVIS = (69.2822, -69.2822, 69.2822, 184.717, -1483.0, -220.116)
RIGHT_SHANK = (-137.9453, 139.2437, -135.8641, 195.047, -1994.72, -257.861)
LEFT_SHANK = (70.7688, -70.5744, 68.8756, 197.323, -1993.07, -264.074)

# (output name, source file, mirrored, subdivided, PGD segment, Table 3 row)
BONES = [
    ("femur_r", "vakhum_s6/femur_r.stl", False, False, "RTH", PELVIS),
    ("patella_r", "vakhum_s6/patella_r.stl", False, False, "RTH", PELVIS),
    ("tibia_r", "vakhum_s6/tibia_r.stl", False, False, "RSH", RIGHT_SHANK),
    ("talus_r", "vakhum_s6/talus_r.stl", False, False, "RFO", RIGHT_SHANK),
    ("femur_l", "vakhum_s6/femur_r.stl", True, False, "LTH", PELVIS),
    ("patella_l", "vakhum_s6/patella_r.stl", True, False, "LTH", PELVIS),
    ("tibia_l", "vakhum_s6/tibia_r.stl", True, False, "LSH", LEFT_SHANK),
    ("talus_l", "vakhum_s6/talus_r.stl", True, False, "LFO", LEFT_SHANK),
    ("tlem2_pelvis", "tlem2/pelvis.stl", False, True, "IPE", PELVIS),
    ("tlem2_femur_r", "tlem2/femur_r.stl", False, True, "RTH", PELVIS),
    ("tlem2_talus_r", "tlem2/talus_r.stl", False, True, "RFO", RIGHT_SHANK),
    ("tlem2_femur_l", "tlem2/femur_r.stl", True, True, "LTH", PELVIS),
    ("tlem2_talus_l", "tlem2/talus_r.stl", True, True, "LFO", LEFT_SHANK),
]


def subdivide(points, faces):
    """Midpoint subdivision: a new vertex on every edge, 4 triangles for 1."""
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    mid = len(points) + inverse.reshape(3, -1)  # per face: edge 01, 12, 20
    points = np.concatenate([points, 0.5 * (points[unique[:, 0]] + points[unique[:, 1]])])
    a, b, c = faces[:, 0], faces[:, 1], faces[:, 2]
    m01, m12, m20 = mid
    faces = np.concatenate([np.stack(t, axis=1) for t in ((a, m01, m20), (m01, b, m12), (m20, m12, c), (m01, m12, m20))])
    return points, faces


def write_ply(path, points, faces):
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
              "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
              % (len(points), len(faces)))
    rows = np.empty(len(faces), np.dtype([("n", "u1"), ("v", "<i4", 3)]))
    rows["n"] = 3
    rows["v"] = faces
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(points.astype("<f4").tobytes())
        f.write(rows.tobytes())


def prepare(work):
    arguments, vertices, triangles = [], 0, 0
    for name, source, mirrored, refined, segment, row in BONES:
        mesh = meshio.read(os.path.join(REFERENCE, source))
        points = mesh.points.astype(np.float64)
        faces = mesh.cells_dict["triangle"].astype(np.int64)
        if refined:
            points, faces = subdivide(points, faces)
        if mirrored:
            points[:, 0] = -points[:, 0]
            faces = faces[:, ::-1]
        path = os.path.join(work, name + ".ply")
        write_ply(path, points, faces)
        arguments += [path, segment] + ["%r" % v for v in row]
        vertices += len(points)
        triangles += len(faces)
    return arguments, vertices, triangles


def timed(command):
    """Wall time, user and system time, peak RSS and stdout of one process,
    by /usr/bin/time (wait4() here would report this script's own peak,
    which a forked child inherits through exec)."""
    start = time.perf_counter()
    process = subprocess.run(["/usr/bin/time", "-f", "TIME %U %S %M"] + command, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    seconds = time.perf_counter() - start
    if process.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(command[:3]), process.stderr))
    fields = [line for line in process.stderr.splitlines() if line.startswith("TIME ")][-1].split()
    return {"wall": seconds, "user": float(fields[1]), "sys": float(fields[2]), "rss": int(fields[3]) * 1024,
            "out": process.stdout}


def dd(path, megabytes):
    """Seconds for `dd if=/dev/zero of=path bs=1M count=megabytes conv=fdatasync`."""
    start = time.perf_counter()
    subprocess.run(["dd", "if=/dev/zero", "of=" + path, "bs=1M", "count=%d" % megabytes, "conv=fdatasync"],
                   check=True, capture_output=True)
    seconds = time.perf_counter() - start
    os.remove(path)
    return seconds


def read_frames(path, frames):
    """The header line, the triangle bytes and the positions of the given frames."""
    with open(path, "rb") as f:
        header_line = f.readline()
        header = json.loads(header_line)
        triangles = f.read(12 * sum(bone["triangles"] for bone in header["bones"]))
        start = f.tell()
        dtype = np.dtype("<f4" if header["dtype"] == "float32le" else "<f8")
        frame = 3 * sum(bone["vertices"] for bone in header["bones"])
        picked = {}
        for n in frames:
            f.seek(start + n * frame * dtype.itemsize)
            picked[n] = np.frombuffer(f.read(frame * dtype.itemsize), dtype).astype(np.float64)
    return header_line, triangles, picked


def compare(ours, peer):
    header_a, triangles_a, a = ours
    header_b, triangles_b, b = peer
    if header_a != header_b:
        return {"header_equal": False}
    diff = [np.abs(a[n] - b[n]) for n in a]
    return {"header_equal": True, "triangles_equal": triangles_a == triangles_b, "frames_compared": len(a),
            "max_abs_diff_mm": max(float(d.max()) for d in diff),
            "values_differing": sum(int(np.count_nonzero(d)) for d in diff), "values": sum(d.size for d in diff)}


def show(name, run):
    return "%-8s wall %7.2f s  user %6.2f s  sys %6.2f s  peak RSS %7.1f MB" % (
        name, run["wall"], run["user"], run["sys"], run["rss"] / 1e6)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--driver", required=True, help="path of the built bench/bake_driver")
    parser.add_argument("--frames", type=int, default=1000, help="frames of the synthetic trial (default 1000)")
    parser.add_argument("--dtype", choices=["float32", "float64", "int16"], default="float32",
                        help="int16: ours only (the numpy peer writes floats)")
    parser.add_argument("--dir", default="/var/tmp", help="where the work folder goes (default /var/tmp)")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each, alternately; the best counts (default 1)")
    parser.add_argument("--disk", action="store_true",
                        help="the disk comparison: dd conv=fdatasync against the bake with an fdatasync at the end")
    parser.add_argument("--no-numpy", action="store_true", help="leave the numpy peer out")
    args = parser.parse_args()
    if not os.path.isdir(REFERENCE):
        sys.exit("no ../shared/reference/bones: nothing to bench")
    with tempfile.TemporaryDirectory(prefix="vakhum_bake_bench_", dir=args.dir) as work:
        bones, vertices, triangles = prepare(work)
        trial = os.path.join(work, "trial.pgd")
        subprocess.run([sys.executable, os.path.join(HERE, "make_synthetic_pgd.py"), "--frames", str(args.frames),
                        "-o", trial], check=True)
        print("skeleton: %d bones, %d vertices, %d triangles; %d frames; output in %s" % (
            len(BONES), vertices, triangles, args.frames, args.dir))
        out = os.path.join(work, "out.bake")
        sync = ["--fdatasync"] if args.disk else []
        ours_command = [args.driver] + sync + [trial, out, args.dtype] + bones
        peer_command = [sys.executable, os.path.join(HERE, "bake_numpy.py")] + sync + [trial, out, args.dtype] + bones
        # Frames compared value by value: one output at a time is kept (two
        # would not fit in /dev/shm beside the rest).
        sample = sorted(set(range(0, args.frames, max(1, args.frames // 20))) | {args.frames - 1})
        runs = {"ours": [], "numpy": [], "dd": []}
        values = {}
        for _ in range(args.repeat):
            for name, command in (("ours", ours_command), ("numpy", peer_command)):
                if name == "numpy" and (args.no_numpy or args.dtype == "int16"):
                    continue
                subprocess.run(["sync"], check=True)
                runs[name].append(timed(command))
                if args.dtype != "int16":
                    values[name] = read_frames(out, sample)
                size = os.path.getsize(out)
                os.remove(out)
                if args.disk and name == "ours":
                    subprocess.run(["sync"], check=True)
                    runs["dd"].append(dd(os.path.join(work, "dd.bin"), (size + (1 << 20) - 1) >> 20))
        best = {name: min(r, key=lambda x: x["wall"]) for name, r in runs.items() if r and name != "dd"}
        ours = json.loads(best["ours"]["out"])
        frame_bytes = {"float32": 12 * vertices, "float64": 24 * vertices, "int16": 24 * len(BONES) + 6 * vertices}[args.dtype]
        print("best of %d, load average %.1f" % (args.repeat, os.getloadavg()[0]))
        for name in best:
            print(show(name, best[name]))
        if "numpy" in best:
            print("ratio numpy / ours, wall: %.2fx (goal in /dev/shm >= 5x); user + sys: %.2fx" % (
                best["numpy"]["wall"] / best["ours"]["wall"],
                (best["numpy"]["user"] + best["numpy"]["sys"]) / (best["ours"]["user"] + best["ours"]["sys"])))
        print("ours: read %.2f s, bake %.2f s, fdatasync %.2f s; %.2f GB written, %.0f MB/s" % (
            ours["read_seconds"], ours["bake_seconds"], ours["sync_seconds"], ours["bytes"] / 1e9,
            ours["bytes"] / 1e6 / (ours["bake_seconds"] + ours["sync_seconds"])))
        if runs["dd"]:
            dd_rate = ours["bytes"] / 1e6 / min(runs["dd"])
            ours_rate = ours["bytes"] / 1e6 / min(json.loads(r["out"])["bake_seconds"] + json.loads(r["out"])["sync_seconds"]
                                                  for r in runs["ours"])
            print("disk: dd conv=fdatasync %.0f MB/s; bake + fdatasync %.0f MB/s = %.0f%% of dd (goal >= 80%%)" % (
                dd_rate, ours_rate, 100 * ours_rate / dd_rate))
        print("peak RSS: process %.1f MB, of which reading the meshes %.1f MB and the bake %.1f MB; static meshes "
              "%.1f MB + 4 frames %.1f MB = %.1f MB (goal: the bake at most that)" % (
                  best["ours"]["rss"] / 1e6, ours["read_peak_rss"] / 1e6, ours["bake_peak_rss"] / 1e6,
                  ours["mesh_bytes"] / 1e6, 4 * frame_bytes / 1e6, (ours["mesh_bytes"] + 4 * frame_bytes) / 1e6))
        if "numpy" in values:
            print("comparison (%d frames):" % len(sample), json.dumps(compare(values["ours"], values["numpy"])))


if __name__ == "__main__":
    main()
