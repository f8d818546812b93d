// Chapter V and the simulation writers of chapter VI: the alignment C_low->up
// of two CT datasets (§5.2) from their fiducial balls, the Table 3
// registration of bones (§6.4, Eq. 9), the full skeleton, and the animated
// humanoid as H-Anim VRML97, X3D or glTF binary, with the bake of every bone
// vertex. Meshes cross as (n, 3) vertex and (m, 3) triangle arrays (mm) or as
// file paths; matrices as 4 x 4 homogeneous arrays.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bindings.h"
#include "vakhum/imaging/find_fiducials.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/missing_motion.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/animation_file.h"
#include "vakhum/skeleton/bake.h"
#include "vakhum/skeleton/bone_names.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/fiducial_alignment.h"
#include "vakhum/skeleton/full_skeleton.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/skeleton/skeleton_vrml.h"
#include "vakhum/skeleton/trial_animation.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum::python {
namespace {

namespace fs = std::filesystem;
using InputArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

Eigen::Matrix4d matrix4_of(const InputArray& matrix, const char* what) {
  if (matrix.ndim() != 2 || matrix.shape(0) != 4 || matrix.shape(1) != 4) {
    throw py::value_error(std::string(what) + ": expected a 4 x 4 homogeneous matrix (mm)");
  }
  Eigen::Matrix4d out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out(i, j) = matrix.at(i, j);
  return out;
}

// Balls given as Fiducial objects, or as centres (n, 3) numbered from 1.
using Balls = std::variant<std::vector<Fiducial>, InputArray>;
std::vector<Fiducial> balls_of(const Balls& balls, const char* what) {
  if (const auto* given = std::get_if<std::vector<Fiducial>>(&balls)) return *given;
  std::vector<Fiducial> out;
  for (const Eigen::Vector3d& centre : to_points(std::get<InputArray>(balls), what)) {
    out.push_back(Fiducial{out.size() + 1, centre, 0.0, 0.0, 0});
  }
  return out;
}

// The vertices (n, 3) and triangles (m, 3) of a mesh as arrays over its buffers, kept alive by `owner`.
py::array_t<double> vertex_view(TriMesh& mesh, py::handle owner) {
  const auto v = static_cast<py::ssize_t>(mesh.vertices.size());
  return view<double>(v == 0 ? nullptr : mesh.vertices.front().data(), {v, 3}, {3, 1}, owner);
}
py::array_t<std::uint32_t> triangle_view(TriMesh& mesh, py::handle owner) {
  const auto f = static_cast<py::ssize_t>(mesh.triangles.size());
  return view<std::uint32_t>(f == 0 ? nullptr : mesh.triangles.front().data(), {f, 3}, {3, 1}, owner);
}

TriMesh mesh_of(const InputArray& vertices, const std::optional<IndexArray>& faces) {
  TriMesh mesh;
  mesh.vertices = to_points(vertices, "vertices");
  if (faces) {
    if (faces->ndim() != 2 || faces->shape(1) != 3) throw py::value_error("faces: expected shape (m, 3)");
    mesh.triangles.resize(static_cast<std::size_t>(faces->shape(0)));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      for (std::size_t c = 0; c < 3; ++c) {
        const std::int64_t index = faces->data()[3 * t + c];
        if (index < 0 || static_cast<std::size_t>(index) >= mesh.vertices.size()) {
          throw py::value_error("faces: row " + std::to_string(t) + " names vertex " + std::to_string(index) +
                                " of " + std::to_string(mesh.vertices.size()));
        }
        mesh.triangles[t][c] = static_cast<std::uint32_t>(index);
      }
    }
  }
  return mesh;
}

// {file: segment} -> the library's assignment, every segment spelling checked (parse_bone_assignment).
BoneAssignment assignment_of(const std::map<std::string, std::string>& assign) {
  std::vector<std::string> entries;
  for (const auto& [file, segment] : assign) entries.push_back(file + "=" + segment);
  return parse_bone_assignment(entries);
}

