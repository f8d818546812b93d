#!/usr/bin/python3
"""numpy peer of bake_driver (bench/bake_bench.py): the same bake, same bytes.

    bake_numpy.py [--fdatasync] TRIAL.pgd OUT float32|float64 (MESH SEGMENT tx ty tz dx dy dz)...

Each mesh is a binary little-endian PLY (float vertices, uchar/int faces, as
bake_bench.py writes them) in its CT frame; Eq. 9 (R_CT from theta_CT by
Eq. 2, d_CT) takes it to the kinematics reference, then for each frame n
Eq. 5 (R_n = R_DOF,n R_URP^T, d_n = -R_n d_URP + d_DOF,n) and Eq. 4
(p = R_n q + d_n) give its vertices, written in the layout of
docs/bake-format.md. The products are numpy matmuls (BLAS; np.einsum gives
the same values and was 3x slower here), one per bone and frame, into
preallocated buffers, so the peer streams as ours does.
"""
import json
import os
import sys

import numpy as np


def rotation_matrix(theta_deg):
    """Eq. 2 (Rodrigues) of a rotation vector in degrees."""
    theta = np.radians(np.asarray(theta_deg, dtype=np.float64))
    t = np.linalg.norm(theta)
    if t < 1e-12:
        return np.eye(3)
    a = np.array([[0.0, -theta[2], theta[1]], [theta[2], 0.0, -theta[0]], [-theta[1], theta[0], 0.0]])
    return np.cos(t) * np.eye(3) + np.sin(t) / t * a + (1.0 - np.cos(t)) / t**2 * np.outer(theta, theta)


def read_pgd(path):
    """URP (6 numbers) and DOF (rows, interval) of every segment of a PGD file."""
    with open(path, encoding="ascii") as f:
        lines = f.read().split("\n")
    urp, dof = {}, {}
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("!URP"):
            urp[line[4:7]] = np.array(lines[i + 1].split(), dtype=np.float64)
            i += 2
        elif line.startswith("!DOF"):
            fields = line.split(";")
            count, interval = int(fields[1]), float(fields[2])
            rows = np.loadtxt(lines[i + 1:i + 1 + count], dtype=np.float64).reshape(count, 6)
            dof[line[4:7]] = (rows, interval)
            i += 1 + count
        else:
            i += 1
    return urp, dof


def read_ply(path):
    with open(path, "rb") as f:
        header = []
        while not header or header[-1] != "end_header":
            header.append(f.readline().decode("ascii").strip())
        nv = next(int(h.split()[2]) for h in header if h.startswith("element vertex"))
        nf = next(int(h.split()[2]) for h in header if h.startswith("element face"))
        vertices = np.fromfile(f, "<f4", 3 * nv).reshape(nv, 3).astype(np.float64)
        faces = np.fromfile(f, np.dtype([("n", "u1"), ("v", "<i4", 3)]), nf)["v"].astype("<u4")
    return vertices, faces


def main(argv):
    sync = len(argv) > 1 and argv[1] == "--fdatasync"
    if sync:
        argv = argv[:1] + argv[2:]
    trial, out, dtype_name = argv[1], argv[2], argv[3]
    dtype = {"float32": "<f4", "float64": "<f8"}[dtype_name]
    urp, dof = read_pgd(trial)
    bones = []
    for a in range(4, len(argv), 8):
        path, segment = argv[a], argv[a + 1]
        values = [float(v) for v in argv[a + 2:a + 8]]
        vertices, faces = read_ply(path)
        r_ct = rotation_matrix(values[:3])
        posed = vertices @ r_ct.T + np.array(values[3:])  # Eq. 9
        name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
        bones.append((name, segment, posed, faces))

    motions = {}
    for _, segment, _, _ in bones:
        if segment in motions:
            continue
        rows, interval = dof[segment]
        r_urp, d_urp = rotation_matrix(urp[segment][:3]), urp[segment][3:]
        r_n = np.array([rotation_matrix(row[:3]) @ r_urp.T for row in rows])  # Eq. 5
        d_n = -np.einsum("nij,j->ni", r_n, d_urp) + rows[:, 3:]
        motions[segment] = (r_n, d_n, interval)
    frames = len(next(iter(motions.values()))[0])
    interval = next(iter(motions.values()))[2]

    header = {
        "format": "vakhum-bake", "version": 1, "frames": frames, "interval": interval, "units": "mm",
        "dtype": dtype_name + "le", "layout": "frame-major: for each frame, for each bone, vertices x3",
        "triangles": "uint32le after the header: for each bone, triangles x3, 0-based indices into the bone",
        "bones": [{"name": n, "segment": s, "vertices": len(q), "triangles": len(f)} for n, s, q, f in bones],
    }
    line = json.dumps(header, separators=(",", ":"))
    line += " " * ((64 - (len(line) + 1) % 64) % 64) + "\n"

    total = sum(len(q) for _, _, q, _ in bones)
    wide = np.empty((total, 3))
    narrow = np.empty((total, 3), dtype)
    starts = np.cumsum([0] + [len(q) for _, _, q, _ in bones])
    with open(out, "wb") as f:
        f.write(line.encode("ascii"))
        for _, _, _, faces in bones:
            f.write(faces.tobytes())
        for n in range(frames):
            for b, (_, segment, posed, _) in enumerate(bones):
                r_n, d_n, _ = motions[segment]
                part = wide[starts[b]:starts[b + 1]]
                np.matmul(posed, r_n[n].T, out=part)  # Eq. 4
                part += d_n[n]
            narrow[...] = wide
            f.write(narrow.data)
        if sync:
            f.flush()
            os.fdatasync(f.fileno())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
