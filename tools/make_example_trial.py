#!/usr/bin/python3
"""Generate data/example/vakhum_example-walking.pgd, the example trial of vakhum.

What
    A synthetic but coherent PGD walking trial: 7 segments (IPE, RTH, RSH, RFO,
    LTH, LSH, LFO), the CAL landmarks of the guide's section 6.1 first-option
    lists, one URP pose per segment and 174 DOF frames per segment at 100 Hz
    (header "-3 -2;174; 0.010; 3.020", about 1.5 gait cycles).  The library
    compiles the file in (cmake/embed_text.cmake) and `vakhum demo` simulates it.

Why
    The guide prints only fragments of a real PGD file: !URPRTH, and frames 1,
    2, 173 and 174 of !DOFRTH (section 6.2-6.3).  The VAKHUM files themselves are
    not public, so the example is rebuilt around those fragments, which it
    carries verbatim: the guide's worked example (Eq. 5, frame 174 gives
    d_rthigh = (1821.202924, -0.063822, 25.479140)) runs on the example as printed.

How
    1. Upright skeleton.  Table 6 (subject B, virtual palpation on CT) gives
       the landmarks in one frame whose axes are already those of the
       kinematics: x anterior, y up, z right (ERRATA.md): legs along -y, toes
       at +x, right side at +z.  The global frame's origin is put at the origin
       of the pelvic anatomical frame, mid(RAS, LAS) (section 6.2).  Its axes
       stay parallel to the Table 6 axes and are not turned to the pelvic AF:
       in Table 6 the pelvic AF is tilted 30 degrees against the legs (the
       ASIS-PSIS plane of subject B slopes), and turning the skeleton by that
       much would leave the "upright" posture with both hips flexed 30 degrees.
       IS2 and IPY are not in Table 6, so the script makes them up (see SYNTHETIC).
    2. Technical frames.  RTH uses the guide's URP verbatim.  The other
       segments get small made-up cluster-frame rotations near the middle of
       their segments.  CAL = R_URP^T (P_upright - d_URP).  The URP is the
       printed, rounded one, so CAL + URP give back the upright positions to
       well under 1e-5 mm.
    3. Motion, as a kinematic chain.  The pelvis translates forward at about
       1.07 m/s (the speed the guide's RTH rows imply), with the usual vertical
       and lateral oscillations and small tilt, obliquity and rotation.
       Each thigh turns about its femoral head centre FH (hip flexion about
       global z, then ab/adduction about x, then axial rotation about y).
       Each shank turns about its knee centre, mid(ME, LE), around the thigh
       AF's z axis.  Each foot turns about its ankle centre, mid(MM, LM), around
       the shank AF's z axis.  The joint angles are normative adult gait curves
       (smooth periodic Fourier fits of 5%-step tables).  The left leg runs half
       a cycle later.  A segment motion M_n (reference posture -> frame n) gives
       DOF_n = M_n o URP: R_DOF = R_M R_URP, d_DOF = R_M d_URP + d_M.
    4. Embedding the guide rows.  For frames 1, 2, 173 and 174 the guide's
       rows fix the right thigh's motion (Eq. 5), and so fix where FH is and
       how the thigh is turned.  The base chain parameters (start phase,
       cadence, speed, the hip curves' scale and offsets, the pelvic
       oscillations and drift) were tuned offline (least squares on the
       correction below) so that the base chain already comes close.  Two
       smooth corrections through the residuals at those 4 frames then make
       the chain hit them exactly.  Each is, per component, a constant plus a
       linear drift plus one slope term at each end, (u - u_end) exp(-(u -
       u_end)^2 / (2 w^2)) with w = 6 frames.  A global cubic in time will not
       do: the guide's rows change sharply from frame to frame (measured data),
       so frames 1-2 and 173-174 pin slopes, and a cubic turns those slope
       mismatches into bulges of ~50 mm in mid-trial.  The first correction
       goes on the pelvis translation, so the whole body shifts together and
       no joint comes apart.  The second goes on the right hip rotation, as a
       rotation vector composed on the right.  The RTH rows the chain then
       computes agree with the guide's to ~1e-12 (printed), and the 4 guide
       rows are written as printed.  The script prints the largest size of
       each correction (about 6.7 mm and 2.9 deg, both within ~20 frames of
       the ends).
    5. Self-checks (asserts), run on the file text read back in: the
       canonical form; the 4 guide rows byte for byte; Eq. 5 at frame 174;
       CAL+URP against the upright positions; hip, knee and ankle centres seen
       from both neighbouring segments stay together.

Run:  /usr/bin/python3 tools/make_example_trial.py   (numpy only, < 1 s)
Deterministic: no random numbers, no dependence on the environment.
"""

