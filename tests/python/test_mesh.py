"""Chapter III from Python against meshio (reading and writing STL, OBJ, PLY),
the CLI (SURF and VRML through `vakhum mesh convert`, `mesh info --json`,
`mesh decimate`, `mesh distance --json`), numpy (area, volume by the
divergence theorem, boundary edges) and scipy's cKDTree (a bound on the
Hausdorff distance)."""
import json
import zipfile

import meshio
import numpy as np
import pytest
from scipy.spatial import cKDTree

import vakhum
from conftest import SOURCE_DIR

SPHERE = SOURCE_DIR / "data" / "example" / "vakhum_example-sphere.stl"  # ASCII STL


def member(tree, folder, name):
    return tree / "DATA" / folder / name


@pytest.fixture(scope="module")
def femur_stl(tree, tmp_path_factory):
    """The synthetic subject's right femur, full resolution, as a plain binary STL (meshio reads no zip)."""
    out = tmp_path_factory.mktemp("femur") / "femur_r.stl"
    with zipfile.ZipFile(member(tree, "vakhum_stl", "subj901_femur_r_full.zip")) as z:
        out.write_bytes(z.read("femur_r.stl"))
    return out


def corners(points, cells):
    """(m, 3, 3): the corner positions of each triangle, the form two readers agree on whatever
    vertex numbering (merging of STL's repeated corners) each chooses."""
    return np.asarray(points, dtype=np.float64)[np.asarray(cells)]


def triangles(mesh_io):
    return np.concatenate([c.data for c in mesh_io.cells if c.type == "triangle"])


def test_read_mesh_equals_meshio_stl(femur_stl):
    for path in (SPHERE, femur_stl):
        mine = vakhum.read_mesh(path)
        theirs = meshio.read(path)
        assert mine.faces.shape == triangles(theirs).shape
        np.testing.assert_array_equal(corners(mine.vertices, mine.faces), corners(theirs.points, triangles(theirs)))


def test_archive_member_reads_as_the_extracted_file(tree, femur_stl):
    a = vakhum.read_mesh(member(tree, "vakhum_stl", "subj901_femur_r_full.zip") / "femur_r.stl")
    b = vakhum.read_mesh(femur_stl)
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.faces, b.faces)


def test_vertices_and_faces_are_views_of_the_mesh(tmp_path):
    mesh = vakhum.read_mesh(SPHERE)
    v, f = mesh.vertices, mesh.faces
    assert v.shape == (642, 3) and v.dtype == np.float64
    assert f.shape == (1280, 3) and f.dtype == np.uint32
    assert v.base is mesh and f.base is mesh
    assert not v.flags.owndata and not f.flags.owndata
    assert np.shares_memory(v, mesh.vertices) and np.shares_memory(f, mesh.faces)
    v[:, 0] += 100.0  # through the view: what write_mesh writes
    vakhum.write_mesh(mesh, tmp_path / "moved.stl")
    moved = meshio.read(tmp_path / "moved.stl")
    assert moved.points[:, 0].min() == pytest.approx(80.0, abs=1e-5)
    assert moved.points[:, 0].max() == pytest.approx(120.0, abs=1e-5)


@pytest.mark.parametrize("name, ascii, tolerance", [
    ("out.stl", False, 1e-5), ("out.stl", True, 1e-5), ("out.obj", False, 1e-5),
    ("out.ply", False, 1e-5), ("out.ply", True, 1e-5)])
def test_write_mesh_reads_back_in_meshio(femur_stl, tmp_path, name, ascii, tolerance):
    mesh = vakhum.read_mesh(femur_stl)
    vakhum.write_mesh(mesh, tmp_path / name, ascii=ascii)
    theirs = meshio.read(tmp_path / name)
    if ascii and name.endswith(".stl"):
        assert (tmp_path / name).read_bytes().startswith(b"solid")
    np.testing.assert_allclose(corners(theirs.points, triangles(theirs)), corners(mesh.vertices, mesh.faces),
                               atol=tolerance * 100, rtol=tolerance)
    back = vakhum.read_mesh(tmp_path / name)  # and our own round trip
    np.testing.assert_allclose(corners(back.vertices, back.faces), corners(mesh.vertices, mesh.faces),
                               atol=tolerance * 100, rtol=tolerance)


