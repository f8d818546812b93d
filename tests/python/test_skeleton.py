"""Chapter V and the simulation writers from Python: the fiducial alignment
against a Kabsch fit with scipy and the synthetic subject's truth, alignment
files parsed here and written by the CLI, Eq. 9 against the guide's §6.4
example and Table 3 with scipy's rotation vectors, registered bones against
the STL files read with numpy, the glTF parsed here (metres), the VRML, X3D,
glTF and skeleton VRML against the CLI's files byte for byte, the bake
against Eq. 4 from the trial's poses."""
import json
import struct
import zipfile

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import vakhum
from conftest import guide_quantities


@pytest.fixture(scope="module")
def truth(tree):
    return json.loads((tree / "DOC" / "truth.json").read_text())


@pytest.fixture(scope="module")
def trial_path(tree):
    return tree / "DATA" / "vakhum_pgd_invivo" / "subj901_pgd_invivo.zip" / "vakhum_subj901walking.pgd"


@pytest.fixture(scope="module")
def bones(tree):
    stl = tree / "DATA" / "vakhum_stl"
    return [stl / "subj901_femur_r_small.zip" / "femur_r.stl", stl / "subj901_tibia_r_small.zip" / "tibia_r.stl"]


@pytest.fixture(scope="module")
def registration(truth, tmp_path_factory):
    """The subject's Table 3 rows (its truth) as the TSV of docs/registration-table.md."""
    path = tmp_path_factory.mktemp("skeleton") / "table3.tsv"
    rows = ["subject\tsegment\ttx\tty\ttz\tdx\tdy\tdz"]
    for entry in truth["registration"]:
        rows.append("\t".join([truth["subject"], entry["segment"], *map(repr, entry["theta_deg"]), *map(repr, entry["d_mm"])]))
    path.write_text("\n".join(rows) + "\n")
    return path


def stl_triangles(member):
    """A binary STL inside a zip (archive.zip/member) read with numpy: (m, 3, 3) float64."""
    with zipfile.ZipFile(member.parent) as archive:
        data = archive.read(member.name)
    count = struct.unpack_from("<I", data, 80)[0]
    records = np.frombuffer(data, np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), count, 84)
    return records["v"].astype(float)


def kabsch(low, up):
    """The least-squares rotation and translation up = R low + d with scipy."""
    rotation, _ = Rotation.align_vectors(up - up.mean(axis=0), low - low.mean(axis=0))
    R = rotation.as_matrix()
    return R, up.mean(axis=0) - R @ low.mean(axis=0)


def test_fiducial_alignment_is_the_kabsch_fit():
    rng = np.random.default_rng(3)
    low = rng.uniform(-150, 150, (7, 3))
    R = Rotation.from_rotvec([0.1, -0.2, 0.15]).as_matrix()
    d = np.array([12.0, -30.0, 400.0])
    up = low @ R.T + d + rng.normal(0, 0.05, low.shape)
    order = rng.permutation(7)
    up_listed = np.vstack([up[order], [[500.0, 500.0, 500.0]]])  # shuffled, with a ball the lower dataset lacks
    fit = vakhum.align_fiducials(low, up_listed)
    R_k, d_k = kabsch(low, up)
    np.testing.assert_allclose(fit.matrix[:3, :3], R_k, atol=1e-9)
    np.testing.assert_allclose(fit.matrix[:3, 3], d_k, atol=1e-7)
    assert fit.unmatched_low == [] and fit.unmatched_up == [7]
    np.testing.assert_array_equal(fit.pairs[:, 1], np.argsort(order)[fit.pairs[:, 0]])
    residuals = np.linalg.norm(low[fit.pairs[:, 0]] @ R_k.T + d_k - up_listed[fit.pairs[:, 1]], axis=1)
    np.testing.assert_allclose(fit.residuals, residuals, atol=1e-9)
    assert fit.rms == pytest.approx(np.sqrt(np.mean(residuals**2)))