import math
import pathlib
import sys

import numpy as np

REPO = pathlib.Path(__file__).resolve().parent.parent
OUTPUT = REPO / "data" / "example" / "vakhum_example-walking.pgd"

# --------------------------------------------------------------------------
# The guide's text (sections 6.2 and 6.3), carried verbatim.
GUIDE_URP_RTH = "1.057835 -13.833795 2.395315 -46.152181 -521.877798 98.028080"
GUIDE_DOF_RTH = {
    1: " 6.112831 -7.009994 22.348749 115.525369 -485.816173 73.284135",
    2: " 6.134987 -6.881068 21.554710 121.827937 -485.868031 74.007106",
    173: " 7.180192 -8.968958 -5.947205 1701.579097 -518.151016 69.901975",
    174: " 6.644667 -9.409499 -5.690935 1714.160635 -520.214528 71.098829",
}
GUIDE_D_RTHIGH_174 = np.array([1821.202924, -0.063822, 25.479140])  # ERRATA: double precision

FRAMES = 174
INTERVAL = 0.010
HEADER_FIELDS = "-3 -2"
DOF_TAIL = "; 0.010; 3.020"

SEGMENTS = ["IPE", "RTH", "RSH", "RFO", "LTH", "LSH", "LFO"]

# Section 6.1, first option: all landmarks of each segment, in the guide's order.
CAL_LISTS = {
    "IPE": "IPY RIT RAS RPS RPI RAC IS2 LPI LPS LAS LIT LAC".split(),
    "RTH": "RFH RGT RLE RLC RLP RMP RAT RMC RME".split(),
    "RSH": "RYT RHF RLR RMR RTT RMM RLM".split(),
    "RFO": "RCA RST RTN RFM RSM RVM RVT RPT".split(),
    "LTH": "LFH LGT LLE LLC LLP LMP LAT LMC LME".split(),
    "LSH": "LYT LHF LLR LMR LTT LMM LLM".split(),
    "LFO": "LCA LST LTN LFM LSM LVM LVT LPT".split(),
}

# --------------------------------------------------------------------------
# Table 6 (subject B, global CT frame, mm): the landmarks the example needs.
TABLE6 = """
RAS -4.8861 -2.52 131.9385
RPS -123.186 66.63 26.723
RIT -140.646 -78.12 33.0561
RPY -32.19 -58.83 -5.38691
RPI -118.689 41.01 45.7024
RAC -72.9424 -30.2967 66.38365
RGT -79.7939 -45.48 156.3405
RAT -96.4924 -430.11 100.0602
RME -95.7406 -443.06 99.455
RLE -108.593 -435.33 185.7345
RMP -70.7861 -450.59 130.1045
RLP -66.3496 -435.56 165.9625
RMC -101.84 -471.39 119.9075
RLC -104.554 -463.26 171.5415
RFH -72.3012 -33.4183 80.01842
RTT -70.2986 -502.409 169.9894
RMR -105.429 -478.471 108.7179
RLR -111.592 -467.43 186.1011
RYT -91.6117 -484.386 188.2637
RMM -73.372 -833.35 145.4027
RHF -135.153 -480.351 185.1093
RLM -111.74 -846.69 190.0648
RCA -133.73 -848.728 154.7185
RST -80.3244 -857.212 147.2007
RPT -101.186 -871.112 185.3926
RTN -59.2036 -862.772 141.8274
RFM 28.54703 -907.349 157.8635
RSM 23.25695 -918.249 177.6349
RVM -9.02902 -927.699 220.1553
RVT -75.2732 -907.785 193.9899
LAS 4.8861 2.52 -131.939
LPS -117.648 75.39 -43.3171
LIT -140.417 -72.32 -58.3786
LPY -31.4406 -58.75 -10.2657
LPI -109.252 45.03 -59.9536
LAC -68.7127 -24.2483 -86.5065
LGT -78.2549 -49.1 -167.396
LAT -96.3442 -429.29 -92.5601
LME -94.2545 -446.27 -91.3605
LLE -98.6746 -437.08 -176.819
LMP -66.2664 -447.18 -122.346
LLP -56.954 -434.46 -151.36
LMC -98.0301 -471.27 -110.653
LLC -90.6967 -463.39 -157.218
LFH -68.4653 -27.525 -91.3268
LTT -58.6972 -508.445 -161.919
LMR -100.867 -483.724 -100.599
LLR -107.307 -473.337 -180.542
LYT -81.5628 -487.092 -180.374
LMM -70.8157 -835.176 -105.05
LHF -126.086 -488.817 -178.333
LLM -102.649 -852.934 -156.403
LCA -127.187 -849.824 -123.051
LST -75.97 -860.175 -105.239
LPT -91.4659 -877.546 -145.505
LTN -53.4525 -867.776 -98.8903
LFM 31.07751 -909.945 -94.9806
LSM 29.66303 -924.767 -115.447
LVM 1.751501 -936.619 -155.616
LVT -64.117 -915.378 -145.343
"""

