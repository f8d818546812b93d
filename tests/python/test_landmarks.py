"""Chapter VII from Python: the guide's Tables 4, 6, 7, 8 typed into tests/data
(read here again with csv), Eq. 10-12 with the §7.3 recipes written again in
numpy and scipy, and the CLI's outputs (`vakhum landmarks frames --json`,
`reframe`, `reorder`) for the same tables. Tolerances are those of
tests/landmarks/*.tests.cpp: Table 7 to 0.002 mm, Table 8 to 0.02 mm (its
foot status-2 rows to 0.005 mm)."""
import csv
import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import vakhum


def typed_rows(path):
    """tests/data/tableN.tsv with Python's csv: N -> (name, body, status or None, xyz)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return {int(r["N"]): (r["Name"], int(r["B"]), int(r["S"]) if "S" in r else None,
                          np.array([float(r["X"]), float(r["Y"]), float(r["Z"])])) for r in rows}


@pytest.fixture(scope="module")
def tables(data_dir):
    return {n: vakhum.read_landmark_table(data_dir / f"table{n}.tsv") for n in (4, 6, 7, 8)}


@pytest.mark.parametrize("number", [4, 6, 7, 8])
def test_tables_read_as_an_independent_reader_reads_them(tables, data_dir, number):
    table, typed = tables[number], typed_rows(data_dir / f"table{number}.tsv")
    assert len(table) == len(typed)
    assert list(table.numbers) == sorted(typed)
    assert table.names == [typed[n][0] for n in sorted(typed)]
    assert list(table.bodies) == [typed[n][1] for n in sorted(typed)]
    assert table.has_status == (number in (4, 8))
    if table.has_status:
        assert list(table.statuses) == [typed[n][2] for n in sorted(typed)]
    else:
        assert table.statuses is None
    np.testing.assert_array_equal(table.positions, [typed[n][3] for n in sorted(typed)])
    assert table.distinct_bodies == sorted({typed[n][1] for n in typed})


def test_positions_are_a_view_of_the_table(tables):
    table = vakhum.parse_landmark_table(vakhum.format_landmark_table(tables[6]))
    positions = table.positions
    assert positions.shape == (78, 3) and positions.base is table and not positions.flags.c_contiguous
    assert table.numbers.base is table and table.bodies.base is table
    positions[0] = [1.5, 2.5, 3.5]  # RAS, body 1
    np.testing.assert_array_equal(table.position("RAS", 1), [1.5, 2.5, 3.5])
    assert vakhum.format_landmark_table(table).splitlines()[1] == "1\tRAS\t1\t1.5\t2.5\t3.5"
    assert table.position("RAS", 2) is None


def test_table_6_reframed_gives_table_7(tables):
    ours, printed = vakhum.reframe_landmarks(tables[6]), tables[7]
    assert ours.names == printed.names and list(ours.bodies) == list(printed.bodies)
    assert np.abs(ours.positions - printed.positions).max() < 0.002


# The §7.3 recipes (docs/landmark-tables.md), virtual palpation: P1..P5, origin, Rot+.
def rot(axis, degrees):
    return Rotation.from_euler(axis, degrees, degrees=True).as_matrix()


RECIPES = [  # segment, body, P1..P5, origin, Rot+
    ("IPELVI", 1, ["RAS", "LAS", "MSA", "RAS", "LAS"], "mid RAS LAS", rot("z", -90)),
    ("RTHIGH", 2, ["RLE", "RME", "RFH", "RMI", "RFH"], "RMI", rot("x", -90)),
    ("RSHANK", 3, ["RLM", "RMM", "RHF", "RMI", "RTT"], "RMI", rot("x", -90)),
    ("RFOOT_", 4, ["RVM", "RFM", "RCA", "RSM", "RCA"], "RCA", rot("x", -90) @ rot("z", -90)),
    ("RPATEL", 5, ["RP1", "RP2", "RP3", "PO", "RP3"], "PO", rot("x", -90)),
    ("LTHIGH", 6, ["LME", "LLE", "LFH", "LMI", "LFH"], "LMI", rot("x", -90)),
    ("LSHANK", 7, ["LMM", "LLM", "LHF", "LMI", "LTT"], "LMI", rot("x", -90)),
    ("LFOOT_", 8, ["LFM", "LVM", "LCA", "LSM", "LCA"], "LCA", rot("x", -90) @ rot("z", -90)),
    ("LPATEL", 9, ["LP1", "LP2", "LP3", "PO", "LP3"], "PO", rot("x", -90)),
]
MIDPOINTS = {"MSA": ("RPS", "LPS"), "RMI2": ("RME", "RLE"), "LMI6": ("LME", "LLE"), "RMI3": ("RMM", "RLM"),
             "LMI7": ("LMM", "LLM"), "PO5": ("RP1", "RP2"), "PO9": ("LP1", "LP2")}


def point(rows, name, body):
    """A landmark of the body from the typed table; §7.3's midpoints where it has no row."""
    found = [xyz for n, (acronym, b, _, xyz) in rows.items() if acronym == name and b == body]
    if found:
        return found[0]
    if name.startswith("mid "):
        _, a, b = name.split()
        return (point(rows, a, body) + point(rows, b, body)) / 2
    a, b = MIDPOINTS.get(name, None) or MIDPOINTS[name + str(body)]
    return (point(rows, a, body) + point(rows, b, body)) / 2


