"""`vakhum pgd pose -o poses.npy / .bin` (docs/poses-npy.md) read by numpy's own
np.load and np.fromfile, against the CSV of the same command parsed by
np.loadtxt and against Eq. 5 computed here with scipy from the PGD numbers.
Needs the CLI (VAKHUM) and numpy/scipy, not the Python module."""
import json

import numpy as np
import pytest
from numpy.lib import format as npy_format
from scipy.spatial.transform import Rotation

SEGMENTS = {"IPE": 1300, "RTH": 1300, "LFO": 700}  # frames: more than one block of 512, and a shorter segment


def as_text(values):
    return " ".join(f"{v:.6f}" for v in values)


@pytest.fixture(scope="module")
def trial(tmp_path_factory):
    """A PGD trial of random poses: -> (path, {segment: (urp (6,), rows (n, 6))}), the
    numbers as the file holds them."""
    rng = np.random.default_rng(14)
    urps = {s: np.concatenate([rng.uniform(-40, 40, 3), rng.uniform(-500, 500, 3)]) for s in SEGMENTS}
    dofs = {s: np.column_stack([rng.uniform(-120, 120, (n, 3)), rng.uniform(-1500, 1500, (n, 3))])
            for s, n in SEGMENTS.items()}
    lines = []
    for segment, urp in urps.items():
        lines += [f"!URP{segment} -3 -2", as_text(urp)]
    for segment, rows in dofs.items():
        lines.append(f"!DOF{segment} -3 -2;{len(rows)}; 0.010; 3.020")
        lines += [" " + as_text(row) for row in rows]
    path = tmp_path_factory.mktemp("pose_table") / "trial.pgd"
    path.write_text("\n".join(lines) + "\n")
    parsed = lambda values: np.array([float(v) for v in as_text(values).split()])
    return path, {s: (parsed(urps[s]), np.array([parsed(row) for row in dofs[s]])) for s in SEGMENTS}


def eq5(urp, rows):
    """R_n = R_DOF,n R_URP^T, d_n = -R_n d_URP + d_DOF,n (Eq. 5), rotation vectors in degrees."""
    r_urp = Rotation.from_rotvec(np.radians(urp[:3])).as_matrix()
    r_dof = Rotation.from_rotvec(np.radians(rows[:, :3])).as_matrix()
    r = r_dof @ r_urp.T
    d = -(r @ urp[3:]) + rows[:, 3:]
    return np.concatenate([r.reshape(-1, 9), d], axis=1)


@pytest.fixture(scope="module")
def outputs(trial, cli, tmp_path_factory):
    path, _ = trial
    folder = tmp_path_factory.mktemp("poses")
    written = {}
    for ext in ("csv", "npy", "bin"):
        out = folder / f"poses.{ext}"
        result = cli("pgd", "pose", path, "-o", out, "--json")
        written[ext] = (out, json.loads(result.stdout))
    return written


def test_npy_is_numpy_format_with_one_field_per_segment(outputs):
    out, summary = outputs["npy"]
    assert summary["segments"] == list(SEGMENTS)
    with open(out, "rb") as f:
        assert npy_format.read_magic(f) == (1, 0)
        shape, fortran, dtype = npy_format.read_array_header_1_0(f)
        assert f.tell() % 64 == 0  # the data is aligned as numpy aligns it
    poses = np.load(out)  # numpy's own reader, allow_pickle=False
    assert (shape, fortran) == ((max(SEGMENTS.values()),), False)
    assert dtype.names == tuple(SEGMENTS) and poses.dtype == dtype
    assert all(dtype[name] == np.dtype(("<f8", (12,))) for name in dtype.names)


def test_npy_equals_eq5_computed_with_scipy(outputs, trial):
    _, records = trial
    poses = np.load(outputs["npy"][0])
    for segment, (urp, rows) in records.items():
        frames = len(rows)
        np.testing.assert_allclose(poses[segment][:frames], eq5(urp, rows), rtol=0, atol=1e-9)
        assert np.isnan(poses[segment][frames:]).all()  # no CSV row there either


def test_npy_equals_the_csv_parsed_by_numpy(outputs):
    poses = np.load(outputs["npy"][0])
    csv = outputs["csv"][0]
    numbers = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=[0, 1] + list(range(3, 15)))
    names = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=[2], dtype=str)
    assert len(numbers) == sum(SEGMENTS.values())
    for segment, frames in SEGMENTS.items():
        rows = numbers[names == segment]
        np.testing.assert_array_equal(rows[:, 0], np.arange(1, frames + 1))
        np.testing.assert_allclose(rows[:, 1], np.arange(frames) * 0.010, atol=5e-7)
        want = poses[segment][:frames]
        assert np.abs(rows[:, 2:11] - want[:, :9]).max() <= 5e-10 + 1e-15  # r: 9 decimals
        assert np.abs(rows[:, 11:] - want[:, 9:]).max() <= 5e-7 + 1e-12  # d: 6 decimals (mm)


def test_bin_is_the_npy_data_without_its_header(outputs):
    poses = np.load(outputs["npy"][0])
    raw = np.fromfile(outputs["bin"][0], dtype="<f8")
    assert outputs["bin"][1]["segments"] == list(SEGMENTS)
    np.testing.assert_array_equal(raw.reshape(len(poses), len(SEGMENTS), 12),
                                  poses.view("<f8").reshape(len(poses), len(SEGMENTS), 12))


def test_segment_order_and_selection(trial, cli, tmp_path):
    path, records = trial
    out = tmp_path / "two.npy"
    cli("pgd", "pose", path, "--segment", "LFO,IPE", "-o", out)
    poses = np.load(out)
    assert poses.dtype.names == ("LFO", "IPE")
    urp, rows = records["IPE"]
    np.testing.assert_allclose(poses["IPE"], eq5(urp, rows), rtol=0, atol=1e-9)


def test_refusals_leave_no_file(trial, cli, tmp_path):
    path, _ = trial
    for args in (["--segment", "RTH,RTH", "-o", tmp_path / "twice.npy"], ["-o", tmp_path / "poses.txt"]):
        result = cli("pgd", "pose", path, *args, check=False)
        assert result.returncode == 2, result.stderr
        assert "vakhum: error:" in result.stderr
    assert list(tmp_path.iterdir()) == []