# SYNTHETIC: IS2 and IPY, which Table 6 lacks (Table 8 sets them to 0 for
# subject B), in the same CT frame.  IS2, the S2 tubercle of the sacrum: on the
# posterior midline at the level of the PSIS, 12 mm below and 4 mm in front of
# mid(RPS, LPS).  IPY, the pubic symphysis: on the midline, 3 mm in front of
# and 4 mm below mid(RPY, LPY).
def synthetic_landmarks(ct):
    mid_ps = 0.5 * (ct["RPS"] + ct["LPS"])
    mid_py = 0.5 * (ct["RPY"] + ct["LPY"])
    midline_z = 0.5 * (ct["RAS"][2] + ct["LAS"][2])
    return {
        "IS2": np.array([mid_ps[0] + 4.0, mid_ps[1] - 12.0, midline_z]),
        "IPY": np.array([mid_py[0] + 3.0, mid_py[1] - 4.0, mid_py[2]]),
    }


# Technical (cluster) frames of the upright posture: rotation vector (deg) and
# position relative to the named point (mm).  RTH is the guide's.
TECHNICAL_FRAMES = {
    "IPE": ((2.5, -4.0, 6.0), "PELVIS_MID", (-35.0, 30.0, 0.0)),
    "RSH": ((-3.0, 8.5, 2.0), "RSH_MID", (8.0, 0.0, 12.0)),
    "RFO": ((5.0, 6.0, -12.0), "RFO_MID", (0.0, 15.0, 0.0)),
    "LTH": ((-2.0, 12.0, 3.5), "LTH_MID", (30.0, -20.0, -15.0)),
    "LSH": ((3.5, -7.0, 1.5), "LSH_MID", (8.0, 0.0, -12.0)),
    "LFO": ((-4.0, -5.5, -10.0), "LFO_MID", (0.0, 15.0, 0.0)),
}

# --------------------------------------------------------------------------
# Normative adult walking curves, degrees, every 5% of the cycle from heel
# strike (0%) to 95%.  Flexion, adduction, internal rotation and
# dorsiflexion are positive.
GAIT_TABLES = {
    "hip_flex": [30, 29, 26, 22, 17, 12, 8, 4, 0, -4, -8, -10, -6, 2, 12, 20, 26, 30, 32, 31],
    "hip_add": [2, 5, 7, 8, 8, 7, 6, 4.5, 3, 1.5, 0, -3, -5, -6.5, -7, -6, -4, -2, 0, 1],
    "hip_rot": [1, 2, 3, 3, 2, 1, 0, -1, -2, -3, -3.5, -4, -4, -3, -2, -1, 0, 0.5, 1, 1],
    "knee_flex": [5, 12, 18, 20, 18, 14, 10, 7, 5, 6, 10, 18, 30, 45, 58, 63, 60, 48, 30, 12],
    "ankle_dorsi": [0, -4, -5, -2, 2, 5, 7, 9, 10, 10, 8, 2, -8, -18, -15, -8, -2, 1, 1, 0],
}

