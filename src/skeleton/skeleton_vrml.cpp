// The full lower-limb skeleton in VRML97 (guide §5.1, chapter V):
// Inline (ISO/IEC 14772-1 §6.25) of each bone file, Transform (§6.52) for
// the lower dataset.
#include "vakhum/skeleton/skeleton_vrml.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {
namespace {

Eigen::Vector4d axis_angle(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d v = rotation_vector_from_matrix(rotation);
  const double angle = v.norm();
  if (angle == 0.0) return {0, 0, 1, 0};
  const Eigen::Vector3d axis = v / angle;
  return {axis.x(), axis.y(), axis.z(), angle};
}

std::string numbers(const Eigen::VectorXd& v) {
  std::string out;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) out += ' ';
    out += format_shortest(v[i]);
  }
  return out;
}

// The url of `file` seen from the folder of the output, '/'-separated.
std::string relative_url(const std::filesystem::path& file, const std::filesystem::path& output) {
  const std::filesystem::path from = std::filesystem::absolute(output).parent_path();
  std::filesystem::path relative = std::filesystem::absolute(file).lexically_normal().lexically_relative(from);
  if (relative.empty()) relative = std::filesystem::absolute(file);
  std::string url = relative.generic_string();
  if (url.find('"') != std::string::npos || url.find('\\') != std::string::npos) {
    throw InputError(file.string() + ": a VRML url cannot hold '\"' or '\\'");
  }
  return url;
}

// The NavigationInfo and Viewpoint that frame the whole skeleton from the
// subject's right side, in the upper CT frame (mm): the CT's long axis is z;
// "up" is the side of z where the upper dataset lies (DICOM's +z, superior,
// with one dataset only); the front is -y (y posterior, the patient supine,
// DICOM); the subject's right is front x up. The camera looks from the right
// with the front to the right of the picture, as in the animations.
std::string side_viewpoint_text(const Eigen::AlignedBox3d& up_box, const Eigen::AlignedBox3d& low_box) {
  Eigen::AlignedBox3d box = up_box;
  box.extend(low_box);
  const double up_sign = !up_box.isEmpty() && !low_box.isEmpty() && up_box.center().z() < low_box.center().z() ? -1.0 : 1.0;
  const Eigen::Vector3d front(0, -1, 0), up(0, 0, up_sign);
  const Eigen::Vector3d right = front.cross(up);
  Eigen::Matrix3d camera;  // columns: the picture's x (right), y (up), z (towards the viewer)
  camera.col(0) = front;
  camera.col(1) = up;
  camera.col(2) = right;
  const Eigen::Vector3d size = box.sizes();
  constexpr double field_of_view = 0.7853981633974483;  // pi/4, the VRML default
  const double across = std::max(std::abs(size.dot(front)), std::abs(size.dot(up)));
  const double depth = std::abs(size.dot(right));
  const double distance = 0.5 * across / std::tan(0.5 * field_of_view) * 1.15 + 0.5 * depth;
  const Eigen::Vector3d position = box.center() + right * distance;
  return "\n# The whole skeleton seen from the subject's right side\n"
         "NavigationInfo { type [ \"EXAMINE\" \"ANY\" ] headlight TRUE }\n"
         "Viewpoint {\n  description \"right side, the whole skeleton\"\n  position " + numbers(position) +
         "\n  orientation " + numbers(axis_angle(camera)) + "\n  fieldOfView " + format_shortest(field_of_view) + "\n}\n";
}

}  // namespace

VrmlTransformFields vrml_transform_fields(const Eigen::Matrix4d& matrix, bool rigid) {
  VrmlTransformFields fields;
  fields.translation = matrix.topRightCorner<3, 1>();
  const Eigen::Matrix3d l = matrix.topLeftCorner<3, 3>();
  if (rigid) {
    fields.rotation = axis_angle(l);
    return fields;
  }
  const double det = l.determinant();
  if (!(det > 0.0)) {
    throw InputError("the alignment has det = " + format_rounded(det, 9) +
                     ": a mirror or a singular matrix cannot be a VRML Transform, whose scales are positive");
  }
  // Polar decomposition L = Q P: P = (L^T L)^1/2 = V S V^T, Q = L P^-1.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(l.transpose() * l);
  Eigen::Matrix3d v = solver.eigenvectors();
  if (v.determinant() < 0.0) v.col(2) *= -1.0;  // scaleOrientation is a rotation
  const Eigen::Vector3d s = solver.eigenvalues().cwiseSqrt();
  const Eigen::Matrix3d q = l * v * s.cwiseInverse().asDiagonal() * v.transpose();
  fields.rotation = axis_angle(q);
  fields.scale = s;
  fields.scale_orientation = axis_angle(v);
  return fields;
}