@pytest.mark.parametrize("name, ascii", [("out.surf", False), ("out.surf", True), ("out.wrl", False),
                                         ("out.wrl.gz", False)])
def test_write_surf_and_vrml_as_the_cli_reads_them(femur_stl, tmp_path, cli, name, ascii):
    # meshio reads neither Amira SURF nor VRML: the CLI converts our file to STL for it.
    mesh = vakhum.read_mesh(femur_stl)
    vakhum.write_mesh(mesh, tmp_path / name, ascii=ascii)
    cli("mesh", "convert", tmp_path / name, tmp_path / "via_cli.stl")
    theirs = meshio.read(tmp_path / "via_cli.stl")
    np.testing.assert_allclose(corners(theirs.points, triangles(theirs)), corners(mesh.vertices, mesh.faces),
                               atol=1e-3, rtol=1e-5)
    back = vakhum.read_mesh(tmp_path / name)
    assert back.faces.shape == mesh.faces.shape


def test_tree_surf_and_vrml_hold_the_stls_bone(tree, femur_stl):
    stl = vakhum.read_mesh(femur_stl)
    for folder, name in (("vakhum_surf", "femur_r.surf"), ("vakhum_vrml", "femur_r.wrl")):
        other = vakhum.read_mesh(member(tree, folder, "subj901_femur_r_full.zip") / name)
        assert other.faces.shape == stl.faces.shape
        np.testing.assert_allclose(np.sort(corners(other.vertices, other.faces).reshape(-1, 3), axis=0),
                                   np.sort(corners(stl.vertices, stl.faces).reshape(-1, 3), axis=0), atol=1e-3)


def test_mesh_from_arrays_writes_what_meshio_reads(tmp_path):
    theirs = meshio.read(SPHERE)
    mesh = vakhum.Mesh(theirs.points, triangles(theirs))
    np.testing.assert_array_equal(mesh.vertices, theirs.points)
    np.testing.assert_array_equal(mesh.faces, triangles(theirs))
    vakhum.write_mesh(mesh, tmp_path / "sphere.ply", ascii=True)
    again = meshio.read(tmp_path / "sphere.ply")
    np.testing.assert_allclose(again.points, theirs.points, atol=1e-6)
    np.testing.assert_array_equal(triangles(again), triangles(theirs))
    with pytest.raises(vakhum.InputError, match="vertex 9"):
        vakhum.Mesh(np.zeros((3, 3)), [[0, 1, 9]])
    with pytest.raises(ValueError, match=r"\(m, 3\)"):
        vakhum.Mesh(np.zeros((3, 3)), [0, 1, 2])


def numpy_measures(vertices, faces):
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0  # divergence theorem
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return area, volume, int((counts == 1).sum())


def test_mesh_info_equals_numpy_and_the_cli(femur_stl, cli, tmp_path):
    for path in (SPHERE, femur_stl):
        mesh = vakhum.read_mesh(path)
        info = vakhum.mesh_info(mesh)
        area, volume, boundary = numpy_measures(mesh.vertices, mesh.faces)
        assert info["area_mm2"] == pytest.approx(area, rel=1e-12)
        assert info["signed_volume_mm3"] == pytest.approx(volume, rel=1e-9)
        assert info["boundary_edges"] == boundary
        assert info["bounding_box"]["min"] == pytest.approx(mesh.vertices.min(axis=0).tolist(), abs=0)
        assert info["bounding_box"]["max"] == pytest.approx(mesh.vertices.max(axis=0).tolist(), abs=0)
        printed = json.loads(cli("mesh", "info", path, "--json").stdout)
        assert printed.pop("file") == str(path)
        assert info == printed  # JSON prints doubles to round trip
    sphere = vakhum.mesh_info(vakhum.read_mesh(SPHERE))
    assert sphere["watertight"] and sphere["normals"] == "outward"
    assert sphere["volume_mm3"] == pytest.approx(4 / 3 * np.pi * 20**3, rel=0.01)  # the inscribed polyhedron