# Base chain parameters (tuned offline so that the right thigh of the base
# chain already comes close to the guide's 4 rows; see docstring step 4).
PARAMS = {
    "phase0": 0.065,  # right-leg gait phase of frame 1 (0 = right heel strike)
    "cycle_s": 1.24,  # gait cycle duration, s (cadence 97 steps/min)
    "speed": 1071.0,  # mm/s forward (+x), the guide's RTH rows imply ~1.07 m/s
    "x0": -14.5,  # pelvis x at frame 1, mm
    "drift_z": 9.7,  # lateral drift of the heading (0.5 deg to the right), mm/s
    "hip_flex_scale": 0.73,  # hip flexion = scale * table + offset
    "hip_flex_offset": -2.74,
    "hip_add_offset": 2.47,
    "hip_rot_offset": -4.29,  # negative: toe-out (external rotation)
    "knee_offset": 0.0,
    "ankle_offset": 11.0,  # the Table 6 foot is ~11 deg plantarflexed (supine CT)
    "pelvis_bob": 12.3,  # vertical, mm, twice a cycle, low at the double supports
    "pelvis_sway": 30.0,  # lateral, mm, towards the stance leg
    "pelvis_surge": 12.0,  # forward, mm, twice a cycle
    "pelvis_drop": 5.0,  # mean height change against the upright posture, mm
    "pelvis_tilt": 3.3,  # deg, about z, twice a cycle
    "pelvis_obliquity": 6.7,  # deg, about x
    "pelvis_rotation": 2.3,  # deg, about y
}


# --------------------------------------------------------------------------
# Geometry: Eq. 2-3 and a robust inverse.
def rodrigues(theta):
    """Eq. 2: rotation matrix of a rotation vector theta (radians)."""
    theta = np.asarray(theta, dtype=float)
    angle = math.sqrt(float(theta @ theta))
    if angle < 1e-300:
        return np.eye(3)
    a = np.array([[0.0, -theta[2], theta[1]], [theta[2], 0.0, -theta[0]], [-theta[1], theta[0], 0.0]])
    return (
        math.cos(angle) * np.eye(3)
        + (math.sin(angle) / angle) * a
        + ((1.0 - math.cos(angle)) / angle**2) * np.outer(theta, theta)
    )


def rotation_deg(theta_deg):
    return rodrigues(np.asarray(theta_deg, dtype=float) * math.pi / 180.0)


def log_map(r):
    """Rotation vector (radians, angle in [0, pi]) of a rotation matrix."""
    cos_a = max(-1.0, min(1.0, (np.trace(r) - 1.0) / 2.0))
    angle = math.acos(cos_a)
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if angle < 1e-6:
        return 0.5 * w  # sin(a) ~ a
    if angle < math.pi - 1e-4:
        return w * (angle / (2.0 * math.sin(angle)))
    # Near pi: axis from the symmetric part.
    b = (r + np.eye(3)) / 2.0
    axis = b[:, int(np.argmax(np.diag(b)))]
    axis = axis / np.linalg.norm(axis)
    if axis @ w < 0:
        axis = -axis
    return axis * angle


def axis_rotation(axis, angle_deg):
    axis = np.asarray(axis, dtype=float)
    return rodrigues(axis / np.linalg.norm(axis) * angle_deg * math.pi / 180.0)


def unit(v):
    return v / np.linalg.norm(v)


EX, EY, EZ = np.eye(3)


# --------------------------------------------------------------------------
# Number format of the canonical PGD form.
def fmt(value):
    text = "%.6f" % value
    return "0.000000" if text == "-0.000000" else text


def row_text(values):
    return " ".join(fmt(v) for v in values)


def parse_row(text):
    return np.array([float(v) for v in text.split()])


# --------------------------------------------------------------------------
def upright_skeleton():
    """Landmarks of the upright reference posture, global frame (mm)."""
    ct = {}
    for line in TABLE6.strip().splitlines():
        name, *xyz = line.split()
        ct[name] = np.array([float(v) for v in xyz])
    ct.update(synthetic_landmarks(ct))
    origin = 0.5 * (ct["RAS"] + ct["LAS"])  # pelvic AF origin
    return {name: p - origin for name, p in ct.items()}


def joint_centres(g):
    return {
        "RFH": g["RFH"], "LFH": g["LFH"],
        "RKNEE": 0.5 * (g["RME"] + g["RLE"]), "LKNEE": 0.5 * (g["LME"] + g["LLE"]),
        "RANKLE": 0.5 * (g["RMM"] + g["RLM"]), "LANKLE": 0.5 * (g["LMM"] + g["LLM"]),
    }


