#!/usr/bin/env python3
"""Writes a large synthetic PGD trial for the benchmarks (bench/README.md).

7 segments (IPE RTH RSH RFO LTH LSH LFO), the §6.1 landmarks of each as CAL
records, a URP and a DOF record per segment with smooth walking-like motion
(a 1.1 s gait cycle of a few harmonics, on a slow back-and-forth walkway),
100 Hz. Deterministic (fixed seed), canonical form (LF, 6 decimals, DOF
rows with a leading space). Vectorised: 100,000 frames (~45 MB) in a few s.

    make_synthetic_pgd.py --frames 100000 -o trial.pgd
"""
import argparse
import sys

import numpy as np

# The segments in Eq. 6 order and the §6.1 landmarks: the same tables as the peer.
from pgd_numpy import GUIDE_ALL as LANDMARKS, SEGMENTS  # noqa: E402

# Height of the segment's technical-frame origin (mm), lateral offset (mm),
# extent of its landmarks along -y (mm), amplitudes (deg) of the rotation
# vector's three components over the gait cycle.
BODY = {
    "IPE": (930.0, 0.0, 120.0, (4.0, 3.0, 6.0)),
    "RTH": (880.0, 85.0, 420.0, (6.0, 4.0, 30.0)),
    "RSH": (470.0, 95.0, 400.0, (5.0, 4.0, 35.0)),
    "RFO": (80.0, 100.0, 60.0, (6.0, 8.0, 25.0)),
    "LTH": (880.0, -85.0, 420.0, (6.0, 4.0, 30.0)),
    "LSH": (470.0, -95.0, 400.0, (5.0, 4.0, 35.0)),
    "LFO": (80.0, -100.0, 60.0, (6.0, 8.0, 25.0)),
}

INTERVAL = 0.010
CYCLE = 1.1  # s
WALKWAY = 20.0  # s for a back-and-forth pass
PELVIS = 930.0  # mm: the global origin is at the pelvis (§6.2)


def fmt6(values):
    """Rounds to 6 decimals the way the canonical form prints them, no -0."""
    return np.round(values, 6) + 0.0


def lines_6(rows, lead=""):
    """One text block of rows of 6 numbers, formatted in a single C call."""
    line = lead + " ".join(["%.6f"] * 6) + "\n"
    return (line * len(rows)) % tuple(fmt6(rows).ravel().tolist())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=100_000, help="frames per segment (default 100000)")
    parser.add_argument("-o", "--output", required=True, help="output PGD file")
    parser.add_argument("--seed", type=int, default=20240601, help="random seed (default fixed)")
    args = parser.parse_args(argv)
    if args.frames < 1:
        parser.error("--frames must be at least 1")

    rng = np.random.default_rng(args.seed)
    t = np.arange(args.frames) * INTERVAL
    parts = []

    # CAL: landmarks in the technical frame of their segment.
    for seg in SEGMENTS:
        height, lateral, extent, _ = BODY[seg]
        names = LANDMARKS[seg]
        xyz = np.column_stack([
            rng.uniform(-60.0, 60.0, len(names)),
            -np.linspace(0.0, extent, len(names)) + rng.uniform(-10.0, 10.0, len(names)),
            rng.uniform(-50.0, 50.0, len(names)),
        ])
        for name, p in zip(names, fmt6(xyz)):
            parts.append("!CAL%s -3 -2\n%.6f %.6f %.6f\n" % (name, p[0], p[1], p[2]))

    # URP: upright posture, small rotations.
    for seg in SEGMENTS:
        height, lateral, _, _ = BODY[seg]
        rot = rng.uniform(-8.0, 8.0, 3)
        pos = np.array([rng.uniform(-60.0, 60.0), height - PELVIS + rng.uniform(-5.0, 5.0), lateral])
        parts.append("!URP%s -3 -2\n" % seg + lines_6(np.concatenate([rot, pos])[None, :]))

    # DOF: a gait cycle of 3 harmonics per component, per-segment phases,
    # the left side half a cycle behind the right, on a walkway.
    walk = 1500.0 * np.sin(2.0 * np.pi * t / WALKWAY)
    for seg in SEGMENTS:
        height, lateral, _, amp = BODY[seg]
        phase0 = (np.pi if seg.startswith("L") else 0.0) + rng.uniform(0.0, 0.5)
        w = 2.0 * np.pi * t / CYCLE + phase0
        rows = np.empty((args.frames, 6))
        for c in range(3):
            ph = rng.uniform(0.0, 2.0 * np.pi, 3)
            rows[:, c] = amp[c] * (np.sin(w + ph[0]) + 0.3 * np.sin(2 * w + ph[1]) + 0.1 * np.sin(3 * w + ph[2]))
        rows[:, 3] = walk + 40.0 * np.sin(w + rng.uniform(0, 1)) + rng.uniform(-50.0, 50.0)
        rows[:, 4] = height - PELVIS + 25.0 * np.sin(2.0 * w + rng.uniform(0, 1))
        rows[:, 5] = lateral + 8.0 * np.sin(w + rng.uniform(0, 1))
        parts.append("!DOF%s -3 -2;%d; 0.010; 3.020\n" % (seg, args.frames))
        parts.append(lines_6(rows, lead=" "))

    with open(args.output, "w", encoding="ascii", newline="\n") as out:
        for part in parts:
            out.write(part)
    return 0


if __name__ == "__main__":
    sys.exit(main())
