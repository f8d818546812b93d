#pragma once
// What the binding files of the Python module share (issue 12,
// docs/python.md): one bind_* function per chapter of the guide, and the
// two ways an array reaches Python without a copy.
//
// Conventions of every binding:
//   - arrays are numpy, millimetres, and degrees where the guide's files
//     have degrees (PGD rotation vectors, joint angles); each docstring says;
//   - an array over a C++ object's buffer is a view whose .base is the
//     Python object that owns the buffer (view()); an array over a buffer
//     computed for the call owns it through a capsule (owning_array());
//   - every call that can take more than a millisecond releases the GIL
//     while the library works (py::gil_scoped_release);
//   - the library's errors become Python exceptions (errors.cpp).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"

namespace vakhum::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_geometry(py::module_& m);
void bind_kinematics(py::module_& m);
void bind_imaging(py::module_& m);
void bind_skeleton(py::module_& m);
void bind_landmarks(py::module_& m);
void bind_database(py::module_& m);
void bind_surface(py::module_& m);
void bind_fe(py::module_& m);

/// An array over `data`, which `owner` keeps alive: no copy; .base is owner.
/// Shape and strides are in elements of T.
template <class T>
py::array_t<T> view(T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, py::handle owner) {
  for (auto& stride : strides) stride *= static_cast<py::ssize_t>(sizeof(T));
  return py::array_t<T>(std::move(shape), std::move(strides), data, owner);
}

/// An array over the buffer of `values`, moved to the heap and freed with
/// the array: no copy. `values` holds T (or structs of T, e.g.
/// Eigen::Vector3d for T = double); shape and strides are in elements of T.
template <class T, class Container>
py::array_t<T> owning_array(Container&& values, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides) {
  auto* heap = new Container(std::forward<Container>(values));
  py::capsule owner(heap, [](void* p) { delete static_cast<Container*>(p); });
  return view<T>(reinterpret_cast<T*>(heap->data()), std::move(shape), std::move(strides), owner);
}

/// A C-ordered copy of a small array (a point, a matrix): Eigen's storage
/// is column-major, numpy's default row-major.
py::array_t<double> to_numpy(const Eigen::Vector3d& v);
py::array_t<double> to_numpy(const Eigen::Matrix3d& m);
py::array_t<double> to_numpy(const Eigen::Matrix4d& m);

/// A rigid transform as the 4 x 4 homogeneous matrix [R d; 0 0 0 1] (mm),
/// the form in which every transform reaches Python, and back; ValueError
/// unless the argument is 4 x 4 with a last row 0 0 0 1.
py::array_t<double> to_matrix4(const RigidTransform& transform);
RigidTransform from_matrix4(const py::array_t<double, py::array::c_style | py::array::forcecast>& matrix);

/// A 3-vector argument; ValueError naming `what` unless it has 3 numbers.
Eigen::Vector3d to_vector3(const py::array_t<double, py::array::c_style | py::array::forcecast>& array,
                           const char* what);

/// Points of shape (n, 3) as Eigen vectors (a copy); ValueError naming `what` otherwise.
std::vector<Eigen::Vector3d> to_points(const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                                       const char* what);

/// A Python warning (UserWarning): what the CLI prints as a note. Needs the GIL.
void warn(const std::string& message);

/// A JSON value as the Python object json.loads would give (dict, list,
/// str, int, float, bool, None): the catalog's figures and entry objects.
py::object to_python(const nlohmann::json& value);

}  // namespace vakhum::python
