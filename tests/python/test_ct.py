"""Chapter II from Python: the synthetic subject's CT datasets read by vakhum
against pydicom + numpy reading the same DICOM files, the affine against the
DICOM geometry tags, the NRRD/NIfTI export against nibabel and a header
parsed here, reslicing and sampling against scipy.ndimage.map_coordinates and
the CLI's `ct slice` output, and the fiducial balls against the subject's
truth."""
import io
import json
import zipfile

import numpy as np
import pydicom
import pytest
from scipy.ndimage import map_coordinates

import vakhum


@pytest.fixture(scope="module")
def dicom(tree):
    return tree / "DATA" / "vakhum_dicom"


def pydicom_stack(zips):
    """The slices of the given zips, with pydicom, sorted along the normal:
    (HU array (z, y, x), IPP (z, 3), IOP (6,), PixelSpacing (2,), FrameOfReferenceUID)."""
    slices = []
    for path in zips:
        with zipfile.ZipFile(path) as archive:
            for member in archive.namelist():
                slices.append(pydicom.dcmread(io.BytesIO(archive.read(member))))
    iop = np.array(slices[0].ImageOrientationPatient, dtype=float)
    normal = np.cross(iop[:3], iop[3:])
    slices.sort(key=lambda s: float(np.dot(np.array(s.ImagePositionPatient, dtype=float), normal)))
    hu = np.stack([np.rint(s.pixel_array * float(s.RescaleSlope) + float(s.RescaleIntercept)) for s in slices])
    ipp = np.array([s.ImagePositionPatient for s in slices], dtype=float)
    return hu.astype(np.int16), ipp, iop, np.array(slices[0].PixelSpacing, dtype=float), slices[0].FrameOfReferenceUID


def zips_of_frame(dicom, frame):
    """The sequence zips whose first member has that FrameOfReferenceUID."""
    out = []
    for path in sorted(dicom.glob("*.zip")):
        with zipfile.ZipFile(path) as archive:
            first = pydicom.dcmread(io.BytesIO(archive.read(archive.namelist()[0])), stop_before_pixels=True)
        if first.FrameOfReferenceUID == frame:
            out.append(path)
    return out


@pytest.fixture(scope="module")
def datasets(dicom):
    return vakhum.ct_datasets(dicom)


@pytest.fixture(scope="module")
def volume(dicom):
    return vakhum.read_ct(dicom, dataset=2)  # the upper dataset: 1 mm, 3 mm, 1 mm sequences


@pytest.fixture(scope="module")
def reference(dicom, datasets):
    return pydicom_stack(zips_of_frame(dicom, datasets[1]["frame_of_reference_uid"]))


@pytest.fixture(scope="module")
def sequence_zip(dicom, datasets):
    """One 1 mm sequence alone: evenly spaced slices."""
    zips = zips_of_frame(dicom, datasets[1]["frame_of_reference_uid"])
    with_counts = []
    for path in zips:
        with zipfile.ZipFile(path) as archive:
            first = pydicom.dcmread(io.BytesIO(archive.read(archive.namelist()[0])), stop_before_pixels=True)
            with_counts.append((float(first.SliceThickness), path))
    return min(with_counts)[1]


def test_datasets_are_the_clis(dicom, datasets, cli):
    info = json.loads(cli("ct", "info", dicom, "--json").stdout)
    assert len(datasets) == len(info["datasets"]) == 2
    for mine, theirs in zip(datasets, info["datasets"]):
        assert mine["frame_of_reference_uid"] == theirs["frame_of_reference_uid"]
        assert mine["stacked_slices"] == theirs["stacked_slices"]
        assert mine["coverage"] == pytest.approx(theirs["coverage"])
        assert [s["slices"] for s in mine["sequences"]] == [s["slices"] for s in theirs["sequences"]]


def test_array_equals_pydicom(volume, reference):
    hu, ipp, iop, spacing, frame = reference
    assert volume.frame_of_reference_uid == frame
    assert volume.array.dtype == np.int16 and volume.array.shape == hu.shape == volume.shape
    np.testing.assert_array_equal(volume.array, hu)
    np.testing.assert_allclose(volume.slice_positions, ipp, atol=1e-9)
    np.testing.assert_allclose(volume.direction[:, 0], iop[:3], atol=1e-12)
    np.testing.assert_allclose(volume.direction[:, 1], iop[3:], atol=1e-12)
    np.testing.assert_allclose(volume.spacing[:2], spacing[::-1])
    normal = np.cross(iop[:3], iop[3:])
    np.testing.assert_allclose(volume.slice_offsets, (ipp - ipp[0]) @ normal, atol=1e-9)


