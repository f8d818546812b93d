// Rotations and rigid transforms (guide §6.2: Eq. 2 and Eq. 3), and the
// small conversions every binding file uses (bindings.h).
#include <string>

#include "bindings.h"
#include "vakhum/geometry/rotation_vector.h"

namespace vakhum::python {

using InputArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> to_numpy(const Eigen::Vector3d& v) {
  py::array_t<double> out(3);
  for (int i = 0; i < 3; ++i) out.mutable_at(i) = v[i];
  return out;
}

py::array_t<double> to_numpy(const Eigen::Matrix3d& m) {
  py::array_t<double> out({3, 3});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.mutable_at(i, j) = m(i, j);
  return out;
}

py::array_t<double> to_numpy(const Eigen::Matrix4d& m) {
  py::array_t<double> out({4, 4});
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.mutable_at(i, j) = m(i, j);
  return out;
}

std::vector<Eigen::Vector3d> to_points(const InputArray& points, const char* what) {
  if (points.ndim() != 2 || points.shape(1) != 3) {
    throw py::value_error(std::string(what) + ": expected points of shape (n, 3), mm");
  }
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(points.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Eigen::Map<const Eigen::Vector3d>(points.data() + 3 * i);
  return out;
}

void warn(const std::string& message) { py::module_::import("warnings").attr("warn")(message); }

py::array_t<double> to_matrix4(const RigidTransform& transform) {
  py::array_t<double> out({4, 4});
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.mutable_at(i, j) = i < 3 ? (j < 3 ? transform.rotation(i, j) : transform.translation[i]) : (j == 3 ? 1.0 : 0.0);
  return out;
}

RigidTransform from_matrix4(const InputArray& matrix) {
  if (matrix.ndim() != 2 || matrix.shape(0) != 4 || matrix.shape(1) != 4) {
    throw py::value_error("expected a 4 x 4 transform matrix [R d; 0 0 0 1] (mm)");
  }
  if (matrix.at(3, 0) != 0.0 || matrix.at(3, 1) != 0.0 || matrix.at(3, 2) != 0.0 || matrix.at(3, 3) != 1.0) {
    throw py::value_error("a 4 x 4 rigid transform must end with the row 0 0 0 1");
  }
  RigidTransform transform;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) transform.rotation(i, j) = matrix.at(i, j);
    transform.translation[i] = matrix.at(i, 3);
  }
  return transform;
}

Eigen::Vector3d to_vector3(const InputArray& array, const char* what) {
  if (array.size() != 3) throw py::value_error(std::string(what) + ": expected 3 numbers");
  return {array.data()[0], array.data()[1], array.data()[2]};
}

namespace {

// Eq. 2 on one rotation vector (shape (3,)) or on a stack of them ((n, 3)).
py::array_t<double> rotation_matrix(const InputArray& theta, bool degrees) {
  if (theta.ndim() < 1 || theta.ndim() > 2 || theta.shape(theta.ndim() - 1) != 3) {
    throw py::value_error("rotation_matrix: expected a rotation vector of shape (3,) or (n, 3)");
  }
  const py::ssize_t n = theta.ndim() == 1 ? 1 : theta.shape(0);
  py::array_t<double> out = theta.ndim() == 1 ? py::array_t<double>({3, 3}) : py::array_t<double>({n, py::ssize_t{3}, py::ssize_t{3}});
  const double scale = degrees ? degrees_to_radians(1.0) : 1.0;
  const double* in = theta.data();
  double* result = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < n; ++k) {
      const Eigen::Vector3d v(in[3 * k] * scale, in[3 * k + 1] * scale, in[3 * k + 2] * scale);
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(result + 9 * k) = rotation_matrix_from_vector(v);
    }
  }
  return out;
}

// The inverse of Eq. 2, angle in [0, 180] degrees (or [0, pi]).
py::array_t<double> rotation_vector(const InputArray& rotation, bool degrees) {
  if (rotation.ndim() < 2 || rotation.ndim() > 3 || rotation.shape(rotation.ndim() - 1) != 3 ||
      rotation.shape(rotation.ndim() - 2) != 3) {
    throw py::value_error("rotation_vector: expected a rotation matrix of shape (3, 3) or (n, 3, 3)");
  }
  const py::ssize_t n = rotation.ndim() == 2 ? 1 : rotation.shape(0);
  py::array_t<double> out = rotation.ndim() == 2 ? py::array_t<double>(3) : py::array_t<double>({n, py::ssize_t{3}});
  const double scale = degrees ? radians_to_degrees(1.0) : 1.0;
  const double* in = rotation.data();
  double* result = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < n; ++k) {
      const Eigen::Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(in + 9 * k);
      Eigen::Map<Eigen::Vector3d>(result + 3 * k) = rotation_vector_from_matrix(r) * scale;
    }
  }
  return out;
}

}  // namespace

void bind_geometry(py::module_& m) {
  m.def("rotation_matrix", &rotation_matrix, py::arg("theta"), py::arg("degrees") = true,
        "Eq. 2 (guide §6.2): the rotation matrix R(theta) of a rotation vector theta = angle * axis,\n"
        "R = cos(t) I + sin(t)/t A(theta) + (1 - cos(t))/t^2 theta theta^T, t = |theta|.\n"
        "theta: shape (3,) or (n, 3), in degrees as in the PGD files (radians with degrees=False).\n"
        "Returns shape (3, 3) or (n, 3, 3). Same as scipy's Rotation.from_rotvec(theta).as_matrix().");
  m.def("rotation_vector", &rotation_vector, py::arg("rotation"), py::arg("degrees") = true,
        "The inverse of Eq. 2 (guide §6.2): the rotation vector, angle in [0, 180] degrees (or [0, pi]\n"
        "radians with degrees=False), of a rotation matrix of shape (3, 3) or (n, 3, 3).\n"
        "Returns shape (3,) or (n, 3). Accurate near 0 and near a half turn.");
  m.def("skew_matrix", [](const InputArray& v) { return to_numpy(skew_matrix(to_vector3(v, "skew_matrix"))); },
        py::arg("v"), "Eq. 3 (guide §6.2): the skew-symmetric matrix A(v), so that A(v) @ u == numpy.cross(v, u).");
  m.def("relative_motion",
        [](const InputArray& technical_to_global_at_frame, const InputArray& technical_to_global_reference) {
          return to_matrix4(relative_motion(from_matrix4(technical_to_global_at_frame),
                                            from_matrix4(technical_to_global_reference)));
        },
        py::arg("technical_to_global_at_frame"), py::arg("technical_to_global_reference"),
        "Eq. 5 (guide §6.3): the motion from the reference posture to frame n, R_n = R_DOF,n R_URP^T,\n"
        "d_n = -R_n d_URP + d_DOF,n, of two 4 x 4 technical-to-global transforms (mm): the DOF pose at\n"
        "frame n and the URP. Returns the 4 x 4 reference_to_frame transform.");
}

}  // namespace vakhum::python
