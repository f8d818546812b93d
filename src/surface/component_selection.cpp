#include "vakhum/surface/component_selection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "vakhum/geometry/point_triangle_distance.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_topology.h"

namespace vakhum {
namespace {

struct Components {
  MeshComponents labels;
  std::vector<double> volume;  ///< signed, mm^3
};

Components measure(const TriMesh& mesh) {
  check_tri_mesh(mesh, "component selection");
  Components c{connected_components(mesh), {}};
  c.volume.assign(c.labels.count, 0.0);
  Eigen::AlignedBox3d box;
  for (const auto& p : mesh.vertices) box.extend(p);
  const Eigen::Vector3d o = mesh.vertices.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(box.center());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[f[0]] - o, b = mesh.vertices[f[1]] - o, d = mesh.vertices[f[2]] - o;
    c.volume[c.labels.triangle_component[t]] += a.dot(b.cross(d)) / 6.0;
  }
  return c;
}

std::size_t shell_count(const Components& c) {
  return static_cast<std::size_t>(std::count_if(c.volume.begin(), c.volume.end(), [](double v) { return v > 0.0; }));
}

ComponentSelection select(const TriMesh& mesh, const Components& c, const std::vector<std::size_t>& kept) {
  ComponentSelection out;
  out.found = c.labels.count;
  out.shells = shell_count(c);
  out.kept = kept;
  for (std::size_t k : kept) out.kept_volumes.push_back(c.volume[k]);
  std::vector<bool> keep(c.labels.count, false);
  for (std::size_t k : kept) keep[k] = true;
  constexpr std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> renumber(mesh.vertices.size(), unset);
  const bool patched = !mesh.triangle_patch.empty();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!keep[c.labels.triangle_component[t]]) continue;
    std::array<std::uint32_t, 3> f{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& n = renumber[mesh.triangles[t][k]];
      if (n == unset) {
        n = static_cast<std::uint32_t>(out.mesh.vertices.size());
        out.mesh.vertices.push_back(mesh.vertices[mesh.triangles[t][k]]);
      }
      f[k] = n;
    }
    out.mesh.triangles.push_back(f);
    if (patched) out.mesh.triangle_patch.push_back(mesh.triangle_patch[t]);
  }
  out.mesh.patches = mesh.patches;
  out.mesh.amira_parameters = mesh.amira_parameters;
  return out;
}

void require_shell(const Components& c) {
  if (shell_count(c) == 0) {
    throw InputError("component selection: the surface has no closed component facing outward (" +
                     std::to_string(c.labels.count) + " component(s))");
  }
}

}  // namespace

ComponentSelection largest_components(const TriMesh& mesh, std::size_t count) {
  if (count == 0) throw InputError("component selection: at least one component must be kept");
  const Components c = measure(mesh);
  require_shell(c);
  std::vector<std::size_t> order(c.labels.count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.volume[a] > c.volume[b]; });
  order.resize(std::min(count, shell_count(c)));
  return select(mesh, c, order);
}

ComponentSelection seeded_component(const TriMesh& mesh, const Eigen::Vector3d& seed) {
  const Components c = measure(mesh);
  require_shell(c);
  std::vector<double> winding(c.labels.count, 0.0);
  std::vector<double> nearest(c.labels.count, std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& d = mesh.vertices[f[2]];
    const Eigen::Vector3d r1 = a - seed, r2 = b - seed, r3 = d - seed;
    const double l1 = r1.norm(), l2 = r2.norm(), l3 = r3.norm();
    const double numerator = r1.dot(r2.cross(r3));
    const double denominator = l1 * l2 * l3 + r1.dot(r2) * l3 + r1.dot(r3) * l2 + r2.dot(r3) * l1;
    const std::size_t k = c.labels.triangle_component[t];
    winding[k] += 2.0 * std::atan2(numerator, denominator) / (4.0 * M_PI);
    nearest[k] = std::min(nearest[k], squared_distance_to_triangle(seed, a, b, d));
  }
  std::size_t best = c.labels.count;
  for (std::size_t k = 0; k < c.labels.count; ++k) {
    if (c.volume[k] > 0.0 && std::abs(winding[k] - 1.0) < 0.5 && (best == c.labels.count || c.volume[k] < c.volume[best])) {
      best = k;
    }
  }
  if (best == c.labels.count) {
    for (std::size_t k = 0; k < c.labels.count; ++k) {
      if (c.volume[k] > 0.0 && (best == c.labels.count || nearest[k] < nearest[best])) best = k;
    }
  }
  return select(mesh, c, {best});
}

}  // namespace vakhum
