// The Python module vakhum._vakhum (issue 12; docs/python.md), imported by
// the package vakhum (python/vakhum/__init__.py). One bind_* per chapter.
#include "bindings.h"

PYBIND11_MODULE(_vakhum, m) {
  using namespace vakhum::python;
  m.doc() = "vakhum: the VAKHUM lower-limb database toolkit (the C++ library, from Python).";
  bind_errors(m);
  bind_geometry(m);
  bind_kinematics(m);
  bind_imaging(m);
  bind_surface(m);  // chapter III
  bind_fe(m);       // chapter IV
  bind_skeleton(m);
  bind_landmarks(m);
  bind_database(m);
}
