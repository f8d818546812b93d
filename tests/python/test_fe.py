"""Chapter IV from Python against meshio (NASTRAN, Abaqus and VTU files it
reads; Patran and ANSYS through `vakhum fe convert`), the CLI (`fe info
--json`, `fe mesh`, `fe map`), Verdict's scaled Jacobian written again in
numpy, and BONEMAT's density and elasticity laws in numpy."""
import json
import zipfile

import meshio
import numpy as np
import pytest

import vakhum
from conftest import SOURCE_DIR

HEXA = SOURCE_DIR / "data" / "example" / "vakhum_example-hexa.bdf"  # two 10 mm hexahedra, NASTRAN
SPHERE = SOURCE_DIR / "data" / "example" / "vakhum_example-sphere.stl"


@pytest.fixture(scope="module")
def femur(tree):
    """The synthetic subject's right femur meshed at level 1 (hexa8, with materials), in its CT's frame."""
    return tree / "DATA" / "vakhum_fem" / "subj901_fem.zip" / "femur_r_level1.bdf"


def hexahedra(mesh_io):
    return np.concatenate([c.data for c in mesh_io.cells if c.type == "hexahedron"])


def scaled_jacobians(nodes, elements):
    """Verdict's hex_scaled_jacobian (SAND2007-1751 §6.13) in numpy: at each corner the three edges
    along xi, eta, zeta in the positive parametric direction, and at the centre the principal axes;
    det / product of lengths, the least of the nine."""
    x = nodes[elements]  # (m, 8, 3)
    e = lambda i, j: x[:, j] - x[:, i]  # edge from i to j
    frames = [(e(0, 1), e(0, 3), e(0, 4)), (e(0, 1), e(1, 2), e(1, 5)), (e(3, 2), e(1, 2), e(2, 6)),
              (e(3, 2), e(0, 3), e(3, 7)), (e(4, 5), e(4, 7), e(0, 4)), (e(4, 5), e(5, 6), e(1, 5)),
              (e(7, 6), e(5, 6), e(2, 6)), (e(7, 6), e(4, 7), e(3, 7))]
    frames.append((e(0, 1) + e(3, 2) + e(4, 5) + e(7, 6), e(0, 3) + e(1, 2) + e(4, 7) + e(5, 6),
                   e(0, 4) + e(1, 5) + e(2, 6) + e(3, 7)))
    values = []
    for a, b, c in frames:
        det = np.einsum("ij,ij->i", a, np.cross(b, c))
        lengths = np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1) * np.linalg.norm(c, axis=1)
        values.append(np.where(lengths > 0, det / np.where(lengths > 0, lengths, 1), 0.0))
    return np.min(values, axis=0)


def test_read_fe_mesh_equals_meshio_nastran(femur, tmp_path):
    # meshio (5.0) reads a NASTRAN continuation only after a '+' marker, which the example file leaves
    # out: the femur's deck, taken out of its archive, has them.
    path = tmp_path / "femur.bdf"
    with zipfile.ZipFile(femur.parent) as z:
        path.write_bytes(z.read(femur.name))
    mine = vakhum.read_fe_mesh(path)
    theirs = meshio.read(path, file_format="nastran")
    np.testing.assert_allclose(mine.nodes, theirs.points, rtol=0, atol=0)
    np.testing.assert_array_equal(mine.elements, hexahedra(theirs))
    assert set(mine.element_types) == {"hexa8"} and mine.elements.dtype == np.uint32
    assert [m["id"] for m in mine.materials] == sorted({int(i) for i in mine.element_materials})
    example = vakhum.read_fe_mesh(HEXA)
    np.testing.assert_array_equal(example.elements, [range(8), range(4, 12)])
    assert [(m["E"], m["nu"], m["density"]) for m in example.materials] == [(17000, 0.3, 1.8), (1200, 0.3, 0.6)]