def unit(v):
    return v / np.linalg.norm(v)


def eq_10_12(p, plus):
    x = unit(np.cross(unit(p[1] - p[0]), unit(p[2] - p[1])))  # Eq. 10
    y = unit(np.cross(x, unit(p[4] - p[3])))                    # Eq. 11
    return np.column_stack([x, y, np.cross(x, y)]) @ plus       # Eq. 12


def test_frames_are_eq_10_to_12_recomputed_in_numpy(tables, data_dir):
    rows = typed_rows(data_dir / "table6.tsv")
    frames = vakhum.anatomical_frames(tables[6])
    assert [(f.segment, f.body) for f in frames] == [(r[0], r[1]) for r in RECIPES]
    for frame, (segment, body, names, origin, plus) in zip(frames, RECIPES):
        p = [point(rows, name, body) for name in names]
        expected = eq_10_12(p, plus)
        np.testing.assert_allclose(frame.rotation, expected, atol=1e-12, err_msg=segment)
        np.testing.assert_allclose(frame.origin, point(rows, origin, body), atol=1e-12, err_msg=segment)
        np.testing.assert_allclose(frame.matrix[:3, :3], expected, atol=1e-12)
        np.testing.assert_array_equal(frame.matrix[:3, 3], frame.origin)
        np.testing.assert_array_equal(frame.matrix[3], [0, 0, 0, 1])
        assert frame.rotation.base is frame and frame.origin.base is frame
        np.testing.assert_allclose(vakhum.anatomical_rotation(np.array(p), plus), expected, atol=1e-12)
    # p_AF = Rot_AF^T (p - origin) with the numpy frames gives Table 7 too.
    printed = typed_rows(data_dir / "table7.tsv")
    for n, (name, body, _, xyz) in rows.items():
        segment, _, names, origin, plus = RECIPES[body - 1]
        r = eq_10_12([point(rows, m, body) for m in names], plus)
        assert np.abs(r.T @ (xyz - point(rows, origin, body)) - printed[n][3]).max() < 0.002, name


def test_anatomical_rotation_on_random_points_is_proper_orthogonal():
    p = np.random.default_rng(12).normal(size=(5, 3)) * 100
    r = vakhum.anatomical_rotation(p)
    np.testing.assert_allclose(r, eq_10_12(p, np.eye(3)), atol=1e-12)
    np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
    assert np.linalg.det(r) == pytest.approx(1.0)
    with pytest.raises(vakhum.InputError):
        vakhum.anatomical_rotation(np.zeros((5, 3)))
    with pytest.raises(ValueError):
        vakhum.anatomical_rotation(np.zeros((4, 3)))


