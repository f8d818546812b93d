#pragma once
// Triangle meshes of the VRML97 geometric primitives (ISO/IEC 14772-1:1997
// §6.4 Box, §6.11 Cone, §6.17 Cylinder, §6.43 Sphere), in the node's own
// frame: y is the axis, centred on the origin, corners counter-clockwise
// seen from outside. Curved surfaces use vrml_primitive_slices segments
// around the axis (a multiple of 4, so the extreme points lie exactly on
// the +-x and +-z axes and the bounding box is exact).

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace vakhum {

constexpr std::uint32_t vrml_primitive_slices = 32;
constexpr std::uint32_t vrml_sphere_stacks = 16;

struct PrimitiveMesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

PrimitiveMesh box_mesh(const Eigen::Vector3d& size);
PrimitiveMesh cone_mesh(double bottom_radius, double height, bool side, bool bottom);
PrimitiveMesh cylinder_mesh(double radius, double height, bool side, bool top, bool bottom);
PrimitiveMesh sphere_mesh(double radius);

}  // namespace vakhum