def flexion_axes(g):
    """Knee axis = thigh AF z, ankle axis = shank AF z (section 7.2), each
    signed to point to the right (+z) so that +angle is the same motion on
    both sides."""
    axes = {}
    for s in "RL":
        fh, le, me = g[s + "FH"], g[s + "LE"], g[s + "ME"]
        x_t = unit(np.cross(unit(me - le), unit(fh - me)))  # Eq. 10, normal of the coronal plane
        z_t = unit(np.cross(x_t, fh - 0.5 * (me + le)))
        axes[s + "KNEE"] = z_t if z_t[2] > 0 else -z_t
        lm, mm, hf, tt = g[s + "LM"], g[s + "MM"], g[s + "HF"], g[s + "TT"]
        x_s = unit(np.cross(unit(mm - lm), unit(hf - mm)))
        z_s = unit(np.cross(x_s, tt - 0.5 * (mm + lm)))
        axes[s + "ANKLE"] = z_s if z_s[2] > 0 else -z_s
    return axes


def fourier_curve(table, harmonics=6):
    """Smooth periodic curve through a 5%-step table: least-squares Fourier fit."""
    values = np.asarray(table, dtype=float)
    phase = np.arange(len(values)) / len(values)
    cols = [np.ones_like(phase)]
    for k in range(1, harmonics + 1):
        cols += [np.cos(2 * math.pi * k * phase), np.sin(2 * math.pi * k * phase)]
    coef = np.linalg.lstsq(np.stack(cols, 1), values, rcond=None)[0]

    def curve(p):
        p = np.asarray(p, dtype=float)
        out = coef[0] * np.ones_like(p)
        for k in range(1, harmonics + 1):
            out = out + coef[2 * k - 1] * np.cos(2 * math.pi * k * p) + coef[2 * k] * np.sin(2 * math.pi * k * p)
        return out

    return curve


class Pose:
    """Rigid motion p -> r p + d."""

    def __init__(self, r, d):
        self.r, self.d = r, np.asarray(d, dtype=float)

    def __matmul__(self, other):
        return Pose(self.r @ other.r, self.r @ other.d + self.d)

    def apply(self, p):
        return self.r @ p + self.d


def about(centre, r):
    """Rotation r about a fixed point."""
    return Pose(r, centre - r @ centre)


CORRECTION_WIDTH = 6.0  # frames: the slope terms fade out within ~3 widths


def correction_basis(n):
    """Basis of the guide-row correction, n x 4: a constant, a linear drift, and
    one slope term at each end that fades out with a Gaussian window:
    (u - u_end) exp(-(u - u_end)^2 / (2 w^2)), u the frame index."""
    u = np.arange(n, dtype=float)
    w = CORRECTION_WIDTH
    first = u * np.exp(-0.5 * (u / w) ** 2)
    last = (u - (n - 1)) * np.exp(-0.5 * ((u - (n - 1)) / w) ** 2)
    return np.stack([np.ones(n), u / (n - 1), first, last], 1)


def smooth_through(frames, residuals, n):
    """The combination of correction_basis through residuals (k x m) at frames
    (1-based), evaluated at all n frames (n x m)."""
    basis = correction_basis(n)
    coef = np.linalg.solve(basis[np.asarray(frames) - 1], np.asarray(residuals, dtype=float))
    return basis @ coef


# --------------------------------------------------------------------------
def base_chain(params, index):
    """Pelvis motion and hip rotations of the base chain at frame indices
    `index` (0-based), before the guide-row correction."""
    curves = {name: fourier_curve(tab) for name, tab in GAIT_TABLES.items()}
    t = np.asarray(index, dtype=float) * INTERVAL
    phase = params["phase0"] + t / params["cycle_s"]  # right leg
    two_pi = 2.0 * math.pi
    # Pelvis: forward travel with a small surge, vertical bob (low at the
    # double supports), lateral sway towards the stance leg, and small tilt
    # (z), obliquity (x: the swing side drops) and rotation (y: the side of
    # the leading leg forward).
    pel_x = params["x0"] + params["speed"] * t + params["pelvis_surge"] * np.sin(2 * two_pi * (phase - 0.05))
    pel_y = params["pelvis_drop"] - params["pelvis_bob"] * np.cos(2 * two_pi * (phase - 0.05))
    pel_z = params["drift_z"] * t + params["pelvis_sway"] * np.sin(two_pi * (phase - 0.05))
    tilt = params["pelvis_tilt"] * np.sin(2 * two_pi * phase)
    obliq = -params["pelvis_obliquity"] * np.sin(two_pi * (phase + 0.1))
    rot = params["pelvis_rotation"] * np.cos(two_pi * phase)
    pel_r = [axis_rotation(EY, rot[i]) @ axis_rotation(EX, obliq[i]) @ axis_rotation(EZ, tilt[i])
             for i in range(len(t))]
    pel_d = np.stack([pel_x, pel_y, pel_z], 1)

    def hip_rotations(side, ph):
        # Hip (Grood & Suntay order z-x-y): flexion about z, ab/adduction about
        # x, axial rotation about y.  Adduction is +x for the right leg and -x
        # for the left; internal rotation is -y for the right leg (+y turns its
        # lateral side forward) and +y for the left.
        sign = 1.0 if side == "R" else -1.0
        flex = params["hip_flex_scale"] * curves["hip_flex"](ph) + params["hip_flex_offset"]
        add = curves["hip_add"](ph) + params["hip_add_offset"]
        introt = curves["hip_rot"](ph) + params["hip_rot_offset"]
        return [axis_rotation(EZ, flex[i]) @ axis_rotation(EX, sign * add[i]) @ axis_rotation(EY, -sign * introt[i])
                for i in range(len(ph))]

    hip = {"R": hip_rotations("R", phase), "L": hip_rotations("L", phase + 0.5)}
    lower = {}
    for s, ph in (("R", phase), ("L", phase + 0.5)):
        lower[s + "KNEE"] = curves["knee_flex"](ph) + params["knee_offset"]
        lower[s + "ANKLE"] = curves["ankle_dorsi"](ph) + params["ankle_offset"]
    return pel_r, pel_d, hip, lower


