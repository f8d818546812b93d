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

Both write float32 LE (8.1 MB a frame, 8.1 GB for 1,000 frames) into --dir;
the outputs are then compared value by value and deleted. Peak RSS of each
program comes from wait4(). Needs ../shared/reference.

    bench/bake_bench.py --driver build-bake/bench/bake_driver [--frames 1000] [--dir /var/tmp]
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
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    seconds = time.perf_counter() - start
    out = process.stdout.read().decode()
    if status != 0:
        sys.exit("failed: %s\n%s" % (" ".join(command[:3]), out))
    return seconds, usage.ru_maxrss * 1024, out


def compare(ours, peer, dtype):
    with open(ours, "rb") as a, open(peer, "rb") as b:
        header_a, header_b = a.readline(), b.readline()
        if header_a != header_b:
            return {"header_equal": False}
        header = json.loads(header_a)
        tri_bytes = 12 * sum(bone["triangles"] for bone in header["bones"])
        same_triangles = a.read(tri_bytes) == b.read(tri_bytes)
        frame = 3 * sum(bone["vertices"] for bone in header["bones"])
        worst, differing = 0.0, 0
        for _ in range(header["frames"]):
            x = np.frombuffer(a.read(frame * dtype.itemsize), dtype).astype(np.float64)
            y = np.frombuffer(b.read(frame * dtype.itemsize), dtype).astype(np.float64)
            diff = np.abs(x - y)
            worst = max(worst, float(diff.max()))
            differing += int(np.count_nonzero(diff))
    return {"header_equal": True, "triangles_equal": same_triangles, "max_abs_diff_mm": worst,
            "values_differing": differing, "values": frame * header["frames"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--driver", required=True, help="path of the built bench/bake_driver")
    parser.add_argument("--frames", type=int, default=1000, help="frames of the synthetic trial (default 1000)")
    parser.add_argument("--dtype", choices=["float32", "float64"], default="float32")
    parser.add_argument("--dir", default="/var/tmp", help="where the work folder goes (default /var/tmp)")
    args = parser.parse_args()
    if not os.path.isdir(REFERENCE):
        sys.exit("no ../shared/reference/bones: nothing to bench")
    with tempfile.TemporaryDirectory(prefix="vakhum_bake_bench_", dir=args.dir) as work:
        bones, vertices, triangles = prepare(work)
        trial = os.path.join(work, "trial.pgd")
        subprocess.run([sys.executable, os.path.join(HERE, "make_synthetic_pgd.py"), "--frames", str(args.frames),
                        "-o", trial], check=True)
        print("skeleton: %d bones, %d vertices, %d triangles; %d frames" % (len(BONES), vertices, triangles, args.frames))
        ours_out, peer_out = os.path.join(work, "ours.bake"), os.path.join(work, "numpy.bake")
        ours_s, ours_rss, ours_json = timed([args.driver, trial, ours_out, args.dtype] + bones)
        peer_s, peer_rss, _ = timed([sys.executable, os.path.join(HERE, "bake_numpy.py"), trial, peer_out, args.dtype] + bones)
        ours = json.loads(ours_json)
        result = compare(ours_out, peer_out, np.dtype("<f4" if args.dtype == "float32" else "<f8"))
        frame_bytes = 3 * vertices * (4 if args.dtype == "float32" else 8)
        print("%-28s %10s %10s %8s" % ("", "ours", "numpy", "ratio"))
        print("%-28s %10.2f %10.2f %7.1fx" % ("total wall time (s)", ours_s, peer_s, peer_s / ours_s))
        print("%-28s %10.2f" % ("  of which bake (s)", ours["bake_seconds"]))
        print("%-28s %10.1f %10.1f" % ("peak RSS (MB)", ours_rss / 1e6, peer_rss / 1e6))
        print("%-28s %10.1f" % ("static meshes (MB)", ours["mesh_bytes"] / 1e6))
        print("%-28s %10.1f" % ("one frame of output (MB)", frame_bytes / 1e6))
        print("%-28s %10.2f" % ("output (GB)", ours["bytes"] / 1e9))
        print("comparison:", json.dumps(result))


if __name__ == "__main__":
    main()
