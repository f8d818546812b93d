#!/usr/bin/env python3
"""numpy/scipy peer of `vakhum pgd pose -o` and `vakhum pgd simulate`.

The same computation the way a numpy user would write it, vectorised:
  - parse: the record headers are found with one regular expression over
    the whole text; each record's data block is converted by numpy's C
    parser (np.fromstring with sep=' ', whitespace and newlines alike);
  - Eq. 2: scipy.spatial.transform.Rotation.from_rotvec on all frames at once;
  - Eq. 1, 4, 5: batched matmul / einsum;
  - CSV: one printf-style format for a whole frame (segment and landmark
    names baked in), applied to blocks of frames in a single C call: the
    vectorised equivalent of np.savetxt, several times faster than it.
Output is the same table as vakhum's (columns, order, 9 / 6 decimals), or
for OUT.npy the same array as vakhum's .npy (docs/poses-npy.md) by np.save.

    pgd_numpy.py pose FILE -o OUT.csv
    pgd_numpy.py pose FILE -o OUT.npy      (the same poses unrounded, np.save)
    pgd_numpy.py simulate FILE -o OUT.csv [--landmarks all|subset]
"""
import argparse
import re
import sys
import warnings

import numpy as np
from scipy.spatial.transform import Rotation

SEGMENTS = ["IPE", "RTH", "RSH", "RFO", "LTH", "LSH", "LFO"]  # Eq. 6 order

GUIDE_ALL = {  # §6.1, first option
    "IPE": ["IPY", "RIT", "RAS", "RPS", "RPI", "RAC", "IS2", "LPI", "LPS", "LAS", "LIT", "LAC"],
    "RTH": ["RFH", "RGT", "RLE", "RLC", "RLP", "RMP", "RAT", "RMC", "RME"],
    "RSH": ["RYT", "RHF", "RLR", "RMR", "RTT", "RMM", "RLM"],
    "RFO": ["RCA", "RST", "RTN", "RFM", "RSM", "RVM", "RVT", "RPT"],
    "LTH": ["LFH", "LGT", "LLE", "LLC", "LLP", "LMP", "LAT", "LMC", "LME"],
    "LSH": ["LYT", "LHF", "LLR", "LMR", "LTT", "LMM", "LLM"],
    "LFO": ["LCA", "LST", "LTN", "LFM", "LSM", "LVM", "LVT", "LPT"],
}
GUIDE_SUBSET = {  # §6.1, second option
    "IPE": ["RAS", "RPS", "LPI", "LPS"], "RTH": ["RFH", "RGT", "RLE", "RME"],
    "RSH": ["RHF", "RTT", "RMM", "RLM"], "RFO": ["RCA", "RFM", "RSM", "RVM"],
    "LTH": ["LFH", "LGT", "LLE", "LME"], "LSH": ["LHF", "LTT", "LMM", "LLM"],
    "LFO": ["LCA", "LFM", "LSM", "LVM"],
}


def segment_of_landmark(code):
    """Table 4 default rule (include/vakhum/kinematics/segment_codes.h)."""
    if code in ("IS2", "IPY", "MSA"):
        return "IPE"
    if len(code) != 3 or code[0] not in "RL":
        return ""
    side, acr = code[0], code[1:]
    if acr in ("IT", "AS", "PS", "PI", "AC", "PY", "PP", "IC"):
        return "IPE"
    if acr in ("FH", "GT", "LE", "ME", "MI", "LC", "MC", "LP", "MP", "AT"):
        return side + "TH"
    if acr in ("TT", "HF", "MR", "LR", "YT", "MM", "LM"):
        return side + "SH"
    if acr in ("CA", "ST", "TN", "FM", "SM", "VM", "VT", "PT"):
        return side + "FO"
    return ""


HEADER = re.compile(r"^!([^ \t;\r\n]+)([^\r\n]*)\r?$", re.M)


def numbers(block):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a non-numeric field is an error
        return np.fromstring(block, dtype=np.float64, sep=" ")


def parse_pgd(path):
    """-> cal {landmark: xyz}, urp {segment: 6}, dof {segment: (rows (n,6), interval)}."""
    with open(path, "r", encoding="latin-1") as f:
        text = f.read()
    heads = list(HEADER.finditer(text))
    cal, urp, dof = {}, {}, {}
    for i, m in enumerate(heads):
        tag, rest = m.group(1), m.group(2)
        end = heads[i + 1].start() if i + 1 < len(heads) else len(text)
        block = text[m.end():end]
        if tag.startswith("CAL"):
            v = numbers(block)
            if v.size != 3:
                raise ValueError(f"!{tag}: expected 3 numbers, found {v.size}")
            cal[tag[3:]] = v
        elif tag.startswith("URP") or tag.startswith("POPURP"):
            v = numbers(block)
            if v.size != 6:
                raise ValueError(f"!{tag}: expected 6 numbers, found {v.size}")
            urp[tag[6:] if tag.startswith("POPURP") else tag[3:]] = v
        elif tag.startswith("DOF"):
            _, count, interval, _third = rest.split(";")
            count = int(count)
            v = numbers(block)
            if v.size != 6 * count:
                raise ValueError(f"!{tag}: declares {count} frames, found {v.size / 6:g} rows")
            dof[tag[3:]] = (v.reshape(count, 6), float(interval))
    return cal, urp, dof


def rotations(six_rows):
    """Eq. 2 for an (n, 6) array: (n, 3, 3) rotations, (n, 3) positions."""
    return Rotation.from_rotvec(np.deg2rad(six_rows[:, :3])).as_matrix(), six_rows[:, 3:]


def ordered_segments(urp, dof):
    present = list(dict.fromkeys(list(urp) + list(dof)))
    return [s for s in SEGMENTS if s in present] + [s for s in present if s not in SEGMENTS]