def guide_residuals(jc, pel_r, pel_d, hip_r):
    """At the guide's frames (given as the 4 entries of the lists): where the
    guide puts the right FH minus where the pelvis carries it, and the
    rotation vector (rad) from the base right hip rotation to the one the
    guide's thigh rotation requires."""
    urp_rth = parse_row(GUIDE_URP_RTH)
    r_urp, d_urp = rotation_deg(urp_rth[:3]), urp_rth[3:]
    res_d, res_r = [], []
    for k, f in enumerate(sorted(GUIDE_DOF_RTH)):
        row = parse_row(GUIDE_DOF_RTH[f])
        r_n = rotation_deg(row[:3]) @ r_urp.T  # Eq. 5
        d_n = -r_n @ d_urp + row[3:]
        fh_target = r_n @ jc["RFH"] + d_n
        res_d.append(fh_target - (pel_r[k] @ jc["RFH"] + pel_d[k]))
        res_r.append(log_map(hip_r[k].T @ pel_r[k].T @ r_n))
    return np.array(res_d), np.array(res_r)


def build(params=PARAMS, correct=True):
    g = upright_skeleton()
    jc = joint_centres(g)
    ax = flexion_axes(g)
    n = FRAMES
    pel_r, pel_d, hip, lower = base_chain(params, np.arange(n))
    corrections = {"pelvis_mm": 0.0, "hip_deg": 0.0}
    if correct:
        guide_frames = sorted(GUIDE_DOF_RTH)
        idx = [f - 1 for f in guide_frames]
        res_d, res_r = guide_residuals(jc, [pel_r[i] for i in idx], pel_d[idx], [hip["R"][i] for i in idx])
        cd = smooth_through(guide_frames, res_d, n)  # pelvis translation, mm
        cr = smooth_through(guide_frames, res_r, n)  # right hip, rotation vector (rad)
        pel_d = pel_d + cd
        hip["R"] = [hip["R"][i] @ rodrigues(cr[i]) for i in range(n)]
        corrections["pelvis_mm"] = float(np.max(np.linalg.norm(cd, axis=1)))
        corrections["hip_deg"] = float(np.max(np.linalg.norm(cr, axis=1)) * 180.0 / math.pi)
        corrections["pelvis_series"] = cd
        corrections["hip_series_deg"] = cr * 180.0 / math.pi

    motions = {s: [] for s in SEGMENTS}
    for i in range(n):
        pelvis = Pose(pel_r[i], pel_d[i])
        motions["IPE"].append(pelvis)
        for s in "RL":
            thigh = pelvis @ about(jc[s + "FH"], hip[s][i])
            knee = axis_rotation(ax[s + "KNEE"], -lower[s + "KNEE"][i])  # flexion turns the shank back
            shank = thigh @ about(jc[s + "KNEE"], knee)
            ankle = axis_rotation(ax[s + "ANKLE"], lower[s + "ANKLE"][i])  # dorsiflexion lifts the toes
            foot = shank @ about(jc[s + "ANKLE"], ankle)
            motions[s + "TH"].append(thigh)
            motions[s + "SH"].append(shank)
            motions[s + "FO"].append(foot)
    return g, jc, motions, corrections