def test_mesh_info_sees_a_hole():
    mesh = vakhum.read_mesh(SPHERE)
    opened = vakhum.Mesh(mesh.vertices, mesh.faces[1:])
    info = vakhum.mesh_info(opened)
    assert info["boundary_edges"] == 3 and not info["closed"] and info["normals"] == "undefined"


def test_decimate_equals_the_cli(femur_stl, cli, tmp_path):
    mesh = vakhum.read_mesh(femur_stl)
    small = vakhum.decimate(mesh, facets=3000)
    assert small.faces.shape[0] in (2999, 3000)
    cli("mesh", "decimate", femur_stl, "-o", tmp_path / "cli.stl", "--facets", 3000)
    vakhum.write_mesh(small, tmp_path / "py.stl")
    assert (tmp_path / "py.stl").read_bytes() == (tmp_path / "cli.stl").read_bytes()
    assert vakhum.mesh_info(small)["watertight"]


def test_decimate_to_table_2(femur_stl, cli, tmp_path, data_dir):
    rows = [line.split("\t") for line in (data_dir / "table2.tsv").read_text().splitlines()
            if line.startswith("Femur\t")]
    small_facets = int(rows[0][3])
    assert vakhum.model_resolution_facets("femur", "small") == small_facets
    small = vakhum.decimate(vakhum.read_mesh(femur_stl), resolution="small", bone="femur")
    assert small.faces.shape[0] in (small_facets - 1, small_facets)
    cli("mesh", "decimate", femur_stl, "-o", tmp_path / "cli.stl", "--resolution", "small", "--bone", "femur")
    vakhum.write_mesh(small, tmp_path / "py.stl")
    assert (tmp_path / "py.stl").read_bytes() == (tmp_path / "cli.stl").read_bytes()
    with pytest.raises(ValueError, match="either facets"):
        vakhum.decimate(vakhum.read_mesh(SPHERE))
    with pytest.raises(vakhum.InputError, match="Sacrum"):
        vakhum.decimate(vakhum.read_mesh(SPHERE), resolution="small", bone="sacrum")  # NA in Table 2


def test_mesh_distance_equals_the_cli_and_is_bounded_by_the_vertices(tree, femur_stl, cli, tmp_path):
    full = vakhum.read_mesh(femur_stl)
    small_path = member(tree, "vakhum_stl", "subj901_femur_r_small.zip") / "femur_r.stl"
    small = vakhum.read_mesh(small_path)
    d = vakhum.mesh_distance(full, small, samples=50000)
    printed = json.loads(cli("mesh", "distance", femur_stl, small_path, "--samples", 50000, "--json").stdout)
    del printed["a"], printed["b"]
    assert d == printed
    # Every sample p of A lies within an edge length of a vertex v of its facet, and d(v, B) is at most
    # the distance from v to the nearest vertex of B: an upper bound that cKDTree gives independently.
    def bound(a, b):
        edges = np.linalg.norm(a.vertices[a.faces] - a.vertices[np.roll(a.faces, 1, axis=1)], axis=2)
        return cKDTree(b.vertices).query(a.vertices)[0].max() + edges.max()
    assert d["a_to_b"]["max_mm"] <= bound(full, small)
    assert d["b_to_a"]["max_mm"] <= bound(small, full)
    assert d["hausdorff_mm"] == max(d["a_to_b"]["max_mm"], d["b_to_a"]["max_mm"])
    assert 0 < d["mean_mm"] <= d["rms_mm"] <= d["hausdorff_mm"]


def test_mesh_distance_of_a_translated_copy_is_the_translation():
    a = vakhum.read_mesh(SPHERE)
    t = np.array([0.3, -0.4, 0.0])  # |t| = 0.5 mm
    b = vakhum.Mesh(a.vertices + t, a.faces)
    d = vakhum.mesh_distance(a, b, samples=20000)
    assert 0.45 < d["hausdorff_mm"] <= 0.5 + 1e-9  # every p of A has p + t on B
    assert vakhum.mesh_distance(a, a, samples=20000)["hausdorff_mm"] < 1e-12