def test_table_7_reordered_with_table_6_gives_table_8(tables):
    ours, printed = vakhum.reorder_to_manual_layout(tables[7], tables[6]), tables[8]
    assert ours.names == printed.names and list(ours.numbers) == list(printed.numbers)
    assert list(ours.bodies) == list(printed.bodies) and list(ours.statuses) == list(printed.statuses)
    error = dict(zip(printed.numbers.tolist(), np.abs(ours.positions - printed.positions).max(axis=1)))
    shank_neighbours = {32, 33, 34, 64, 65, 66}  # the thigh's ME, LE in the shank frame: a few mm off (ERRATA)
    assert max(e for n, e in error.items() if n not in shank_neighbours) < 0.02
    assert max(error[n] for n in (43, 44, 45, 75, 76, 77)) < 0.005  # the feet's MM, LM and their MI
    assert max(np.linalg.norm(ours.positions[n - 1] - printed.positions[n - 1]) for n in shank_neighbours) < 5.0
    without = vakhum.reorder_to_manual_layout(tables[7])
    assert set(without.numbers) == set(printed.numbers[printed.statuses != 2]) - {34, 45, 66, 77}


def test_frames_reframe_and_reorder_equal_the_clis(tables, cli, data_dir, tmp_path):
    for number, protocol in [(6, "virtual"), (4, "manual")]:
        path = data_dir / f"table{number}.tsv"
        printed = json.loads(cli("landmarks", "frames", path, "--json").stdout)
        assert printed["protocol"] == protocol == vakhum.infer_protocol(tables[number])
        frames = vakhum.anatomical_frames(tables[number], protocol)
        assert len(frames) == len(printed["frames"])
        for frame, theirs in zip(frames, printed["frames"]):
            assert (frame.segment, frame.description, frame.body) == (theirs["segment"], theirs["description"],
                                                                      theirs["body"])
            np.testing.assert_array_equal(frame.origin, theirs["origin"])
            np.testing.assert_array_equal(frame.rotation, np.column_stack([theirs["x"], theirs["y"], theirs["z"]]))
        assert vakhum.format_landmark_table(vakhum.reframe_landmarks(tables[number])) == \
            cli("landmarks", "reframe", path).stdout
        ours = vakhum.reframe_landmarks(tables[number], vakhum.anatomical_frames(tables[number]))
        assert vakhum.format_landmark_table(ours) == cli("landmarks", "reframe", path).stdout
    cli("landmarks", "reorder", data_dir / "table7.tsv", "--global", data_dir / "table6.tsv", "-o", tmp_path / "t8.tsv")
    ours = vakhum.reorder_to_manual_layout(tables[7], global_table=tables[6])
    assert vakhum.format_landmark_table(ours) == (tmp_path / "t8.tsv").read_text()
    assert vakhum.format_landmark_table(vakhum.reorder_to_manual_layout(tables[7])) == \
        cli("landmarks", "reorder", data_dir / "table7.tsv").stdout


def test_write_and_read_back_byte_for_byte(tables, tmp_path):
    for number, table in tables.items():
        vakhum.write_landmark_table(table, tmp_path / f"t{number}.tsv")
        text = (tmp_path / f"t{number}.tsv").read_text()
        assert text == vakhum.format_landmark_table(table)
        again = vakhum.read_landmark_table(tmp_path / f"t{number}.tsv")
        np.testing.assert_array_equal(again.positions, table.positions)


def test_frames_of_the_tables_and_the_errors(tables, tmp_path):
    assert vakhum.landmark_table_frame(tables[6])[0] == "global"
    assert vakhum.landmark_table_frame(tables[4])[0] == "global"
    assert vakhum.landmark_table_frame(tables[7])[0] == "anatomical"
    assert vakhum.landmark_table_frame(tables[8])[0] == "anatomical"
    with pytest.raises(vakhum.InputError, match="global frame"):
        vakhum.reorder_to_manual_layout(tables[6])  # a Table 6 given as the table in anatomical frames
    with pytest.raises(ValueError, match="protocol"):
        vakhum.anatomical_frames(tables[6], "palpated")
    (tmp_path / "bad.tsv").write_text("N\tName\tB\tX\tY\tZ\n1\tRAS\t1\t1\t2\n")
    with pytest.raises(vakhum.ParseError) as error:
        vakhum.read_landmark_table(tmp_path / "bad.tsv")
    assert error.value.line == 2 and "bad.tsv:2" in str(error.value)
    with pytest.raises(FileNotFoundError):
        vakhum.read_landmark_table(tmp_path / "none.tsv")