def technical_frames(g):
    """URP rows (6 numbers, rounded as printed) of the 7 segments."""
    anchors = {
        "PELVIS_MID": np.mean([g[k] for k in ("RAS", "LAS", "RPS", "LPS")], axis=0),
        "RSH_MID": 0.5 * (g["RTT"] + 0.5 * (g["RMM"] + g["RLM"])),
        "LSH_MID": 0.5 * (g["LTT"] + 0.5 * (g["LMM"] + g["LLM"])),
        "RFO_MID": np.mean([g[k] for k in CAL_LISTS["RFO"]], axis=0),
        "LFO_MID": np.mean([g[k] for k in CAL_LISTS["LFO"]], axis=0),
        "LTH_MID": 0.5 * (g["LFH"] + 0.5 * (g["LME"] + g["LLE"])),
    }
    urp = {"RTH": GUIDE_URP_RTH}
    for seg, (theta, anchor, offset) in TECHNICAL_FRAMES.items():
        urp[seg] = row_text(list(theta) + list(anchors[anchor] + np.array(offset)))
    return {seg: urp[seg] for seg in SEGMENTS}


def make_text():
    g, jc, motions, corrections = build()
    urp_text = technical_frames(g)
    urp = {s: parse_row(urp_text[s]) for s in SEGMENTS}
    lines = []
    for seg in SEGMENTS:  # CAL, from the printed URP
        r, d = rotation_deg(urp[seg][:3]), urp[seg][3:]
        for name in CAL_LISTS[seg]:
            lines += ["!CAL%s %s" % (name, HEADER_FIELDS), row_text(r.T @ (g[name] - d))]
    for seg in SEGMENTS:
        lines += ["!URP%s %s" % (seg, HEADER_FIELDS), urp_text[seg]]
    max_guide_dev = 0.0
    for seg in SEGMENTS:
        r_urp, d_urp = rotation_deg(urp[seg][:3]), urp[seg][3:]
        lines.append("!DOF%s %s;%d%s" % (seg, HEADER_FIELDS, FRAMES, DOF_TAIL))
        for i, m in enumerate(motions[seg]):
            r_dof = m.r @ r_urp
            d_dof = m.r @ d_urp + m.d
            values = np.concatenate([log_map(r_dof) * 180.0 / math.pi, d_dof])
            if seg == "RTH" and (i + 1) in GUIDE_DOF_RTH:
                guide = GUIDE_DOF_RTH[i + 1]
                max_guide_dev = max(max_guide_dev, float(np.max(np.abs(values - parse_row(guide)))))
                lines.append(guide)
            else:
                lines.append(" " + row_text(values))
    corrections["guide_rows_before_substitution"] = max_guide_dev
    return "\n".join(lines) + "\n", g, jc, corrections


# --------------------------------------------------------------------------
def read_back(text):
    """Minimal PGD reader for the checks: CAL, URP and DOF records."""
    cal, urp, dof, raw_dof = {}, {}, {}, {}
    lines = text.split("\n")
    assert lines[-1] == ""
    lines = lines[:-1]
    i = 0
    while i < len(lines):
        head = lines[i]
        assert head.startswith("!"), head
        tag = head[1:].split(" ")[0].split(";")[0]
        if tag.startswith("CAL"):
            cal[tag[3:]] = parse_row(lines[i + 1])
            i += 2
        elif tag.startswith("URP"):
            urp[tag[3:]] = parse_row(lines[i + 1])
            i += 2
        elif tag.startswith("DOF"):
            count = int(head.split(";")[1])
            block = lines[i + 1 : i + 1 + count]
            raw_dof[tag[3:]] = block
            dof[tag[3:]] = np.array([parse_row(b) for b in block])
            i += 1 + count
        else:
            raise AssertionError("unexpected record " + head)
    return cal, urp, dof, raw_dof


def segment_motion(urp_row, dof_row):
    """Eq. 5 (and Eq. 7-8)."""
    r_urp, d_urp = rotation_deg(urp_row[:3]), urp_row[3:]
    r_n = rotation_deg(dof_row[:3]) @ r_urp.T
    return Pose(r_n, -r_n @ d_urp + dof_row[3:])