def ball_centres(truth, dataset):
    return np.array([f[f"dataset{dataset}"] for f in truth["fiducials"] if f.get(f"dataset{dataset}")])


def test_fiducial_alignment_finds_the_subjects_truth(truth, tmp_path, cli):
    up_number = next(d for d in truth["ct"] if d["name"] == "up")["dataset"]
    low_number = next(d for d in truth["ct"] if d["name"] == "low")["dataset"]
    up, low = ball_centres(truth, up_number), ball_centres(truth, low_number)
    fit = vakhum.align_fiducials([vakhum.Fiducial(i + 1, c) for i, c in enumerate(low)], up)
    np.testing.assert_allclose(fit.matrix, truth["low_to_up"]["matrix"], atol=1e-9)
    # The same through the CLI: fiducial tables written here, `skeleton align`, the file read back.
    vakhum.write_fiducial_table([vakhum.Fiducial(i + 1, c) for i, c in enumerate(up)], tmp_path / "up.tsv")
    vakhum.write_fiducial_table([vakhum.Fiducial(i + 1, c) for i, c in enumerate(low)], tmp_path / "low.tsv")
    cli("skeleton", "align", "--up", tmp_path / "up.tsv", "--low", tmp_path / "low.tsv", "-o", tmp_path / "cli.txt")
    # The tables hold centres to 1e-6 mm: the fit on what they hold, as the CLI reads them.
    rounded = vakhum.align_fiducials(vakhum.read_fiducial_table(tmp_path / "low.tsv"),
                                     vakhum.read_fiducial_table(tmp_path / "up.tsv"))
    np.testing.assert_allclose(rounded.matrix, fit.matrix, atol=1e-5)
    vakhum.write_alignment(rounded.alignment, tmp_path / "mine.txt")
    assert (tmp_path / "mine.txt").read_bytes() == (tmp_path / "cli.txt").read_bytes()


def parse_alignment_here(text):
    """docs/alignment-format.md: comments, `from LOW to UP`, 3 or 4 rows of 4 numbers."""
    frames, rows = ("low", "up"), []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line.startswith("from "):
            words = line.split()
            frames = (words[1], words[3])
        elif line:
            rows.append([float(x) for x in line.split()])
    return frames, np.array(rows if len(rows) == 4 else rows + [[0, 0, 0, 1]])


def test_alignment_files(tmp_path):
    C = np.eye(4)
    C[:3, :3] = Rotation.from_rotvec([0.3, 0.1, -0.7]).as_matrix()
    C[:3, 3] = [1 / 3, -2e-7, 512.25]
    vakhum.write_alignment(vakhum.Alignment(C, "s6_low", "s6_up"), tmp_path / "c.txt")
    frames, matrix = parse_alignment_here((tmp_path / "c.txt").read_text())
    assert frames == ("s6_low", "s6_up")
    np.testing.assert_array_equal(matrix, C)  # shortest text that reads back exactly
    read = vakhum.read_alignment(tmp_path / "c.txt")
    np.testing.assert_array_equal(read.matrix, C)
    assert read.source.endswith("c.txt") and read.rigidity[2]
    inverse = vakhum.inverse_alignment(read)
    np.testing.assert_allclose(inverse.matrix, np.linalg.inv(C), atol=1e-12)
    assert (inverse.from_frame, inverse.to_frame) == ("s6_up", "s6_low")
    assert vakhum.parse_alignment(vakhum.format_alignment(read)).from_frame == "s6_low"
    with pytest.raises(vakhum.ParseError) as error:
        vakhum.parse_alignment("1 0 0\n", "bad.txt")
    assert error.value.file == "bad.txt" and error.value.line == 1
    points = np.array([[1.0, 2.0, 3.0], [-4.0, 0.5, 9.0], [0.0, 0.0, 0.0]])
    np.testing.assert_allclose(vakhum.align_mesh(points, C), points @ C[:3, :3].T + C[:3, 3], atol=1e-12)
    mirror = np.diag([-1.0, 1.0, 1.0, 1.0])
    moved, faces = vakhum.align_mesh(points, mirror, faces=[[0, 1, 2]])
    np.testing.assert_array_equal(moved, points * [-1, 1, 1])
    assert sorted(faces[0]) == [0, 1, 2] and list(faces[0]) != [0, 1, 2]  # reversed: still outward