// Eq. 9 for every bone file (no Python object touched: callable with the GIL released).
std::vector<PosedBone> registered(const RegistrationTable& table, const std::vector<fs::path>& meshes,
                                  const std::string& subject, const BoneAssignment& overrides,
                                  const std::string& table_name) {
  return register_bones(table, choose_subject(table, subject, table_name), meshes, overrides);
}

// OutputPathError unless the output names a writer by its extension
// (animation_file.h), before any input is read.
void check_animation_output(const fs::path& output) {
  check_output_path(output, {.extensions = animation_extensions});
}

py::dict animation_summary(const Animation& animation, const fs::path& output) {
  py::list joints;
  for (std::size_t j = 0; j < animation.joints.size(); ++j) {
    const AnimationJoint& joint = animation.joints[j];
    py::dict entry;
    entry["joint"] = joint.name;
    entry["segment"] = joint.segment_name;
    entry["pgd_segment"] = joint.segment_code;
    entry["center_mm"] = to_numpy(joint.center);
    entry["moves"] = joint_moves(animation, j);
    entry["shapes"] = joint.shapes.size();
    joints.append(entry);
  }
  py::dict out;
  out["output"] = output;
  out["frames"] = animation.frames;
  out["interval"] = animation.interval;
  out["duration"] = animation.duration();
  out["joints"] = joints;
  return out;
}

py::dict animate(const std::variant<fs::path, Trial>& trial_or_path, const fs::path& output,
                 const std::optional<fs::path>& registration, const std::vector<fs::path>& meshes,
                 const std::string& subject, const std::map<std::string, std::string>& assign, double smooth_hz,
                 bool ground, bool allow_missing, std::optional<std::string> name) {
  if (registration.has_value() == meshes.empty()) throw py::value_error("registration and meshes go together");
  check_animation_output(output);
  const auto* path = std::get_if<fs::path>(&trial_or_path);
  const std::string source = path != nullptr ? path->string() : "the trial";
  if (!name) name = path != nullptr ? path->stem().string() : "trial";
  const BoneAssignment overrides = assignment_of(assign);
  std::vector<MissingMotion> missing;
  TrialAnimation made;
  {
    py::gil_scoped_release release;
    Trial trial = path != nullptr ? read_pgd(*path) : std::get<Trial>(trial_or_path);
    missing = humanoid_segments_without_motion(trial);
    if (!missing.empty() && !allow_missing) {
      std::string what;
      for (const MissingMotion& m : missing) what += (what.empty() ? "" : "; ") + describe_missing_motion(m);
      throw InputError(source + ": " + what + ": cannot move (Eq. 4-5 need both records); allow_missing=True " +
                       "goes on without drawing it");
    }
    std::vector<PosedBone> bones;
    if (registration) {
      bones = registered(read_registration_table(*registration), meshes, subject, overrides, registration->string());
    }
    made = trial_animation(std::move(trial), *name, std::move(bones), smooth_hz);
    write_animation_file(made.animation, made.style, output, {.ground = ground});
  }
  for (const MissingMotion& m : missing) warn(source + ": " + describe_missing_motion(m) + ": not drawn");
  for (const PosedBone& bone : made.bones_not_drawn) {
    warn("bone " + bone.name + " moves with segment " + bone.segment + ": not drawn");
  }
  return animation_summary(made.animation, output);
}

py::dict bake_summary(const BakeSummary& s) {
  py::dict out;
  out["frames"] = s.frames;
  out["interval"] = s.interval;
  out["bones"] = s.bones;
  out["vertices"] = s.vertices;
  out["triangles"] = s.triangles;
  out["bytes"] = s.bytes;
  return out;
}

std::vector<AnimationShape> shapes_of(const std::vector<fs::path>& files) {
  std::vector<AnimationShape> shapes;
  for (const fs::path& file : files) shapes.push_back({file.stem().string(), read_mesh(file)});
  return shapes;
}

}  // namespace