def test_nodes_are_views_of_the_mesh(tmp_path):
    mesh = vakhum.read_fe_mesh(HEXA)
    nodes, ids = mesh.nodes, mesh.node_ids
    assert nodes.base is mesh and ids.base is mesh and ids.dtype == np.int64
    assert np.shares_memory(nodes, mesh.nodes) and not nodes.flags.owndata
    nodes[:, 2] += 50.0  # through the view: what write_fe_mesh writes
    vakhum.write_fe_mesh(mesh, tmp_path / "moved.vtu")
    np.testing.assert_allclose(meshio.read(tmp_path / "moved.vtu").points, nodes)


@pytest.mark.parametrize("name", ["out.bdf", "out.inp", "out.vtu"])
def test_write_fe_mesh_reads_in_meshio(femur, tmp_path, name):
    mesh = vakhum.read_fe_mesh(femur)
    vakhum.write_fe_mesh(mesh, tmp_path / name)
    theirs = meshio.read(tmp_path / name)
    np.testing.assert_allclose(theirs.points, mesh.nodes, rtol=1e-6, atol=1e-4)  # NASTRAN's fields are short
    np.testing.assert_array_equal(hexahedra(theirs), mesh.elements)
    if name.endswith(".vtu"):  # each element's E and density, as the materials give them
        E = {m["id"]: m["E"] for m in mesh.materials}
        np.testing.assert_array_equal(mesh.element_E, [E[i] for i in mesh.element_materials])
        np.testing.assert_allclose(theirs.cell_data["E"][0], mesh.element_E, rtol=1e-12)
        np.testing.assert_allclose(theirs.cell_data["density"][0], mesh.element_density, rtol=1e-12)


@pytest.mark.parametrize("name, format", [("out.neu", None), ("out.cdb", None), ("out.ans", None),
                                          ("out.txt", "ansys-apdl")])
def test_write_patran_and_ansys_as_the_cli_converts_them(femur, tmp_path, cli, name, format):
    # meshio reads neither Patran neutral nor ANSYS decks: the CLI converts our file to VTU for it.
    mesh = vakhum.read_fe_mesh(femur)
    vakhum.write_fe_mesh(mesh, tmp_path / name, format=format)
    cli("fe", "convert", tmp_path / name, tmp_path / "via_cli.vtu")
    theirs = meshio.read(tmp_path / "via_cli.vtu")
    np.testing.assert_allclose(theirs.points, mesh.nodes, rtol=1e-6, atol=1e-4)
    np.testing.assert_array_equal(hexahedra(theirs), mesh.elements)
    back = vakhum.read_fe_mesh(tmp_path / name)
    np.testing.assert_array_equal(back.node_ids, mesh.node_ids)
    np.testing.assert_array_equal(back.element_ids, mesh.element_ids)
    assert len(back.materials) == len(mesh.materials)


def test_fe_info_equals_the_cli_and_numpy(femur, cli):
    for path in (HEXA, femur):
        mesh = vakhum.read_fe_mesh(path)
        info = vakhum.fe_info(mesh)
        printed = json.loads(cli("fe", "info", path, "--json").stdout)
        assert info == printed  # JSON prints doubles to round trip
        sj = np.sort(scaled_jacobians(mesh.nodes, mesh.elements))
        q = info["quality"]
        assert q["scaled_jacobian_min"] == pytest.approx(sj[0], abs=1e-12)
        assert q["scaled_jacobian_mean"] == pytest.approx(sj.mean(), abs=1e-12)
        assert q["scaled_jacobian_p1"] == pytest.approx(sj[int(np.ceil(0.01 * len(sj))) - 1], abs=1e-12)


def test_fe_mesh_from_arrays_a_cube():
    cube = np.array([[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0],
                     [0, 0, 10], [10, 0, 10], [10, 10, 10], [0, 10, 10]], dtype=float)
    mesh = vakhum.FeMesh(cube, [list(range(8))])
    info = vakhum.fe_info(mesh)
    assert np.isnan(mesh.element_E).all() and mesh.materials == []
    assert info["volume"] == pytest.approx(1000.0, rel=1e-12)
    assert info["quality"]["scaled_jacobian_min"] == pytest.approx(1.0, abs=1e-12)
    assert info["quality"]["boundary_faces"] == 6
    inverted = vakhum.FeMesh(cube, [[4, 5, 6, 7, 0, 1, 2, 3]])
    assert vakhum.fe_info(inverted)["quality"]["inverted_elements"] == 1
    with pytest.raises(ValueError, match=r"\(m, 4\)"):
        vakhum.FeMesh(cube, [list(range(8))], type="tetra4")


