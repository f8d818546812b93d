"""Chapter VI from Python against the guide's §6.2-6.3 example, the CLI's CSV
tables for the same trial, and Eq. 4-5 written again with scipy."""
import csv
import gzip

import numpy as np
import pytest
from scipy.signal import butter, filtfilt
from scipy.spatial.transform import Rotation

import vakhum
from conftest import SOURCE_DIR, guide_quantities

EXAMPLE = SOURCE_DIR / "data" / "example" / "vakhum_example-walking.pgd"


@pytest.fixture(scope="module")
def trial():
    return vakhum.read_pgd(EXAMPLE)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_guide_example_6_2_6_3(trial, data_dir):
    g = guide_quantities(data_dir, "guide_example_6_2_6_3")
    R, d = trial.poses("RTH")
    assert R.shape == (174, 3, 3) and d.shape == (174, 3)
    tolerance, printed = g["R_rthigh174"]
    np.testing.assert_allclose(R[173], np.reshape(printed, (3, 3)), atol=max(tolerance, 1e-4))
    np.testing.assert_allclose(d[173], g["d_rthigh174"][1], atol=1e-4)
    np.testing.assert_allclose(trial.dof("RTH")[173], g["DOFRTH.174"][1], atol=0)
    np.testing.assert_allclose(trial.urp("RTH"), g["URPRTH"][1], atol=0)
    assert trial.interval("RTH") == pytest.approx(0.010)


def test_poses_are_eq5_from_the_dof_rows(trial):
    # Eq. 5 from the file's numbers with scipy: R_n = R_DOF,n R_URP^T, d_n = -R_n d_URP + d_DOF,n.
    for segment in trial.segments:
        dof, urp = trial.dof(segment), trial.urp(segment)
        R_dof = Rotation.from_rotvec(np.radians(dof[:, :3])).as_matrix()
        R_urp = Rotation.from_rotvec(np.radians(urp[:3])).as_matrix()
        R_n = R_dof @ R_urp.T
        d_n = -np.einsum("nij,j->ni", R_n, urp[3:]) + dof[:, 3:]
        R, d = trial.poses(segment)
        np.testing.assert_allclose(R, R_n, atol=1e-12)
        np.testing.assert_allclose(d, d_n, atol=1e-9)
        R_t, d_t = trial.technical_poses(segment)
        np.testing.assert_allclose(R_t, R_dof, atol=1e-12)
        np.testing.assert_array_equal(d_t, dof[:, 3:])


def test_poses_equal_the_clis_csv(trial, cli, tmp_path):
    cli("pgd", "pose", EXAMPLE, "-o", tmp_path / "poses.csv")
    rows = read_csv(tmp_path / "poses.csv")
    assert len(rows) == sum(trial.frame_count(s) for s in trial.segments)
    for segment in trial.segments:
        R, d = trial.poses(segment)
        mine = [r for r in rows if r["segment"] == segment]
        table = np.array([[float(r[f"r{i}{j}"]) for i in (1, 2, 3) for j in (1, 2, 3)] for r in mine])
        np.testing.assert_allclose(R.reshape(-1, 9), table, atol=5e-10)  # the CSV prints 9 decimals
        np.testing.assert_allclose(d, [[float(r["dx"]), float(r["dy"]), float(r["dz"])] for r in mine], atol=5e-7)
        assert [int(r["frame"]) for r in mine] == list(range(1, trial.frame_count(segment) + 1))


def test_poses_share_one_buffer_without_copy(trial):
    R, d = trial.poses("RTH")
    assert R.base is not None and R.base is d.base
    assert np.shares_memory(R, d) is False  # interleaved, never overlapping
    assert R.flags.owndata is False and d.flags.owndata is False


def test_dof_is_a_view_of_the_trial(tmp_path):
    trial = vakhum.read_pgd(EXAMPLE)
    dof = trial.dof("RSH")
    assert dof.base is trial
    assert np.shares_memory(dof, trial.dof("RSH"))
    dof[0, 3] += 1000.0  # move the shank 1 m at frame 1: written back by write_pgd
    vakhum.write_pgd(trial, tmp_path / "moved.pgd")
    assert vakhum.read_pgd(tmp_path / "moved.pgd").dof("RSH")[0, 3] == pytest.approx(dof[0, 3])
    del trial
    assert dof[0, 3] > 900  # the view keeps the trial alive


def test_write_is_the_clis_canonical_format(trial, cli, tmp_path):
    cli("pgd", "format", EXAMPLE, "-o", tmp_path / "cli.pgd")
    vakhum.write_pgd(trial, tmp_path / "python.pgd")
    assert (tmp_path / "python.pgd").read_bytes() == (tmp_path / "cli.pgd").read_bytes()
    assert vakhum.format_pgd(trial) == (tmp_path / "cli.pgd").read_text()
    again = vakhum.parse_pgd(vakhum.format_pgd(trial))
    for segment in trial.segments:
        np.testing.assert_array_equal(again.dof(segment), trial.dof(segment))