def check(text, g, jc):
    results = {}
    # Canonical form.
    assert "\r" not in text and "\n\n" not in text and not text.startswith("\n")
    for line in text.split("\n")[:-1]:
        assert line == line.rstrip(), "trailing blank: %r" % line
        assert "-0.000000" not in line.split() and "  " not in line
        if not line.startswith("!"):
            body = line[1:] if line.startswith(" ") else line
            for field in body.split(" "):
                assert field == fmt(float(field)), field
    cal, urp, dof, raw = read_back(text)
    order = [name for seg in SEGMENTS for name in CAL_LISTS[seg]]
    assert list(cal) == order and list(urp) == SEGMENTS and list(dof) == SEGMENTS
    assert all(dof[s].shape == (FRAMES, 6) for s in SEGMENTS)
    assert text.count("!URPRTH -3 -2\n" + GUIDE_URP_RTH + "\n") == 1
    assert "!DOFRTH -3 -2;174; 0.010; 3.020\n" in text
    # The guide rows, byte for byte.
    for f, row in GUIDE_DOF_RTH.items():
        assert raw["RTH"][f - 1] == row, (f, raw["RTH"][f - 1])
    # Eq. 5 at frame 174.
    m174 = segment_motion(urp["RTH"], dof["RTH"][173])
    results["eq5_174"] = m174.d
    assert np.max(np.abs(m174.d - GUIDE_D_RTHIGH_174)) < 1e-4, m174.d
    # CAL + URP (Eq. 1) give back the upright positions.
    worst = 0.0
    for seg in SEGMENTS:
        r, d = rotation_deg(urp[seg][:3]), urp[seg][3:]
        for name in CAL_LISTS[seg]:
            worst = max(worst, float(np.linalg.norm(r @ cal[name] + d - g[name])))
    results["cal_urp_mm"] = worst
    assert worst < 1e-5, worst
    # Joint centres seen from both neighbouring segments (from the file).
    pairs = [("IPE", "RTH", "RFH"), ("IPE", "LTH", "LFH"), ("RTH", "RSH", "RKNEE"),
             ("LTH", "LSH", "LKNEE"), ("RSH", "RFO", "RANKLE"), ("LSH", "LFO", "LANKLE")]
    gaps = {}
    for a, b, joint in pairs:
        gap = 0.0
        for i in range(FRAMES):
            pa = segment_motion(urp[a], dof[a][i]).apply(jc[joint])
            pb = segment_motion(urp[b], dof[b][i]).apply(jc[joint])
            gap = max(gap, float(np.linalg.norm(pa - pb)))
        gaps[joint] = gap
        assert gap < 1e-3, (joint, gap)
    results["joint_gap_mm"] = gaps
    # Plausibility: pelvis goes forward ~1 m/s, legs stay below the pelvis.
    mp = [segment_motion(urp["IPE"], dof["IPE"][i]) for i in range(FRAMES)]
    speed = (mp[-1].d[0] - mp[0].d[0]) / ((FRAMES - 1) * INTERVAL)
    results["pelvis_speed_mm_s"] = speed
    assert 800.0 < speed < 1300.0
    heights = []
    for s in "RL":
        for i in range(FRAMES):
            foot = segment_motion(urp[s + "FO"], dof[s + "FO"][i])
            heights.append(min(foot.apply(g[s + k])[1] for k in ("CA", "FM", "SM", "VM")))
    results["foot_lowest_y_range"] = (min(heights), max(heights))
    return results


def main():
    text, g, jc, corrections = make_text()
    results = check(text, g, jc)
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    OUTPUT.write_bytes(text.encode("ascii"))
    print("wrote %s (%d lines)" % (OUTPUT.relative_to(REPO), text.count("\n")))
    print("max correction: pelvis translation %.3f mm, right hip rotation %.3f deg"
          % (corrections["pelvis_mm"], corrections["hip_deg"]))
    print("RTH chain vs guide rows before substitution: %.2e" % corrections["guide_rows_before_substitution"])
    print("Eq. 5 frame 174: d = (%.6f, %.6f, %.6f)" % tuple(results["eq5_174"]))
    print("CAL+URP vs upright: %.2e mm" % results["cal_urp_mm"])
    print("joint gaps (mm): " + ", ".join("%s %.1e" % kv for kv in results["joint_gap_mm"].items()))
    print("pelvis mean speed %.1f mm/s; lowest foot landmark y in [%.1f, %.1f] mm"
          % ((results["pelvis_speed_mm_s"],) + results["foot_lowest_y_range"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