def test_fe_mesh_equals_the_clis(cli, tmp_path):
    surface = vakhum.read_mesh(SPHERE)
    mesh = vakhum.fe_mesh(surface, 1)
    cli("fe", "mesh", SPHERE, "--level", 1, "-o", tmp_path / "cli.vtu")
    theirs = meshio.read(tmp_path / "cli.vtu")
    np.testing.assert_allclose(mesh.nodes, theirs.points, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(mesh.elements, hexahedra(theirs))
    info = vakhum.fe_info(mesh, surface)
    assert info["quality"]["inverted_elements"] == 0
    assert info["quality"]["scaled_jacobian_min"] >= 0.3 - 1e-12  # the relaxation's floor
    assert scaled_jacobians(mesh.nodes, mesh.elements).min() == pytest.approx(info["quality"]["scaled_jacobian_min"])
    assert info["quality"]["volume_ratio"] == pytest.approx(1.0, abs=0.01)
    with pytest.raises(vakhum.InputError, match="closed"):
        vakhum.fe_mesh(vakhum.Mesh(surface.vertices, surface.faces[1:]), 1)


def test_align_fe_mesh_moves_the_nodes():
    mesh = vakhum.read_fe_mesh(HEXA)
    c = np.eye(4)
    c[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    c[:3, 3] = [5, 6, 7]
    moved = vakhum.align_fe_mesh(mesh, c)
    np.testing.assert_allclose(moved.nodes, mesh.nodes @ c[:3, :3].T + c[:3, 3], atol=1e-12)
    np.testing.assert_array_equal(moved.elements, mesh.elements)
    with pytest.raises(vakhum.InputError):
        vakhum.align_fe_mesh(mesh, np.diag([-1.0, 1, 1, 1]))


def test_bonemat_map_equals_the_cli_and_the_laws(femur, tree, cli, tmp_path):
    ct = tree / "DATA" / "vakhum_dicom"
    mesh = vakhum.read_fe_mesh(femur)
    volume = vakhum.read_ct(ct, dataset=2)  # the upper CT
    result = vakhum.bonemat_map(mesh, volume, gap=20.0)  # v2, the default
    printed = json.loads(cli("fe", "map", femur, ct, "--dataset", 2, "--gap", 20, "-o", tmp_path / "cli.vtu",
                             "--json").stdout)
    assert result.materials == printed["materials"]
    assert (result.samples, result.samples_outside, result.elements_outside) == (
        printed["samples"], printed["samples_outside"], printed["elements_outside"])
    assert result.samples_outside < result.samples / 10  # the mesh is in the CT frame
    theirs = meshio.read(tmp_path / "cli.vtu")
    mapped = result.mesh
    E = {m["id"]: m["E"] for m in mapped.materials}
    np.testing.assert_array_equal([E[i] for i in mapped.element_materials], theirs.cell_data["E"][0])
    # rho = a + b HU, E = 2017.3 rho^2.46 (Pegg & Gill 2016), each clamped at 1e-6 (fe/bone_density.h)
    assert result.hu.base is result and result.hu.shape == (len(mesh.element_ids),)
    rho = np.maximum(-0.021075 + 0.000786 * result.hu, 1e-6)
    rho[rho <= 1e-6] = 1e-6
    np.testing.assert_allclose(result.density, rho, rtol=1e-12)
    np.testing.assert_allclose(result.modulus, 2017.3 * rho**2.46, rtol=1e-12)
    # BONEMAT's binning: a material's E is its stiffest element's, and no member is more than gap below
    for group in range(1, len(mapped.materials) + 1):
        members = result.modulus[mapped.element_materials == group]
        assert E[group] == pytest.approx(members.max(), rel=1e-12)
        assert members.min() >= E[group] - 20.0 - 1e-9 or E[group] == pytest.approx(1e-6)
    result.write_frequency(tmp_path / "frequency.txt")
    assert len((tmp_path / "frequency.txt").read_text().splitlines()) == 2 + len(mapped.materials)
