// Chapter II: CT datasets (DICOM folders stacked into one volume in the CT
// frame), their NRRD / NIfTI export, reslicing in any plane, HU sampling and
// the aluminium fiducial balls. Index order: a Volume's array is (slice, row,
// column) = (z, y, x), C order, so that array[k, j, i] is voxel (column i,
// row j, slice k) of the library (imaging/volume.h), and its affine takes
// [i, j, k, 1].
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "bindings.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/ct_input.h"
#include "vakhum/imaging/fiducial_table.h"
#include "vakhum/imaging/find_fiducials.h"
#include "vakhum/imaging/nifti.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/imaging/reslice.h"
#include "vakhum/imaging/volume.h"
#include "vakhum/imaging/volume_resampling.h"
#include "vakhum/imaging/volume_sampler.h"
#include "vakhum/imaging/volume_file.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/parse_error.h"

namespace vakhum::python {
namespace {

using InputArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

template <class T>
py::array_t<T> read_only(py::array_t<T> array) {
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

// [i, j, k, 1] (column, row, slice) -> CT frame, mm; InputError for unevenly spaced slices.
// A single slice has no step: 1 mm along the normal, so that the matrix stays invertible.
Eigen::Matrix4d volume_affine(const Volume& volume) {
  double step = volume.slices > 1 ? uniform_slice_spacing(volume) : 1.0;
  if (step == 0.0) {
    throw InputError("the volume's slices are not evenly spaced (sequences of different thickness, guide Table 1): "
                     "no affine maps the voxel index to the CT frame; use slice_positions (the CT-frame position of "
                     "voxel (0, 0, k)) or resample_volume(volume, spacing) for a uniform grid");
  }
  Eigen::Matrix4d affine = Eigen::Matrix4d::Identity();
  affine.block<3, 1>(0, 0) = volume.direction.col(0) * volume.column_spacing;
  affine.block<3, 1>(0, 1) = volume.direction.col(1) * volume.row_spacing;
  affine.block<3, 1>(0, 2) = volume.direction.col(2) * step;
  affine.block<3, 1>(0, 3) = volume.origin;
  return affine;
}

py::dict dataset_info(const CtDataset& d) {
  py::list sequences;
  for (const DicomSeries& s : d.series) {
    const DicomSlice& first = s.slices.front();
    py::dict sequence;
    sequence["series_uid"] = s.series_uid;
    sequence["series_number"] = s.series_number;
    sequence["description"] = s.description;
    sequence["slices"] = s.slices.size();
    sequence["thickness"] = s.thickness;
    sequence["spacing"] = s.spacing;
    sequence["pixel_spacing"] = py::make_tuple(first.row_spacing, first.column_spacing);
    sequence["size"] = py::make_tuple(first.columns, first.rows);
    sequence["z_range"] = py::make_tuple(s.positions.front(), s.positions.back());
    sequence["tilt_degrees"] = s.tilt_degrees;
    sequence["transfer_syntax"] = first.transfer_syntax;
    sequence["problems"] = s.problems;
    sequences.append(sequence);
  }
  py::dict out;
  out["study_uid"] = d.study_uid;
  out["frame_of_reference_uid"] = d.frame_of_reference_uid;
  out["z_range"] = py::make_tuple(d.first_position, d.last_position);
  out["coverage"] = d.coverage();
  out["stacked_slices"] = stack_slices(d).size();
  out["sequences"] = sequences;
  out["problems"] = d.problems;
  return out;
}

Volume read_ct_warning(const std::filesystem::path& path, const CtDatasetChoice& choice, std::size_t threads) {
  std::vector<std::string> notes;
  Volume volume;
  {
    py::gil_scoped_release release;
    volume = read_ct(path, choice, notes, threads);
  }
  for (const auto& note : notes) warn(note);
  return volume;
}

Eigen::Vector3d spacing_of(const std::variant<double, std::vector<double>>& spacing) {
  if (const auto* one = std::get_if<double>(&spacing)) return Eigen::Vector3d::Constant(*one);
  const auto& three = std::get<std::vector<double>>(spacing);
  if (three.size() != 3) throw py::value_error("spacing: expected MM or (x, y, z) in mm");
  return {three[0], three[1], three[2]};
}

SlabMode slab_mode_of(const std::string& name) {
  if (name == "mip") return SlabMode::mip;
  if (name == "mean") return SlabMode::mean;
  throw py::value_error("slab_mode '" + name + "': expected 'mip' or 'mean'");
}

SlicePlane plane_of(const Volume& volume, const std::variant<SlicePlane, std::string>& plane, std::optional<double> at) {
  if (const auto* given = std::get_if<SlicePlane>(&plane)) {
    if (at) throw py::value_error("at: only with a plane given by name ('axial', 'frontal', 'sagittal')");
    return *given;
  }
  const PlaneKind kind = parse_plane_kind(std::get<std::string>(plane));
  return standard_plane(volume, kind, at ? *at : centre_coordinate(volume, kind));
}

Fiducial make_fiducial(std::size_t number, const InputArray& centre, double radius, double peak_hu, std::size_t voxels) {
  return Fiducial{number, to_vector3(centre, "centre"), radius, peak_hu, voxels};
}

}  // namespace

void bind_imaging(py::module_& m) {
  py::class_<Volume> volume(
      m, "Volume",
      "A CT dataset stacked into one block of int16 HU in the CT frame (guide chapter II, §3.2): DICOM\n"
      "patient coordinates (LPS: +x the patient's left, +y posterior, +z head), mm, named by the\n"
      "FrameOfReferenceUID. Index order: array[k, j, i] is column i, row j, slice k. Slices keep their\n"
      "true positions: where 1 mm and 3 mm sequences meet (Table 1) they are not evenly spaced, and\n"
      "then only slice_positions/slice_offsets give the geometry along the normal (affine raises).");
  volume
      .def_readonly("frame_of_reference_uid", &Volume::frame_of_reference_uid,
                    "FrameOfReferenceUID of the CT frame; '' if the files had none.")
      .def_property_readonly(
          "shape", [](const Volume& v) { return py::make_tuple(v.slices, v.rows, v.columns); },
          "(slices, rows, columns) = (z, y, x): the shape of array.")
      .def_property_readonly(
          "array",
          [](py::object self) {
            auto& v = self.cast<Volume&>();
            const auto columns = static_cast<py::ssize_t>(v.columns), rows = static_cast<py::ssize_t>(v.rows);
            return view<std::int16_t>(v.voxels.data(), {static_cast<py::ssize_t>(v.slices), rows, columns},
                                      {rows * columns, columns, 1}, self);
          },
          "The voxels, int16 HU, shape (slices, rows, columns) = (z, y, x): a view of the volume's memory\n"
          "(no copy, .base is the Volume); writing to it changes the volume (reslice, sample and the\n"
          "writers see the change).")
      .def_property_readonly(
          "origin", [](const Volume& v) { return to_numpy(v.origin); },
          "CT-frame centre of voxel (0, 0, 0), mm: the ImagePositionPatient of the first slice.")
      .def_property_readonly(
          "direction", [](const Volume& v) { return to_numpy(v.direction); },
          "Unit axes in the CT frame as columns: the DICOM row direction (increasing column index i),\n"
          "the column direction (increasing row index j), their cross product (the slice normal, k).")
      .def_property_readonly(
          "spacing",
          [](const Volume& v) {
            const double step = v.slices > 1 ? uniform_slice_spacing(v) : 0.0;
            return to_numpy(Eigen::Vector3d(v.column_spacing, v.row_spacing,
                                            step > 0 ? step : std::numeric_limits<double>::quiet_NaN()));
          },
          "(column, row, slice) spacing, mm: DICOM PixelSpacing[1], PixelSpacing[0], then the slice step,\n"
          "NaN when the slices are not evenly spaced (or there is one).")
      .def_property_readonly(
          "slice_offsets",
          [](py::object self) {
            auto& v = self.cast<Volume&>();
            return read_only(view<double>(v.slice_offsets.data(), {static_cast<py::ssize_t>(v.slices)}, {1}, self));
          },
          "Distance of each slice from the first along the normal, mm (offsets[0] = 0, increasing):\n"
          "a read-only view of the volume's memory.")
      .def_property_readonly(
          "slice_positions",
          [](const Volume& v) {
            std::vector<Eigen::Vector3d> positions(v.slices);
            for (std::size_t k = 0; k < v.slices; ++k) positions[k] = voxel_position(v, 0, 0, k);
            return owning_array<double>(std::move(positions), {static_cast<py::ssize_t>(v.slices), 3}, {3, 1});
          },
          "CT-frame position of voxel (0, 0, k) of every slice, shape (slices, 3), mm: the\n"
          "ImagePositionPatient of each stacked slice.")
      .def_property_readonly(
          "affine", [](const Volume& v) { return to_numpy(volume_affine(v)); },
          "The 4 x 4 matrix from the voxel index [i, j, k, 1] (i column, j row, k slice: array[k, j, i])\n"
          "to the CT frame (LPS), mm: columns direction * spacing, last column the origin (one slice: a 1 mm\n"
          "step along the normal). InputError when the slices are not evenly spaced (guide Table 1): use\n"
          "slice_positions, or resample_volume().")
      .def(
          "sample",
          [](const Volume& v, const InputArray& points) {
            const auto at = to_points(points, "sample");
            std::vector<float> hu(at.size());
            {
              py::gil_scoped_release release;
              const VolumeSampler sampler(v);
              std::size_t hint = 0;
              for (std::size_t i = 0; i < at.size(); ++i) hu[i] = sampler.at(at[i], hint);
            }
            return owning_array<float>(std::move(hu), {static_cast<py::ssize_t>(at.size())}, {1});
          },
          py::arg("points"),
          "Guide chapter II (a CT dataset as a volume): "
          "HU at CT-frame points (shape (n, 3), mm), trilinear across the true slice positions (guide\n"
          "Figure 1; imaging/volume_sampler.h): shape (n,) float32, NaN outside the voxel centres.")
      .def("__repr__", [](const Volume& v) {
        return "<vakhum.Volume " + std::to_string(v.columns) + " x " + std::to_string(v.rows) + " x " +
               std::to_string(v.slices) + " (columns x rows x slices), frame " +
               (v.frame_of_reference_uid.empty() ? "(none)" : v.frame_of_reference_uid) + ">";
      });

  m.def(
      "ct_datasets",
      [](const std::filesystem::path& folder, std::size_t threads) {
        std::vector<std::string> problems;
        std::vector<CtDataset> datasets;
        {
          py::gil_scoped_release release;
          if (volume_file_format(folder)) {
            throw InputError(folder.string() + " is one volume file (NRRD or NIfTI), not DICOM: read_ct reads it");
          }
          CtInput input = open_ct(folder, threads);
          datasets = std::move(input.datasets);
          problems = std::move(input.notes);
        }
        for (const auto& problem : problems) warn(problem);
        py::list out;
        for (const auto& d : datasets) out.append(dataset_info(d));
        return out;
      },
      py::arg("folder"), py::arg("threads") = 0,
      "The CT datasets of a folder (guide chapter II, Table 1; searched recursively, zip archives\n"
      "included), as `vakhum ct info --json` lists them: one dict per dataset (study_uid,\n"
      "frame_of_reference_uid, z_range and coverage in mm, stacked_slices, sequences with their\n"
      "thickness, spacing, pixel_spacing (row, column) mm, size, z_range, problems). Files that are not\n"
      "images are reported as warnings. InputError if there is no CT image.");
  m.def("read_ct", &read_ct_warning, py::arg("folder"), py::arg("dataset") = std::size_t{1}, py::arg("threads") = 0,
        "The CT dataset of a folder (guide chapter II; a folder, a zip archive or one file; or one NRRD\n"
        "or NIfTI volume file, dataset 1) as a Volume:\n"
        "its sequences stacked in the CT frame, thinner slices winning where they overlap (Table 1).\n"
        "dataset: the number from 1 as ct_datasets() lists them (`vakhum ct slice --dataset`), or the\n"
        "dataset's StudyInstanceUID or FrameOfReferenceUID. Problems found (gaps, duplicate positions,\n"
        "files left out) are reported as warnings. threads: 0 = all cores.");
  m.def("resample_volume",
        [](const Volume& v, const std::variant<double, std::vector<double>>& spacing) {
          const Eigen::Vector3d step = spacing_of(spacing);
          py::gil_scoped_release release;
          return resample_volume(v, step);
        },
        py::arg("volume"), py::arg("spacing"),
        "The volume on a uniform grid (imaging/volume_resampling.h): same origin and axes (the CT frame,\n"
        "§3.2), every spacing mm (one number, or (column, row, slice)); trilinear across the true slice\n"
        "positions, rounded to the nearest HU. What `vakhum ct export --spacing` does.");
  m.def("read_nrrd", &read_nrrd, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter II (a CT dataset as a volume): "
        "Reads a 3-D int16 NRRD (attached header, raw or gzip, LPS or RAS space, converted to LPS) as a Volume.");
  m.def("write_nrrd", &write_nrrd, py::arg("volume"), py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter II (a CT dataset as a volume): "
        "Writes the volume as NRRD (3D Slicer; `vakhum ct export -o X.nrrd`): int16, space LPS, space\n"
        "directions = spacing x axes, space origin = centre of voxel (0,0,0), mm, atomically. InputError\n"
        "for unevenly spaced slices: resample_volume() first.");
  m.def("read_nifti", &read_nifti, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter II (a CT dataset as a volume): "
        "Reads a 3-D int16 NIfTI-1 file (.nii or .nii.gz) as a Volume (RAS converted to LPS; sform, else\n"
        "qform, else pixdim).");
  m.def("write_nifti", &write_nifti, py::arg("volume"), py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter II (a CT dataset as a volume): "
        "Writes the volume as NIfTI-1 (`vakhum ct export -o X.nii[.gz]`; gzip for .gz): int16 HU, sform and\n"
        "qform in RAS mm (x and y negated from the CT frame's LPS), atomically. InputError for unevenly\n"
        "spaced slices: resample_volume() first.");

  py::class_<SlicePlane>(m, "SlicePlane",
                         "Guide chapter II (slices in any plane): "
                         "A plane of the CT frame (imaging/reslice.h): a point, u along the image columns (left to\n"
                         "right) and v along the rows (top to bottom), unit and orthogonal, mm; normal = u x v.")
      .def(py::init([](const InputArray& point, const InputArray& u, const InputArray& v) {
             return SlicePlane{to_vector3(point, "point"), to_vector3(u, "u"), to_vector3(v, "v")};
           }),
           py::arg("point"), py::arg("u"), py::arg("v"),
           "The plane through point (mm) with image axes u and v (unit, orthogonal; not checked).")
      .def_property_readonly("point", [](const SlicePlane& p) { return to_numpy(p.point); }, "A point of the plane, mm.")
      .def_property_readonly("u", [](const SlicePlane& p) { return to_numpy(p.u); }, "Unit axis along the image columns.")
      .def_property_readonly("v", [](const SlicePlane& p) { return to_numpy(p.v); }, "Unit axis along the image rows.")
      .def_property_readonly("normal", [](const SlicePlane& p) { return to_numpy(p.normal()); }, "u x v.");
  m.def(
      "standard_plane",
      [](const Volume& v, const std::string& kind, std::optional<double> at) {
        const PlaneKind k = parse_plane_kind(kind);
        return standard_plane(v, k, at ? *at : centre_coordinate(v, k));
      },
      py::arg("volume"), py::arg("kind"), py::arg("at") = py::none(),
      "Guide chapter II (slices in any plane): "
      "The 'axial', 'frontal' ('coronal') or 'sagittal' plane at coordinate `at` (mm, CT frame) along\n"
      "the volume axis it is normal to (z, y, x); default the volume's centre. Axial: u = x, v = y (seen\n"
      "from the feet); frontal: u = x, v = -z (head up); sagittal: u = y, v = -z.");
  m.def("oblique_plane",
        [](const Volume& v, const InputArray& point, const InputArray& normal) {
          return oblique_plane(v, to_vector3(point, "point"), to_vector3(normal, "normal"));
        },
        py::arg("volume"), py::arg("point"), py::arg("normal"),
        "Guide chapter II (slices in any plane): "
        "The plane through point normal to normal (mm, CT frame); v is -z (head up) projected onto it.");
  m.def("plane_through",
        [](const Volume& v, const InputArray& a, const InputArray& b, const InputArray& c) {
          return plane_through(v, to_vector3(a, "a"), to_vector3(b, "b"), to_vector3(c, "c"));
        },
        py::arg("volume"), py::arg("a"), py::arg("b"), py::arg("c"),
        "Guide chapter II (slices in any plane): "
        "The plane through three points (mm, CT frame), normal (b - a) x (c - a); InputError if collinear.");

  py::class_<SliceImage>(m, "SliceImage",
                         "Guide chapter II (slices in any plane): "
                         "A resliced image in HU with its place in the CT frame (imaging/reslice.h): pixel (column c,\n"
                         "row r) is at origin + u * c * pixel + v * r * pixel, mm.")
      .def_property_readonly(
          "array",
          [](py::object self) {
            auto& image = self.cast<SliceImage&>();
            const auto width = static_cast<py::ssize_t>(image.width);
            return view<float>(image.hu.data(), {static_cast<py::ssize_t>(image.height), width}, {width, 1}, self);
          },
          "HU, float32, shape (rows, columns): a view (no copy, .base is the SliceImage); -1024 (air) outside\n"
          "the volume.")
      .def_readonly("pixel", &SliceImage::pixel, "Pixel size, mm.")
      .def_property_readonly("origin", [](const SliceImage& s) { return to_numpy(s.origin); },
                             "CT-frame centre of pixel (0, 0), mm.")
      .def_property_readonly("u", [](const SliceImage& s) { return to_numpy(s.u); }, "Unit axis of increasing column.")
      .def_property_readonly("v", [](const SliceImage& s) { return to_numpy(s.v); }, "Unit axis of increasing row.")
      .def_property_readonly(
          "affine",
          [](const SliceImage& s) {
            Eigen::Matrix4d affine = Eigen::Matrix4d::Identity();
            affine.block<3, 1>(0, 0) = s.u * s.pixel;
            affine.block<3, 1>(0, 1) = s.v * s.pixel;
            affine.block<3, 1>(0, 2) = s.u.cross(s.v);
            affine.block<3, 1>(0, 3) = s.origin;
            return to_numpy(affine);
          },
          "The 4 x 4 matrix from [column, row, 0, 1] (array[row, column]) to the CT frame, mm; its third\n"
          "column is the unit normal u x v.");
  m.def(
      "reslice",
      [](const Volume& v, const std::variant<SlicePlane, std::string>& plane, std::optional<double> at, double pixel,
         double slab, const std::string& slab_mode) {
        const SlicePlane p = plane_of(v, plane, at);
        const ResliceOptions options{pixel, slab, slab_mode_of(slab_mode)};
        py::gil_scoped_release release;
        return reslice(v, p, options);
      },
      py::arg("volume"), py::arg("plane") = "frontal", py::arg("at") = py::none(), py::arg("pixel") = 0.0,
      py::arg("slab") = 0.0, py::arg("slab_mode") = "mip",
      "Guide chapter II (slices in any plane): "
      "A slice of the volume in any plane (guide Figure 1), trilinear across the true slice positions,\n"
      "as `vakhum ct slice` makes it: plane a SlicePlane, or 'axial'/'frontal'/'sagittal' at `at` mm\n"
      "(standard_plane). The image covers the volume's projection onto the plane, every `pixel` mm\n"
      "(0: the finer in-plane spacing); slab > 0 mm: a thick slab, 'mip' (maximum) or 'mean'.");

  py::class_<Fiducial>(m, "Fiducial",
                       "An aluminium fiducial ball of a CT dataset (guide chapter II, Important note 2; chapter V\n"
                       "§5.2): number, centre (CT frame, mm), radius (mm), peak_hu, voxels.")
      .def(py::init(&make_fiducial), py::arg("number"), py::arg("centre"), py::arg("radius") = 0.0,
           py::arg("peak_hu") = 0.0, py::arg("voxels") = 0, "A ball: number from 1, centre (3,) mm.")
      .def_readonly("number", &Fiducial::number, "From 1: the order found, or the table's n.")
      .def_property_readonly("centre", [](const Fiducial& f) { return to_numpy(f.centre); }, "CT frame, mm.")
      .def_readonly("radius", &Fiducial::radius, "Fitted radius, mm.")
      .def_readonly("peak_hu", &Fiducial::peak_hu, "The largest voxel value of the ball, HU.")
      .def_readonly("voxels", &Fiducial::voxels, "Voxels at or above the threshold in its component.")
      .def("__repr__", [](const Fiducial& f) {
        return "<vakhum.Fiducial " + std::to_string(f.number) + " at (" + std::to_string(f.centre.x()) + ", " +
               std::to_string(f.centre.y()) + ", " + std::to_string(f.centre.z()) + ") mm>";
      });
  m.def(
      "find_fiducials",
      [](const Volume& v, double min_hu, double ball_hu, double min_radius, double max_radius, std::size_t threads) {
        const FiducialSearch search{min_hu, ball_hu, min_radius, max_radius, threads};
        py::gil_scoped_release release;
        return find_fiducials(v, search).fiducials;
      },
      py::arg("volume"), py::arg("min_hu") = 2000.0, py::arg("ball_hu") = 2500.0, py::arg("min_radius") = 1.0,
      py::arg("max_radius") = 5.0, py::arg("threads") = 0,
      "Guide chapter V (the fiducials that give C_low->up): "
      "The aluminium balls of a volume (`vakhum ct fiducials`; docs/fiducials.md): components at or\n"
      "above min_hu HU, each centre a sub-voxel least-squares fit of a partial-volume sphere model in\n"
      "the CT frame, mm; ordered by slice, row, column. InputError when the threshold takes in bone.");
  m.def("read_fiducial_table", &read_fiducial_table, py::arg("path"),
        "Guide chapter V (the fiducials that give C_low->up): "
        "Reads a fiducial table (docs/fiducials.md: columns n x y z radius peak_hu voxels, CT frame, mm).");
  m.def("write_fiducial_table", &write_fiducial_table, py::arg("fiducials"), py::arg("path"), py::arg("comment") = "",
        "Guide chapter V (the fiducials that give C_low->up): "
        "Writes a fiducial table (docs/fiducials.md) atomically, as `vakhum ct fiducials -o` does.");
}

}  // namespace vakhum::python
