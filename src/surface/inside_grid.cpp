// Ray parity along grid rows with simulation of simplicity (Nooruddin &
// Turk 2003; Edelsbrunner & Muecke 1990); see inside_grid.h.
#include "vakhum/surface/inside_grid.h"

#include <algorithm>
#include <cmath>

#include "vakhum/io/parallel.h"

namespace vakhum {
namespace {

// A point of the y-z plane.
struct GridPoint {
  double y;
  double z;
};

bool lexicographically_less(const GridPoint& a, const GridPoint& b) { return a.y < b.y || (a.y == b.y && a.z < b.z); }

// The sign (+1, -1, or 0 for a degenerate edge) of the orientation of
// (a, b, p + (eps, eps^2)): det = (b.y-a.y)(p.z-a.z) - (b.z-a.z)(p.y-a.y)
// plus eps (a.z - b.z) plus eps^2 (b.y - a.y).
int perturbed_orientation_canonical(const GridPoint& a, const GridPoint& b, const GridPoint& p) {
  const double det = (b.y - a.y) * (p.z - a.z) - (b.z - a.z) * (p.y - a.y);
  if (det > 0) return 1;
  if (det < 0) return -1;
  if (a.z != b.z) return a.z > b.z ? 1 : -1;
  if (a.y != b.y) return b.y > a.y ? 1 : -1;
  return 0;
}

// The same with the edge in either direction: one canonical evaluation,
// so that a shared edge gives both triangles opposite signs exactly.
int perturbed_orientation(const GridPoint& a, const GridPoint& b, const GridPoint& p) {
  if (lexicographically_less(a, b)) return perturbed_orientation_canonical(a, b, p);
  return -perturbed_orientation_canonical(b, a, p);
}

// The plain orientation determinant (twice the signed area of a, b, p).
double orientation(const GridPoint& a, const GridPoint& b, const GridPoint& p) {
  return (b.y - a.y) * (p.z - a.z) - (b.z - a.z) * (p.y - a.y);
}

}  // namespace

std::vector<std::uint8_t> inside_grid(const TriMesh& surface, const Eigen::Vector3d& first, double spacing,
                                      const std::array<std::size_t, 3>& counts, std::size_t threads) {
  const std::size_t nx = counts[0], ny = counts[1], nz = counts[2];
  std::vector<std::uint8_t> inside(nx * ny * nz, 0);
  if (inside.empty()) return inside;

  // 1. The crossings of each row (j, k): one pass over the triangles.
  std::vector<std::vector<double>> crossings(ny * nz);
  const auto row_range = [&](double lo, double hi, double origin, std::size_t n, std::size_t& begin,
                             std::size_t& end) {
    const double a = std::ceil((lo - origin) / spacing);
    const double b = std::floor((hi - origin) / spacing);
    begin = a < 0 ? 0 : static_cast<std::size_t>(a);
    end = b < 0 ? 0 : std::min(n, static_cast<std::size_t>(b) + 1);
  };
  for (const auto& t : surface.triangles) {
    const Eigen::Vector3d& a = surface.vertices[t[0]];
    const Eigen::Vector3d& b = surface.vertices[t[1]];
    const Eigen::Vector3d& c = surface.vertices[t[2]];
    const GridPoint pa{a.y(), a.z()}, pb{b.y(), b.z()}, pc{c.y(), c.z()};
    std::size_t j0, j1, k0, k1;
    row_range(std::min({a.y(), b.y(), c.y()}), std::max({a.y(), b.y(), c.y()}), first.y(), ny, j0, j1);
    row_range(std::min({a.z(), b.z(), c.z()}), std::max({a.z(), b.z(), c.z()}), first.z(), nz, k0, k1);
    for (std::size_t k = k0; k < k1; ++k) {
      for (std::size_t j = j0; j < j1; ++j) {
        const GridPoint p{first.y() + spacing * static_cast<double>(j), first.z() + spacing * static_cast<double>(k)};
        const int s0 = perturbed_orientation(pb, pc, p);
        const int s1 = perturbed_orientation(pc, pa, p);
        const int s2 = perturbed_orientation(pa, pb, p);
        if (s0 == 0 || s0 != s1 || s1 != s2) continue;
        // Barycentric weights of p in the projection give the x of the
        // crossing; a triangle seen edge-on has no area to divide by, and
        // any x along it will do.
        const double w0 = orientation(pb, pc, p), w1 = orientation(pc, pa, p), w2 = orientation(pa, pb, p);
        const double sum = w0 + w1 + w2;
        const double x = std::abs(sum) > 0 ? (w0 * a.x() + w1 * b.x() + w2 * c.x()) / sum
                                           : (a.x() + b.x() + c.x()) / 3.0;
        crossings[j + ny * k].push_back(x);
      }
    }
  }

  // 2. Each row: sort its crossings, then walk the points in x.
  parallel_for(ny * nz, threads, [&](std::size_t row, std::size_t) {
    std::vector<double>& xs = crossings[row];
    std::sort(xs.begin(), xs.end());
    std::size_t passed = 0;
    for (std::size_t i = 0; i < nx; ++i) {
      const double x = first.x() + spacing * static_cast<double>(i);
      while (passed < xs.size() && xs[passed] < x) ++passed;
      inside[i + nx * row] = static_cast<std::uint8_t>(passed % 2);
    }
  });
  return inside;
}

}  // namespace vakhum