def test_unevenly_spaced_slices_have_no_affine(volume):
    assert np.isnan(volume.spacing[2])
    assert len(set(np.round(np.diff(volume.slice_offsets), 6))) > 1  # 1 mm and 3 mm sequences
    with pytest.raises(vakhum.InputError, match="not evenly spaced"):
        volume.affine


def test_affine_equals_the_dicom_geometry(sequence_zip):
    volume = vakhum.read_ct(sequence_zip)
    hu, ipp, iop, spacing, _ = pydicom_stack([sequence_zip])
    np.testing.assert_array_equal(volume.array, hu)
    # PS3.3 C.7.6.2.1.1: P = IPP + i * PixelSpacing[1] * row direction + j * PixelSpacing[0] * column direction.
    affine = np.eye(4)
    affine[:3, 0] = iop[:3] * spacing[1]
    affine[:3, 1] = iop[3:] * spacing[0]
    affine[:3, 2] = (ipp[-1] - ipp[0]) / (len(ipp) - 1)
    affine[:3, 3] = ipp[0]
    np.testing.assert_allclose(volume.affine, affine, atol=1e-9)
    k = np.arange(len(ipp))
    np.testing.assert_allclose((volume.affine @ np.stack([0 * k, 0 * k, k, 1 + 0 * k]))[:3].T, ipp, atol=1e-9)


def test_array_is_a_view(sequence_zip):
    volume = vakhum.read_ct(sequence_zip)
    array = volume.array
    assert array.base is volume and not array.flags.owndata and array.flags.writeable
    assert np.shares_memory(array, volume.array)
    assert volume.slice_offsets.base is volume and not volume.slice_offsets.flags.writeable
    k, j, i = 40, 100, 120
    array[k - 2:k + 3, j - 2:j + 3, i - 2:i + 3] = 3000
    point = volume.affine @ [i, j, k, 1]
    assert volume.sample(point[None, :3])[0] == 3000
    image = vakhum.reslice(volume, "axial", at=point[2])
    c, r = np.linalg.solve(image.affine, point)[:2]
    assert image.array[int(round(r)), int(round(c))] == 3000
    assert image.array.base is image


def scipy_sample(volume, points):
    """Trilinear HU at CT-frame points with map_coordinates (order 1): the slice
    coordinate is fractional between the true, unevenly spaced, slice offsets."""
    local = (points - volume.origin) @ volume.direction  # along the column, row and normal axes, mm
    i, j = local[:, 0] / volume.spacing[0], local[:, 1] / volume.spacing[1]
    k = np.interp(local[:, 2], volume.slice_offsets, np.arange(volume.shape[0]))
    return map_coordinates(volume.array.astype(float), [k, j, i], order=1)


def test_sample_and_reslice_are_trilinear(volume):
    rng = np.random.default_rng(7)
    corner, far = volume.slice_positions[0], volume.slice_positions[-1]
    extent = np.array([volume.spacing[0] * (volume.shape[2] - 1), volume.spacing[1] * (volume.shape[1] - 1)])
    points = corner + rng.uniform(0.05, 0.95, (200, 3)) * np.array([*extent, far[2] - corner[2]])
    np.testing.assert_allclose(volume.sample(points), scipy_sample(volume, points), atol=2e-3)
    plane = vakhum.oblique_plane(volume, points.mean(axis=0), [0.3, -0.4, 1.0])
    image = vakhum.reslice(volume, plane, pixel=1.3)
    rows, columns = image.array.shape
    r, c = rng.integers(0, rows, 300), rng.integers(0, columns, 300)
    where = (image.affine @ np.stack([c, r, 0 * r, 1 + 0 * r]))[:3].T
    expected = scipy_sample(volume, where)
    inside = ~np.isnan(volume.sample(where))
    assert inside.sum() > 100
    np.testing.assert_allclose(image.array[r, c][inside], expected[inside], atol=2e-3)
    assert np.all(image.array[r, c][~inside] == -1024)