def test_reads_gzip_and_zip_members(trial, tmp_path):
    import zipfile
    (tmp_path / "t.pgd.gz").write_bytes(gzip.compress(EXAMPLE.read_bytes()))
    with zipfile.ZipFile(tmp_path / "trials.zip", "w", zipfile.ZIP_DEFLATED) as z:
        z.write(EXAMPLE, "raw/walking.pgd")
    for path in (tmp_path / "t.pgd.gz", tmp_path / "trials.zip" / "raw" / "walking.pgd"):
        np.testing.assert_array_equal(vakhum.read_pgd(path).dof("LFO"), trial.dof("LFO"))


def test_example_trial_is_the_bundled_file(trial):
    example = vakhum.example_trial()
    assert example.segments == trial.segments == list(vakhum.segment_codes)
    np.testing.assert_array_equal(example.dof("IPE"), trial.dof("IPE"))


def test_simulate_equals_the_clis_csv(trial, cli, tmp_path):
    cli("pgd", "simulate", EXAMPLE, "-o", tmp_path / "landmarks.csv")
    rows = read_csv(tmp_path / "landmarks.csv")
    paths = trial.simulate()
    assert sorted(paths) == sorted({r["landmark"] for r in rows})
    for name, path in paths.items():
        mine = np.array([[float(r["x"]), float(r["y"]), float(r["z"])] for r in rows if r["landmark"] == name])
        np.testing.assert_allclose(path, mine, atol=5e-7)  # 6 decimals in the CSV


def test_simulate_is_eq1_then_eq4(trial):
    paths = trial.simulate(subset=True)
    names, reference = trial.reference_posture("RTH", subset=True)
    names_technical, technical = trial.anatomical_segment("RTH", subset=True)
    assert names == names_technical and len(names) == 4
    T = trial.reference_pose("RTH")
    np.testing.assert_allclose(reference, technical @ T[:3, :3].T + T[:3, 3], atol=1e-9)  # Eq. 1
    np.testing.assert_allclose(technical, [trial.landmarks[n] for n in names], atol=0)
    R, d = trial.poses("RTH")
    for k, name in enumerate(names):
        np.testing.assert_allclose(paths[name], np.einsum("nij,j->ni", R, reference[k]) + d, atol=1e-9)  # Eq. 4


def test_joint_angles_equal_the_clis_csv(trial, cli, tmp_path):
    cli("pgd", "angles", EXAMPLE, "--side", "both", "-o", tmp_path / "angles.csv")
    rows = read_csv(tmp_path / "angles.csv")
    angles = vakhum.joint_angles(trial)
    assert sorted(angles) == sorted(f"{s}_{j}" for s in ("right", "left") for j in ("hip", "knee", "ankle"))
    for key, values in angles.items():
        side, joint = key.split("_")
        mine = [[float(r[c]) for c in ("flexion", "adduction", "rotation")]
                for r in rows if r["side"] == side and r["joint"] == joint]
        np.testing.assert_allclose(values, mine, atol=5e-7)
    assert list(vakhum.joint_angles(trial, sides=["left"])) == ["left_ankle", "left_hip", "left_knee"]
    with pytest.raises(ValueError, match="unknown side"):
        vakhum.joint_angles(trial, sides=["middle"])


def test_smooth_trial_is_scipys_filtfilt(trial):
    smooth = vakhum.smooth_trial(trial, 6.0)
    b, a = butter(2, 6.0 / (0.5 / trial.interval("RTH")))
    np.testing.assert_allclose(smooth.dof("RTH")[:, 3:], filtfilt(b, a, trial.dof("RTH")[:, 3:], axis=0), atol=1e-9)


def test_segment_rules():
    assert vakhum.segment_of_landmark("RFH") == "RTH"
    assert vakhum.segment_of_landmark("RP1") == ""
    assert vakhum.segment_of_landmark("RP1", {"RP1": "RTH"}) == "RTH"
    assert vakhum.segment_name("IPE") == "pelvis"


def test_a_trial_built_in_python_is_the_same_trial(trial, cli, tmp_path):
    built = vakhum.Trial()
    for segment in reversed(trial.segments):  # out of order: the file still has CAL, URP, DOF
        built.set_dof(segment, trial.dof(segment), trial.interval(segment))
        built.set_urp(segment, trial.urp(segment))
    for name, position in trial.landmarks.items():
        built.set_landmark(name, position)
    vakhum.write_pgd(built, tmp_path / "built.pgd")
    cli("pgd", "pose", tmp_path / "built.pgd", "--segment", "RTH", "-o", tmp_path / "built.csv")
    cli("pgd", "pose", EXAMPLE, "--segment", "RTH", "-o", tmp_path / "example.csv")
    assert (tmp_path / "built.csv").read_bytes() == (tmp_path / "example.csv").read_bytes()
    view = built.dof("RTH")
    built.set_dof("RTH", np.zeros_like(view), 0.01)
    assert not view.any()  # replaced in the same buffer: the view sees it
    with pytest.raises(ValueError, match="frame count cannot change"):
        built.set_dof("RTH", np.zeros((3, 6)), 0.01)
    with pytest.raises(vakhum.InputError, match="positive"):
        built.set_dof("LXX", np.zeros((3, 6)), 0.0)