def test_eq9_is_the_guides_example(data_dir):
    g = guide_quantities(data_dir, "guide_example_6_4")
    table = vakhum.read_registration_table(data_dir / "table3.tsv")
    subject = f"subject{int(g['subject'][1][0]):03d}"
    row = table.find(subject, "Pelvis")
    np.testing.assert_array_equal(row.theta, g["theta_CT_deg"][1])
    np.testing.assert_array_equal(row.translation, g["d_CT"][1])
    eq9 = vakhum.ct_to_kinematics(table, subject, "pelvis")
    tolerance, R = g["R_CT"]
    np.testing.assert_allclose(eq9[:3, :3], np.reshape(R, (3, 3)), atol=tolerance, rtol=0)
    np.testing.assert_array_equal(eq9[:3, 3], g["d_CT"][1])
    np.testing.assert_array_equal(eq9[3], [0, 0, 0, 1])


def test_eq9_for_every_row_of_table3(data_dir):
    table = vakhum.read_registration_table(data_dir / "table3.tsv")
    lines = [l.split("\t") for l in (data_dir / "table3.tsv").read_text().splitlines() if l and not l.startswith("#")]
    assert len(table.entries) == len(lines) - 1
    assert table.subjects == list(dict.fromkeys(l[0] for l in lines[1:]))
    for fields, entry in zip(lines[1:], table.entries):
        theta, d = np.array(fields[2:5], float), np.array(fields[5:8], float)
        np.testing.assert_array_equal(entry.theta, theta)
        eq9 = vakhum.ct_to_kinematics(table, entry.subject, entry.segment)
        np.testing.assert_allclose(eq9[:3, :3], Rotation.from_rotvec(np.radians(theta)).as_matrix(), atol=1e-14)
        np.testing.assert_array_equal(eq9[:3, 3], d)
    with pytest.raises(vakhum.InputError, match="no row"):
        vakhum.ct_to_kinematics(table, "subject999", "pelvis")
    again = vakhum.parse_registration_table(vakhum.format_registration_table_tsv(table))
    assert [(e.subject, e.segment) for e in again.entries] == [(e.subject, e.segment) for e in table.entries]


def test_registered_bones_are_eq9_of_the_stl(registration, bones):
    table = vakhum.read_registration_table(registration)
    posed = vakhum.register_bones(table, bones)
    assert [(b.name, b.segment) for b in posed] == [("femur_r", "RTH"), ("tibia_r", "RSH")]
    for bone, file, segment in zip(posed, bones, ["right_thigh", "right_shank"]):
        eq9 = vakhum.ct_to_kinematics(table, "subject901", segment)
        expected = stl_triangles(file) @ eq9[:3, :3].T + eq9[:3, 3]
        np.testing.assert_allclose(bone.vertices[bone.faces], expected, atol=1e-9)
        assert bone.vertices.base is bone and bone.faces.dtype == np.uint32


def read_glb(path):
    data = path.read_bytes()
    magic, version, length = struct.unpack_from("<4sII", data)
    assert magic == b"glTF" and version == 2 and length == len(data)
    json_length, json_type = struct.unpack_from("<I4s", data, 12)
    assert json_type == b"JSON"
    gltf = json.loads(data[20:20 + json_length])
    bin_length, bin_type = struct.unpack_from("<I4s", data, 20 + json_length)
    assert bin_type == b"BIN\x00"
    return gltf, data[28 + json_length:28 + json_length + bin_length]