def motions(urp_six, dof_rows):
    """Eq. 5 for all frames: R_n = R_DOF,n R_URP^T, d_n = -R_n d_URP + d_DOF,n."""
    r_urp, d_urp = rotations(urp_six[None, :])
    r_dof, d_dof = rotations(dof_rows)
    r_n = r_dof @ r_urp[0].T
    d_n = d_dof - r_n @ d_urp[0]
    return r_n, d_n


def no_negative_zero(values, decimals):
    """vakhum prints a value that rounds to 0 without a sign."""
    return np.where(np.abs(values) < 0.5 * 10.0 ** -decimals, 0.0, values)


def write_blocks(path, header, frame_format, per_frame_values, frames, block=20000):
    """per_frame_values(lo, hi) -> (hi-lo, k) array; frame_format formats one frame's k values."""
    with open(path, "w", encoding="ascii", newline="\n") as out:
        out.write(header)
        for lo in range(0, frames, block):
            hi = min(frames, lo + block)
            values = per_frame_values(lo, hi)
            out.write((frame_format * (hi - lo)) % tuple(values.ravel().tolist()))


def check_same_frames(dof, segments):
    counts = {dof[s][0].shape[0] for s in segments}
    if len(counts) != 1:
        raise SystemExit("pgd_numpy.py: segments with different frame counts are not supported")
    return counts.pop()


def pose_npy(output, urp, dof, segments, frames):
    """The array of `vakhum pgd pose -o poses.npy` (docs/poses-npy.md): one field of
    12 float64 per segment (r11..r33, dx, dy, dz), written by np.save."""
    poses = np.empty(frames, dtype=[(s, "<f8", (12,)) for s in segments])
    for s in segments:
        r_n, d_n = motions(urp[s], dof[s][0])
        poses[s][:, :9] = r_n.reshape(frames, 9)
        poses[s][:, 9:] = d_n
    np.save(output, poses)


def pose(path, output):
    cal, urp, dof = parse_pgd(path)
    segments = [s for s in ordered_segments(urp, dof) if s in dof]
    frames = check_same_frames(dof, segments)
    if output.endswith(".npy"):
        return pose_npy(output, urp, dof, segments, frames)
    frame_index = np.arange(frames, dtype=np.float64)
    cols = []  # per segment: frame, time, r11..r33, dx dy dz
    fmt = ""
    for s in segments:
        r_n, d_n = motions(urp[s], dof[s][0])
        cols.append(np.column_stack([frame_index + 1, frame_index * dof[s][1],
                                     no_negative_zero(r_n.reshape(frames, 9), 9), no_negative_zero(d_n, 6)]))
        fmt += "%d,%.6f," + s + ",%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.6f,%.6f,%.6f\n"
    table = np.stack(cols, axis=1)  # (frames, segments, 14)
    write_blocks(output, "frame,time,segment,r11,r12,r13,r21,r22,r23,r31,r32,r33,dx,dy,dz\n", fmt,
                 lambda lo, hi: table[lo:hi], frames)


def segment_landmarks(cal, segment, option):
    mine = [name for name in cal if segment_of_landmark(name) == segment]
    listed = (GUIDE_ALL if option == "all" else GUIDE_SUBSET).get(segment, [])
    chosen = [name for name in listed if name in mine]
    if option == "subset":
        missing = [name for name in listed if name not in mine]
        if missing:
            raise SystemExit(f"segment {segment}: landmark {missing[0]} of the subset has no CAL record")
    else:
        chosen += [name for name in mine if name not in chosen]
    return chosen


def simulate(path, output, option):
    cal, urp, dof = parse_pgd(path)
    segments, names, reference = [], [], []
    for s in ordered_segments(urp, dof):
        if s not in dof:
            continue
        chosen = segment_landmarks(cal, s, option)
        if not chosen:
            continue
        r_urp, d_urp = rotations(urp[s][None, :])
        a = np.array([cal[name] for name in chosen])  # (k, 3), technical frame
        segments.append(s)
        names.append(chosen)
        reference.append(a @ r_urp[0].T + d_urp[0])  # Eq. 1
    frames = check_same_frames(dof, segments)
    frame_index = np.arange(frames, dtype=np.float64)
    moved, fmt = [], ""
    for s, chosen, a_ref in zip(segments, names, reference):
        r_n, d_n = motions(urp[s], dof[s][0])
        p = np.einsum("nij,kj->nki", r_n, a_ref) + d_n[:, None, :]  # Eq. 4, (frames, k, 3)
        k = len(chosen)
        block = np.empty((frames, k, 5))
        block[:, :, 0] = (frame_index + 1)[:, None]
        block[:, :, 1] = (frame_index * dof[s][1])[:, None]
        block[:, :, 2:] = no_negative_zero(p, 6)
        moved.append(block)
        fmt += "".join("%d,%.6f," + s + "," + name + ",%.6f,%.6f,%.6f\n" for name in chosen)
    table = np.concatenate(moved, axis=1)  # (frames, all landmarks, 5)
    write_blocks(output, "frame,time,segment,landmark,x,y,z\n", fmt, lambda lo, hi: table[lo:hi], frames,
                 block=5000)


def main(argv=None):
    parser = argparse.ArgumentParser(description="numpy/scipy peer of vakhum pgd pose|simulate")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("pose")
    p.add_argument("file")
    p.add_argument("-o", "--output", required=True)
    q = sub.add_parser("simulate")
    q.add_argument("file")
    q.add_argument("-o", "--output", required=True)
    q.add_argument("--landmarks", choices=["all", "subset"], default="all")
    args = parser.parse_args(argv)
    if args.command == "pose":
        pose(args.file, args.output)
    else:
        simulate(args.file, args.output, args.landmarks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