std::vector<std::filesystem::path> write_skeleton_vrml(const std::vector<std::filesystem::path>& up,
                                                       const std::vector<std::filesystem::path>& low,
                                                       const Alignment& alignment,
                                                       const std::filesystem::path& output,
                                                       const SkeletonVrmlOptions& options) {
  // 1. Every check first: nothing is written for bad input.
  // Errors about C name the alignment's file, not the output.
  const std::string alignment_name = alignment.source.empty() ? std::string("the alignment") : alignment.source;
  const bool rigid = is_rigid(rigidity(alignment.matrix));
  if (!rigid && !options.allow_nonrigid) rigid_alignment(alignment.matrix, alignment_name);  // throws, with numbers
  const Eigen::Matrix4d matrix = [&] {
    if (!rigid) return alignment.matrix;
    const RigidTransform c = rigid_alignment(alignment.matrix, alignment_name);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = c.rotation;
    m.topRightCorner<3, 1>() = c.translation;
    return m;
  }();
  const VrmlTransformFields transform = [&] {
    try {
      return vrml_transform_fields(matrix, rigid);
    } catch (const InputError& error) {  // a mirroring C
      throw InputError(alignment_name + ": " + error.what());
    }
  }();
  std::string stem = output.filename().string();
  stem = stem.substr(0, stem.find('.'));
  const std::filesystem::path converted_folder = output.parent_path() / (stem + "_bones");
  struct Bone {
    std::filesystem::path file;       // what the Inline names
    std::filesystem::path source;     // the input
    bool convert = false;
    TriMesh mesh;                     // read once: for the Viewpoint, and converted
  };
  const auto plan = [&](const std::vector<std::filesystem::path>& files) {
    std::vector<Bone> bones;
    for (const std::filesystem::path& file : files) {
      if (!is_input_file(file)) throw InputError(file.string() + ": no such bone file");
      // A viewer cannot Inline an archive member: members are converted too.
      Bone bone{file, file, archive_location(file) || detect_mesh_format(file) != MeshFormat::vrml, read_mesh(file)};
      if (bone.convert) {
        std::string name = file.filename().string();
        bone.file = converted_folder / (name.substr(0, name.find('.')) + ".wrl");
      }
      bones.push_back(std::move(bone));
    }
    return bones;
  };
  const std::vector<Bone> up_bones = plan(up);
  const std::vector<Bone> low_bones = plan(low);
  if (up_bones.empty() && low_bones.empty()) throw InputError(output.string() + ": no bone files given");
  const auto skeleton_viewpoint = [](const std::vector<Bone>& upper, const std::vector<Bone>& lower,
                                     const Eigen::Matrix4d& c) {
    Eigen::AlignedBox3d up_box, low_box;
    for (const Bone& bone : upper) {
      for (const Eigen::Vector3d& p : bone.mesh.vertices) up_box.extend(p);
    }
    for (const Bone& bone : lower) {
      for (const Eigen::Vector3d& p : bone.mesh.vertices) low_box.extend(c.topLeftCorner<3, 3>() * p + c.topRightCorner<3, 1>());
    }
    return side_viewpoint_text(up_box, low_box);
  };

  // 2. The scene text.
  std::string text = "#VRML V2.0 utf8\n"
                     "# Full lower-limb skeleton (VAKHUM guide §5.1), written by vakhum skeleton vrml.\n"
                     "# The bone files are Inlined in their own CT frames; the lower dataset is moved\n"
                     "# into the upper CT frame by C_" + alignment.from_frame + "->" + alignment.to_frame + ":\n";
  for (int r = 0; r < 3; ++r) text += "#   " + numbers(alignment.matrix.row(r).transpose()) + "\n";
  const auto inlines = [&](const std::vector<Bone>& bones, const std::string& indent) {
    std::string out;
    for (const Bone& bone : bones) out += indent + "Inline { url \"" + relative_url(bone.file, output) + "\" }\n";
    return out;
  };
  text += "\n# Upper dataset (" + alignment.to_frame + "), untouched\nGroup {\n  children [\n" + inlines(up_bones, "    ") +
          "  ]\n}\n";
  text += "\n# Lower dataset (" + alignment.from_frame + ") in the " + alignment.to_frame + " frame: D = C . D_" +
          alignment.from_frame + "\nTransform {\n  translation " + numbers(transform.translation) + "\n  rotation " +
          numbers(transform.rotation) + "\n";
  if (!rigid) {
    text += "  scale " + numbers(transform.scale) + "\n  scaleOrientation " + numbers(transform.scale_orientation) + "\n";
  }
  text += "  children [\n" + inlines(low_bones, "    ") + "  ]\n}\n";
  text += skeleton_viewpoint(up_bones, low_bones, matrix);

  // 3. Converted bones, then the scene, committed together: a failure
  // leaves neither the scene nor any converted bone (io/atomic_output.h).
  OutputSet outputs;
  const std::filesystem::path scene = outputs.add(output);
  std::vector<std::filesystem::path> written;
  for (const auto* bones : {&up_bones, &low_bones}) {
    for (const Bone& bone : *bones) {
      if (!bone.convert) continue;
      write_mesh(bone.mesh, outputs.add(bone.file, {.create_parents = true}));
      written.push_back(bone.file);
    }
  }
  write_file_atomically(scene, text);
  outputs.commit();
  written.push_back(output);
  return written;
}

}  // namespace vakhum