def accessor_array(gltf, binary, index):
    accessor = gltf["accessors"][index]
    view = gltf["bufferViews"][accessor["bufferView"]]
    dtype = {5126: "<f4", 5125: "<u4"}[accessor["componentType"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[accessor["type"]]
    start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    return np.frombuffer(binary, dtype, accessor["count"] * width, start).reshape(accessor["count"], width)


def test_gltf_animation_in_metres(trial_path, registration, bones, tmp_path):
    summary = vakhum.animate(trial_path, tmp_path / "walk.glb", registration=registration, meshes=bones)
    trial = vakhum.read_pgd(trial_path)
    gltf, binary = read_glb(tmp_path / "walk.glb")
    # H-Anim: HumanoidRoot, sacroiliac, and hip, knee, ankle on both sides; plus the camera's node.
    assert [j["joint"] for j in summary["joints"]] == ["HumanoidRoot", "sacroiliac", "r_hip", "r_knee", "r_ankle",
                                                        "l_hip", "l_knee", "l_ankle"]
    assert len(gltf["nodes"]) == 9
    moving = sum(j["moves"] for j in summary["joints"])
    assert moving == 7 and len(gltf["animations"][0]["channels"]) == 2 * moving  # rotation and translation
    frames, interval = trial.frame_count("RTH"), trial.interval("RTH")
    assert summary["frames"] == frames and summary["duration"] == pytest.approx((frames - 1) * interval)
    time = gltf["accessors"][gltf["animations"][0]["samplers"][0]["input"]]
    assert time["max"][0] == pytest.approx((frames - 1) * interval) and time["min"][0] == 0
    posed = {b.name: b for b in vakhum.register_bones(vakhum.read_registration_table(registration), bones)}
    by_name = {mesh["name"]: mesh for mesh in gltf["meshes"]}
    for segment, bone in [("r_thigh", "femur_r"), ("r_calf", "tibia_r")]:
        primitive = by_name[segment]["primitives"][0]
        accessor = gltf["accessors"][primitive["attributes"]["POSITION"]]
        vertices = posed[bone].vertices / 1000  # metres in glTF
        np.testing.assert_allclose(accessor["min"], vertices.min(axis=0), atol=1e-6)
        np.testing.assert_allclose(accessor["max"], vertices.max(axis=0), atol=1e-6)
        np.testing.assert_allclose(accessor_array(gltf, binary, primitive["attributes"]["POSITION"]), vertices, atol=1e-6)


def test_animations_are_the_clis(trial_path, registration, bones, tmp_path, cli):
    for extension in ["wrl", "x3d", "glb"]:
        mine, theirs = tmp_path / f"mine.{extension}", tmp_path / f"cli.{extension}"
        vakhum.animate(trial_path, mine, registration=registration, meshes=bones, smooth_hz=6, ground=True)
        cli("animate", trial_path, "--bones", registration, "--mesh", *bones, "--smooth", 6, "--ground", "-o", theirs)
        assert mine.read_bytes() == theirs.read_bytes(), extension
    vakhum.animate(vakhum.read_pgd(trial_path), tmp_path / "seg.wrl", name="vakhum_subj901walking")
    cli("animate", trial_path, "-o", tmp_path / "cli_seg.wrl")
    assert (tmp_path / "seg.wrl").read_bytes() == (tmp_path / "cli_seg.wrl").read_bytes()
    with pytest.raises(vakhum.OutputPathError):
        vakhum.animate(trial_path, tmp_path / "walk.obj")
    assert vakhum.simulation_file_name("walking3", bones=True, smoothed=True) == "walking3_bon_sm.wrl"


def test_bake_is_eq4_of_the_poses(trial_path, registration, bones, tmp_path):
    trial = vakhum.read_pgd(trial_path)
    posed = vakhum.register_bones(vakhum.read_registration_table(registration), bones)
    summary = vakhum.bake(trial, posed, tmp_path / "walk.bin", format="float64")
    with open(tmp_path / "walk.bin", "rb") as f:
        header = json.loads(f.readline())
        for bone in header["bones"]:
            np.fromfile(f, "<u4", 3 * bone["triangles"])
        frames = np.fromfile(f, "<f8").reshape(header["frames"], -1, 3)
    assert summary["frames"] == header["frames"] == trial.frame_count("RTH")
    first = 0
    for bone in posed:
        R, d = trial.poses(bone.segment)
        n = len(bone.vertices)
        for frame in [0, header["frames"] - 1]:
            np.testing.assert_allclose(frames[frame, first:first + n], bone.vertices @ R[frame].T + d[frame], atol=1e-9)
        first += n


def test_full_skeleton_and_skeleton_vrml(truth, bones, tmp_path, cli):
    C = np.array(truth["low_to_up"]["matrix"])
    femur, tibia = bones
    summary = vakhum.full_skeleton([femur], [tibia], C, tmp_path / "skeleton.glb")
    assert [j["joint"] for j in summary["joints"]][0] == "HumanoidRoot" and summary["frames"] == 1
    gltf, _ = read_glb(tmp_path / "skeleton.glb")
    # The scene's axes (skeleton/full_skeleton.h): (x, y, z) = (-y, z, -x) of the upper CT frame; metres.
    to_scene = np.array([[0, -1, 0], [0, 0, 1], [-1, 0, 0]])
    for file, moved in [(femur, np.eye(4)), (tibia, C)]:
        ct = stl_triangles(file).reshape(-1, 3) @ moved[:3, :3].T + moved[:3, 3]
        scene = ct @ to_scene.T / 1000
        name = file.stem
        node = next(n for n in gltf["nodes"] if n["name"] == name)
        accessor = gltf["accessors"][gltf["meshes"][node["mesh"]]["primitives"][0]["attributes"]["POSITION"]]
        np.testing.assert_allclose(accessor["min"], scene.min(axis=0), atol=1e-6)
        np.testing.assert_allclose(accessor["max"], scene.max(axis=0), atol=1e-6)
    vakhum.write_alignment(vakhum.Alignment(C), tmp_path / "c.txt")
    (tmp_path / "mine").mkdir()
    written = vakhum.write_skeleton_vrml([femur], [tibia], vakhum.read_alignment(tmp_path / "c.txt"),
                                         tmp_path / "mine" / "skeleton.wrl")
    assert written[-1] == tmp_path / "mine" / "skeleton.wrl"
    (tmp_path / "cli").mkdir()
    cli("skeleton", "vrml", "--up", femur, "--low", tibia, "--alignment", tmp_path / "c.txt", "-o",
        tmp_path / "cli" / "skeleton.wrl")
    for path in written:
        assert path.read_bytes() == (tmp_path / "cli" / path.relative_to(tmp_path / "mine")).read_bytes()


def test_a_segment_without_motion_is_refused_unless_allowed(tmp_path, cli):
    lines, keep = [], True
    for line in vakhum.format_pgd(vakhum.example_trial()).splitlines():
        if line.startswith("!"):
            keep = not line.startswith("!DOFLFO")
        if keep:
            lines.append(line)
    (tmp_path / "no_lfo.pgd").write_text("\n".join(lines) + "\n")
    with pytest.raises(vakhum.InputError, match="LFO"):
        vakhum.animate(tmp_path / "no_lfo.pgd", tmp_path / "mine.x3d")
    assert not (tmp_path / "mine.x3d").exists()
    with pytest.warns(UserWarning, match="LFO"):
        summary = vakhum.animate(tmp_path / "no_lfo.pgd", tmp_path / "mine.x3d", allow_missing=True)
    assert "l_ankle" not in [j["joint"] for j in summary["joints"]]
    cli("animate", tmp_path / "no_lfo.pgd", "--allow-missing", "-o", tmp_path / "cli.x3d")
    assert (tmp_path / "mine.x3d").read_bytes() == (tmp_path / "cli.x3d").read_bytes()
