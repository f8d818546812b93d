// VRML97 geometric primitives as triangle meshes (ISO/IEC 14772-1:1997
// §6.4, §6.11, §6.17, §6.43).
#include "vrml_primitives.h"

#include <cmath>

#include "vakhum/geometry/rotation_vector.h"

namespace vakhum {
namespace {

// A point at angle index i around the y axis: angle 0 on +z, pi/2 on +x.
Eigen::Vector3d on_circle(double radius, std::uint32_t i, double y) {
  const double angle = 2.0 * pi * i / vrml_primitive_slices;
  return {radius * std::sin(angle), y, radius * std::cos(angle)};
}

std::uint32_t index_of(const PrimitiveMesh& mesh) { return static_cast<std::uint32_t>(mesh.points.size()); }

// Appends a ring of vrml_primitive_slices points; returns its first index.
std::uint32_t add_ring(PrimitiveMesh& mesh, double radius, double y) {
  const std::uint32_t first = index_of(mesh);
  for (std::uint32_t i = 0; i < vrml_primitive_slices; ++i) mesh.points.push_back(on_circle(radius, i, y));
  return first;
}

std::uint32_t next_on_ring(std::uint32_t first, std::uint32_t i) { return first + (i + 1) % vrml_primitive_slices; }

// Side band between a lower and an upper ring, normals pointing away from the axis.
void add_band(PrimitiveMesh& mesh, std::uint32_t lower, std::uint32_t upper) {
  for (std::uint32_t i = 0; i < vrml_primitive_slices; ++i) {
    mesh.triangles.push_back({lower + i, next_on_ring(lower, i), next_on_ring(upper, i)});
    mesh.triangles.push_back({lower + i, next_on_ring(upper, i), upper + i});
  }
}

// A disc closing a ring, facing +y (up) or -y.
void add_cap(PrimitiveMesh& mesh, std::uint32_t ring, double y, bool up) {
  const std::uint32_t centre = index_of(mesh);
  mesh.points.emplace_back(0.0, y, 0.0);
  for (std::uint32_t i = 0; i < vrml_primitive_slices; ++i) {
    if (up) {
      mesh.triangles.push_back({centre, ring + i, next_on_ring(ring, i)});
    } else {
      mesh.triangles.push_back({centre, next_on_ring(ring, i), ring + i});
    }
  }
}

// A cone from a ring to a single point (apex above or below the ring).
void add_apex(PrimitiveMesh& mesh, std::uint32_t ring, double y, bool above) {
  const std::uint32_t apex = index_of(mesh);
  mesh.points.emplace_back(0.0, y, 0.0);
  for (std::uint32_t i = 0; i < vrml_primitive_slices; ++i) {
    if (above) {
      mesh.triangles.push_back({ring + i, next_on_ring(ring, i), apex});
    } else {
      mesh.triangles.push_back({next_on_ring(ring, i), ring + i, apex});
    }
  }
}

}  // namespace

PrimitiveMesh box_mesh(const Eigen::Vector3d& size) {
  PrimitiveMesh mesh;
  const Eigen::Vector3d half = size / 2.0;
  for (std::uint32_t i = 0; i < 8; ++i) {  // bit 0: +x, bit 1: +y, bit 2: +z
    mesh.points.emplace_back((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                             (i & 4) ? half.z() : -half.z());
  }
  // Faces -x, +x, -y, +y, -z, +z, counter-clockwise from outside.
  constexpr std::uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

PrimitiveMesh cone_mesh(double bottom_radius, double height, bool side, bool bottom) {
  PrimitiveMesh mesh;
  const std::uint32_t ring = add_ring(mesh, bottom_radius, -height / 2.0);
  if (side) add_apex(mesh, ring, height / 2.0, true);
  if (bottom) add_cap(mesh, ring, -height / 2.0, false);
  return mesh;
}

PrimitiveMesh cylinder_mesh(double radius, double height, bool side, bool top, bool bottom) {
  PrimitiveMesh mesh;
  const std::uint32_t lower = add_ring(mesh, radius, -height / 2.0);
  const std::uint32_t upper = add_ring(mesh, radius, height / 2.0);
  if (side) add_band(mesh, lower, upper);
  if (top) add_cap(mesh, upper, height / 2.0, true);
  if (bottom) add_cap(mesh, lower, -height / 2.0, false);
  return mesh;
}

PrimitiveMesh sphere_mesh(double radius) {
  PrimitiveMesh mesh;
  // Rings from just below the north pole to just above the south pole.
  std::vector<std::uint32_t> rings;
  for (std::uint32_t j = 1; j < vrml_sphere_stacks; ++j) {
    const double polar = pi * j / vrml_sphere_stacks;
    rings.push_back(add_ring(mesh, radius * std::sin(polar), radius * std::cos(polar)));
  }
  for (std::size_t j = 0; j + 1 < rings.size(); ++j) add_band(mesh, rings[j + 1], rings[j]);
  add_apex(mesh, rings.front(), radius, true);
  add_apex(mesh, rings.back(), -radius, false);
  return mesh;
}

}  // namespace vakhum