void bind_skeleton(py::module_& m) {
  py::class_<Alignment>(m, "Alignment",
                        "The alignment C_low->up of two CT datasets of a subject (guide chapter V, §5.2): the 4 x 4\n"
                        "homogeneous matrix (mm) mapping points of the lower dataset's CT frame into the upper one's,\n"
                        "D_low->up = C . D_low. File format: docs/alignment-format.md.")
      .def(py::init([](const InputArray& matrix, std::string from_frame, std::string to_frame) {
             return Alignment{std::move(from_frame), std::move(to_frame), matrix4_of(matrix, "matrix"), ""};
           }),
           py::arg("matrix") = to_numpy(Eigen::Matrix4d(Eigen::Matrix4d::Identity())), py::arg("from_frame") = "low",
           py::arg("to_frame") = "up", "An alignment from its 4 x 4 matrix (mm) and the names of its frames.")
      .def_property(
          "matrix", [](const Alignment& a) { return to_numpy(a.matrix); },
          [](Alignment& a, const InputArray& matrix) { a.matrix = matrix4_of(matrix, "matrix"); },
          "C_low->up, 4 x 4, last row 0 0 0 1, translation in mm (a copy; assign to change it).")
      .def_readwrite("from_frame", &Alignment::from_frame, "The frame C maps from ('low').")
      .def_readwrite("to_frame", &Alignment::to_frame, "The frame C maps to ('up').")
      .def_readonly("source", &Alignment::source, "The file it was read from; '' if made in code.")
      .def_property_readonly(
          "rigidity",
          [](const Alignment& a) {
            const Rigidity r = rigidity(a.matrix);
            return py::make_tuple(r.orthogonality_error, r.determinant, is_rigid(r));
          },
          "(||L^T L - I||, det L, rigid): how far the linear part L is from a rotation; rigid when both\n"
          "errors are within 1e-4.");
  m.def("read_alignment", &read_alignment, py::arg("path"),
        "Guide chapter V (C_low->up): "
        "Reads an alignment file (docs/alignment-format.md); ParseError naming the file and line.");
  m.def("parse_alignment", &parse_alignment, py::arg("text"), py::arg("name") = "<string>",
        "Guide chapter V (C_low->up): "
        "Parses alignment text; name is the file name used in messages.");
  m.def("format_alignment", &format_alignment, py::arg("alignment"),
        "Guide chapter V (C_low->up): "
        "The canonical alignment text: a comment, `from LOW to UP`, 4 rows of 4 numbers (each the shortest\n"
        "text that reads back exactly).");
  m.def("write_alignment", &write_alignment, py::arg("alignment"), py::arg("path"),
        "Guide chapter V (C_low->up): "
        "Writes format_alignment() atomically.");
  m.def("inverse_alignment", &inverse_alignment, py::arg("alignment"),
        "Guide chapter V (C_low->up): "
        "C^-1: the alignment up -> low, frames swapped (a general inverse; InputError if singular).");
  m.def(
      "align_mesh",
      [](const InputArray& vertices, const InputArray& matrix, std::optional<IndexArray> faces) -> py::object {
        TriMesh mesh = mesh_of(vertices, faces);
        const Eigen::Matrix4d c = matrix4_of(matrix, "matrix");
        {
          py::gil_scoped_release release;
          mesh = align_mesh(mesh, c);
        }
        const auto v = static_cast<py::ssize_t>(mesh.vertices.size()), f = static_cast<py::ssize_t>(mesh.triangles.size());
        py::array_t<double> moved = owning_array<double>(std::move(mesh.vertices), {v, 3}, {3, 1});
        if (!faces) return moved;
        return py::make_tuple(moved, owning_array<std::uint32_t>(std::move(mesh.triangles), {f, 3}, {3, 1}));
      },
      py::arg("vertices"), py::arg("matrix"), py::arg("faces") = py::none(),
      "Points (n, 3) mm mapped by a 4 x 4 matrix, p -> L p + t (§5.2: D_low->up = C . D_low; also Eq. 9\n"
      "with ct_to_kinematics' matrix). With faces (m, 3): returns (vertices, faces), the triangles\n"
      "reversed when det L < 0 so that they stay counter-clockwise seen from outside.");

  py::class_<FiducialAlignment>(m, "FiducialAlignment",
                                "C_low->up fitted to the fiducial balls both datasets see (§5.2; docs/fiducials.md).")
      .def_property_readonly(
          "matrix",
          [](const FiducialAlignment& f) {
            return to_matrix4(f.low_to_up);
          },
          "C_low->up, 4 x 4: p_up = R p_low + d, mm (Umeyama 1991, no scale).")
      .def_property_readonly(
          "pairs",
          [](const FiducialAlignment& f) {
            py::array_t<std::int64_t> out({static_cast<py::ssize_t>(f.pairs.size()), py::ssize_t{2}});
            for (std::size_t i = 0; i < f.pairs.size(); ++i) {
              out.mutable_at(i, 0) = static_cast<std::int64_t>(f.pairs[i].low);
              out.mutable_at(i, 1) = static_cast<std::int64_t>(f.pairs[i].up);
            }
            return out;
          },
          "The matched balls, shape (k, 2): (index into low, index into up), by low index.")
      .def_property_readonly(
          "residuals",
          [](const FiducialAlignment& f) {
            std::vector<double> r;
            for (const auto& p : f.pairs) r.push_back(p.residual);
            return owning_array<double>(std::move(r), {static_cast<py::ssize_t>(f.pairs.size())}, {1});
          },
          "|C low - up| of each pair, mm.")
      .def_readonly("rms", &FiducialAlignment::rms, "Root mean square of the residuals, mm.")
      .def_readonly("unmatched_low", &FiducialAlignment::unmatched_low, "Indices of the low balls left unmatched.")
      .def_readonly("unmatched_up", &FiducialAlignment::unmatched_up, "Indices of the up balls left unmatched.")
      .def_property_readonly(
          "alignment",
          [](const FiducialAlignment& f) {
            Alignment a;
            a.matrix.topLeftCorner<3, 3>() = f.low_to_up.rotation;
            a.matrix.topRightCorner<3, 1>() = f.low_to_up.translation;
            return a;
          },
          "The fit as an Alignment (low -> up), as `vakhum skeleton align` writes it.");
  m.def(
      "align_fiducials",
      [](const Balls& low, const Balls& up, double tolerance) {
        const auto l = balls_of(low, "low"), u = balls_of(up, "up");
        py::gil_scoped_release release;
        return align_fiducials_low_to_up(l, u, {tolerance});
      },
      py::arg("low"), py::arg("up"), py::arg("tolerance") = 1.0,
      "C_low->up from the fiducial balls of the two CT datasets (guide §5.2; `vakhum skeleton align`):\n"
      "low and up are lists of Fiducial or centres (n, 3) in their CT frames, mm, in any order and with\n"
      "balls the other dataset lacks. The balls are matched by their distances (within tolerance mm)\n"
      "and C fitted by least squares, rotation and translation (Umeyama 1991). InputError when fewer\n"
      "than 3 balls match, they lie on a line, or two matchings fit equally well.");

  py::class_<SegmentRegistration>(m, "SegmentRegistration",
                                  "One row of Table 3 (guide §6.4): theta_CT (deg) and d_CT (mm) of Eq. 9 for a\n"
                                  "subject and segment.")
      .def_readonly("subject", &SegmentRegistration::subject, "The subject ('subject006').")
      .def_readonly("segment", &SegmentRegistration::segment, "The Table 3 segment ('pelvis', 'right_thigh', ...).")
      .def_property_readonly("theta", [](const SegmentRegistration& s) { return to_numpy(s.theta); },
                             "theta_CT, the orientation vector, degrees.")
      .def_property_readonly("translation", [](const SegmentRegistration& s) { return to_numpy(s.translation); },
                             "d_CT, mm.");
  py::class_<RegistrationTable>(m, "RegistrationTable",
                                "Table 3 of the guide (§6.4): the Eq. 9 registration of each subject's segments.")
      .def_readonly("entries", &RegistrationTable::entries, "The rows, in file order.")
      .def_property_readonly("subjects", &table_subjects, "The subjects, in order of first appearance.")
      .def(
          "find",
          [](const RegistrationTable& t, std::string_view subject, std::string_view segment) -> std::optional<SegmentRegistration> {
            const SegmentRegistration* row = find_registration(t, subject, segment);
            if (row == nullptr) return std::nullopt;
            return *row;
          },
          py::arg("subject"), py::arg("segment"),
          "Guide §6.4 (Table 3): "
          "The row of a subject and segment (any spelling: 'S6', 'Right Thigh'), or None.");
  m.def("read_registration_table", &read_registration_table, py::arg("path"),
        "Reads Table 3 (docs/registration-table.md): the guide's printed layout or the TSV\n"
        "`subject segment tx ty tz dx dy dz` (theta deg, d mm).");
  m.def("parse_registration_table", &parse_registration_table, py::arg("text"), py::arg("name") = "<string>",
        "Parses Table 3 text, either layout; name is used in messages.");
  m.def("format_registration_table_tsv", &format_registration_table_tsv, py::arg("table"),
        "Guide §6.4 (Table 3): "
        "The canonical TSV of a registration table.");
  m.def("write_registration_table_tsv", &write_registration_table_tsv, py::arg("table"), py::arg("path"),
        "Guide §6.4 (Table 3): "
        "Writes the canonical TSV atomically.");
  m.def(
      "ct_to_kinematics",
      [](const RegistrationTable& table, std::string_view subject, std::string_view segment) {
        return to_matrix4(ct_to_kinematics(table, subject, segment));
      },
      py::arg("table"), py::arg("subject"), py::arg("segment"),
      "Eq. 9 (guide §6.4): the 4 x 4 matrix [R_CT d_CT; 0 0 0 1] taking a bone from its CT frame into the\n"
      "kinematics reference posture, A_s = R_CT A_CT + d_CT, R_CT = R(theta_CT) by Eq. 2, from the Table 3\n"
      "row of the subject and segment (mm). Apply it to points with align_mesh(points, matrix).");

  py::class_<PosedBone>(m, "PosedBone",
                        "A bone model taken into the kinematics reference posture by Eq. 9 (guide §6.4), with the\n"
                        "PGD segment whose motion it follows.")
      .def_readonly("name", &PosedBone::name, "The bone's name, from its file ('femur_r').")
      .def_readonly("segment", &PosedBone::segment, "PGD segment that moves it: IPE RTH RSH RFO LTH LSH LFO.")
      .def_property_readonly(
          "vertices", [](py::object self) { return vertex_view(self.cast<PosedBone&>().mesh, self); },
          "Vertices (n, 3) float64 in the reference posture, mm: a view (no copy, .base is the bone).")
      .def_property_readonly(
          "faces", [](py::object self) { return triangle_view(self.cast<PosedBone&>().mesh, self); },
          "Triangles (m, 3) uint32, 0-based vertex indices: a view (.base is the bone).");
  m.def(
      "register_bones",
      [](const RegistrationTable& table, const std::vector<fs::path>& meshes, const std::string& subject,
         const std::map<std::string, std::string>& assign) {
        const BoneAssignment overrides = assignment_of(assign);
        py::gil_scoped_release release;
        return registered(table, meshes, subject, overrides, "the registration table");
      },
      py::arg("table"), py::arg("meshes"), py::arg("subject") = "", py::arg("assign") = std::map<std::string, std::string>{},
      "Bone files (STL, SURF, VRML, OBJ, PLY; archive members too) in their CT frame, each moved by Eq. 9\n"
      "of its segment's Table 3 row into the kinematics reference posture (`vakhum skeleton register`):\n"
      "a list of PosedBone. The segment comes from the file name ('femur_r' -> right_thigh, Table 2),\n"
      "or assign = {file: segment}; subject: needed when the table has several.");

  m.def("animate", &animate, py::arg("trial"), py::arg("output"), py::arg("registration") = py::none(),
        py::arg("meshes") = std::vector<fs::path>{}, py::arg("subject") = "",
        py::arg("assign") = std::map<std::string, std::string>{}, py::arg("smooth_hz") = 0.0, py::arg("ground") = false,
        py::arg("allow_missing") = false, py::arg("name") = py::none(),
        "A PGD trial in motion (guide chapter VI, §6.4), as `vakhum animate TRIAL -o OUTPUT` writes it: the\n"
        "§6.1 segments (\"seg\") or, with registration (a Table 3 file) and meshes (bone files in their CT\n"
        "frame), the bones registered by Eq. 9 (\"bon\"), on an H-Anim humanoid whose every segment follows\n"
        "Eq. 4-5. trial: a PGD path or a Trial. The format is the output's extension: .wrl H-Anim 1.1\n"
        "VRML97, .x3d X3D 3.3, .glb glTF 2.0 binary. Units in the files: METRES (H-Anim 1.1 and glTF 2.0\n"
        "say so), mm / 1000, whereas every array of this module is in mm. smooth_hz > 0 low-passes the\n"
        "kinematics first. A humanoid segment without URP or DOF record is refused (InputError) unless\n"
        "allow_missing (then a warning, and it is not drawn). name: the animation's name (default the\n"
        "PGD file's stem). Returns a summary: output, frames, interval (s), duration (s), joints.");
  m.def("simulation_file_name",
        [](std::string_view trial, bool bones, bool smoothed, std::string_view extension) {
          return simulation_file_name(trial, bones ? AnimationStyle::bones : AnimationStyle::segments, smoothed, extension);
        },
        py::arg("trial"), py::arg("bones") = false, py::arg("smoothed") = false, py::arg("extension") = "wrl",
        "The guide's name of a simulation file (chapter I, vakhum_simulation/HANIMsimulation):\n"
        "('walking3', bones=True, smoothed=True) -> 'walking3_bon_sm.wrl'.");
  m.def(
      "bake",
      [](const Trial& trial, const std::vector<PosedBone>& bones, const fs::path& output, std::string_view format) {
        const BakeFormat f = parse_bake_format(format);
        BakeSummary summary;
        {
          py::gil_scoped_release release;
          summary = bake_vertices(trial, bones, output, f);
        }
        return bake_summary(summary);
      },
      py::arg("trial"), py::arg("bones"), py::arg("output"), py::arg("format") = "float32",
      "Every vertex of every bone at every frame, p_n = R_n q + d_n (Eq. 4-5 after Eq. 9), streamed to\n"
      "output (`vakhum animate --bake`; docs/bake-format.md), mm: format 'float32', 'float64' or 'int16' (one\n"
      "binary file) or 'vtk' (a folder: a .pvd and a .vtp per frame). Pass smooth_trial(trial, hz) for\n"
      "the smoothed motion. Returns frames, interval, bones, vertices, triangles, bytes.");
  m.def(
      "full_skeleton",
      [](const std::vector<fs::path>& up, const std::vector<fs::path>& low, const InputArray& low_to_up,
         const fs::path& output, std::string name, bool ground) {
        const Eigen::Matrix4d c = matrix4_of(low_to_up, "low_to_up");
        check_animation_output(output);
        Animation skeleton;
        {
          py::gil_scoped_release release;
          skeleton = full_skeleton(shapes_of(up), shapes_of(low), c, std::move(name));
          check_animation_meshes(skeleton, output);
          write_animation_file(skeleton, AnimationStyle::bones, output, {.ground = ground});
        }
        return animation_summary(skeleton, output);
      },
      py::arg("up"), py::arg("low"), py::arg("low_to_up"), py::arg("output"), py::arg("name") = "skeleton",
      py::arg("ground") = false,
      "The full lower-limb skeleton of a subject (guide §5.2) as one still scene: the bone files of the\n"
      "upper CT dataset as they are, those of the lower one moved by C_low->up (4 x 4, mm), all turned\n"
      "into the animations' axes (y up); written by extension (.wrl, .x3d, .glb) in METRES.");
  m.def("write_skeleton_vrml",
        [](const std::vector<fs::path>& up, const std::vector<fs::path>& low, const Alignment& alignment,
           const fs::path& output, bool allow_nonrigid) {
          py::gil_scoped_release release;
          return write_skeleton_vrml(up, low, alignment, output, {allow_nonrigid});
        },
        py::arg("up"), py::arg("low"), py::arg("alignment"), py::arg("output"), py::arg("allow_nonrigid") = false,
        "The final users' full skeleton of guide §5.1 (`vakhum skeleton vrml`): one VRML97 file Inlining\n"
        "every bone file, the lower ones inside a Transform carrying C_low->up (mm, the bones' own units);\n"
        "non-VRML bones converted next to it. Returns the files written, output last.");
}

}  // namespace vakhum::python