def read_png16(path):
    """A 16-bit grey PNG with VTK's reader, as (rows, columns) int."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    image = reader.GetOutput()
    columns, rows, _ = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(rows, columns).astype(int)
    return values[::-1]  # VTK's first row is the bottom one


def test_reslice_equals_ct_slice(volume, dicom, cli, tmp_path):
    cli("ct", "slice", dicom, "--dataset", 2, "--plane", "frontal", "--at", -30, "--pixel", 0.8, "-o",
        tmp_path / "f.png", "--hu16", tmp_path / "f16.png")
    image = vakhum.reslice(volume, "frontal", at=-30, pixel=0.8)
    hu = image.array.astype(float)
    rounded = np.sign(hu) * np.floor(np.abs(hu) + 0.5)  # half away from zero, as the PNG's lround
    np.testing.assert_array_equal(read_png16(tmp_path / "f16.png") - 32768, rounded.astype(int))
    np.testing.assert_allclose(image.affine[:3, 2], np.cross(image.u, image.v))
    assert image.pixel == 0.8


def test_export_reads_back_in_nibabel_and_as_nrrd(volume, dicom, cli, tmp_path):
    import nibabel
    with pytest.raises(vakhum.InputError, match="resample"):
        vakhum.write_nifti(volume, tmp_path / "x.nii")
    finest = np.diff(volume.slice_offsets).min()
    uniform = vakhum.resample_volume(volume, (volume.spacing[0], volume.spacing[1], finest))
    vakhum.write_nifti(uniform, tmp_path / "v.nii")
    image = nibabel.load(tmp_path / "v.nii")
    np.testing.assert_array_equal(np.asarray(image.dataobj), uniform.array.transpose(2, 1, 0))
    np.testing.assert_allclose(image.affine, np.diag([-1, -1, 1, 1]) @ uniform.affine, atol=1e-5)  # RAS = LPS with x, y negated
    # The resampled grid keeps the origin and axes; its HU at the original slices are the original ones.
    np.testing.assert_array_equal(uniform.array[0], volume.array[0])
    vakhum.write_nrrd(uniform, tmp_path / "v.nrrd")
    cli("ct", "export", dicom, "--dataset", 2, "-o", tmp_path / "cli.nrrd")
    data = (tmp_path / "v.nrrd").read_bytes()
    assert data == (tmp_path / "cli.nrrd").read_bytes()
    header, raw = data.split(b"\n\n", 1)
    fields = dict(line.split(": ", 1) for line in header.decode().splitlines()[1:] if ": " in line)
    assert fields["type"] in ("short", "int16") and fields["space"] == "left-posterior-superior"
    sizes = [int(n) for n in fields["sizes"].split()]
    assert sizes == list(uniform.shape[::-1])
    directions = np.array([[float(x) for x in d.strip("()").split(",")] for d in fields["space directions"].split()])
    np.testing.assert_allclose(directions.T, uniform.affine[:3, :3], atol=1e-9)
    origin = [float(x) for x in fields["space origin"].strip("()").split(",")]
    np.testing.assert_allclose(origin, uniform.origin, atol=1e-9)
    np.testing.assert_array_equal(np.frombuffer(raw, "<i2").reshape(uniform.shape), uniform.array)
    np.testing.assert_array_equal(vakhum.read_nrrd(tmp_path / "v.nrrd").array, uniform.array)
    np.testing.assert_array_equal(vakhum.read_nifti(tmp_path / "v.nii").array, uniform.array)
    # read_ct takes a volume file as dataset 1, as the CLI's ct commands do.
    np.testing.assert_array_equal(vakhum.read_ct(tmp_path / "v.nii").array, uniform.array)
    with pytest.raises(vakhum.InputError, match="only dataset 1"):
        vakhum.read_ct(tmp_path / "v.nrrd", dataset=2)
    with pytest.raises(vakhum.InputError, match="not DICOM"):
        vakhum.ct_datasets(tmp_path / "v.nrrd")


def test_fiducials_are_the_truths(tree, volume, tmp_path):
    truth = json.loads((tree / "DOC" / "truth.json").read_text())
    up = next(d for d in truth["ct"] if d["name"] == "up")["dataset"]
    expected = np.array([f[f"dataset{up}"] for f in truth["fiducials"] if f.get(f"dataset{up}")])
    found = vakhum.find_fiducials(volume)
    centres = np.array([f.centre for f in found])
    assert len(found) == len(expected)
    distance = np.linalg.norm(centres[:, None] - expected[None], axis=2).min(axis=1)
    assert distance.max() < 0.3, distance
    vakhum.write_fiducial_table(found, tmp_path / "up.tsv", "up")
    again = vakhum.read_fiducial_table(tmp_path / "up.tsv")
    np.testing.assert_allclose([f.centre for f in again], centres, atol=1e-6)
    assert [f.number for f in again] == [f.number for f in found]
