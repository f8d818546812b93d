// Mesh-plane section by edge crossings, chained through shared edges; ties
// (vertices on the plane) broken by symbolic perturbation, as in
// H. Edelsbrunner and E. P. Mücke, "Simulation of simplicity", ACM TOG 9(1), 1990.
#include "vakhum/surface/plane_section.h"
#include "vakhum/io/parse_error.h"

#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace vakhum {
namespace {

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}

struct Segment {
  std::uint64_t from, to;  // the crossed edges, in contour order
  Eigen::Vector3d start;   // the point on `from`
  bool used = false;
};

}  // namespace

std::vector<PlaneContour> plane_section(const TriMesh& mesh, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  if (!(normal.norm() > 0) || !normal.allFinite()) throw InputError("plane_section: zero plane normal");
  const Eigen::Vector3d n = normal.normalized();
  std::vector<double> distance(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) distance[i] = (mesh.vertices[i] - point).dot(n);
  const auto above = [&](std::uint32_t v) { return distance[v] >= 0; };
  // The crossing on edge (a, b), computed from the lower index so that both
  // triangles of the edge give the same point.
  const auto crossing = [&](std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    // A vertex on the plane is the crossing of each of its crossed edges,
    // exactly, so that the duplicates are found by equality below.
    if (distance[a] == 0.0) return mesh.vertices[a];
    if (distance[b] == 0.0) return mesh.vertices[b];
    const double t = distance[a] / (distance[a] - distance[b]);
    return Eigen::Vector3d(mesh.vertices[a] + (mesh.vertices[b] - mesh.vertices[a]) * t);
  };

  // 1. One segment per crossed triangle, between its two crossed edges.
  std::vector<Segment> segments;
  std::unordered_map<std::uint64_t, std::size_t> starting_at;
  for (const auto& t : mesh.triangles) {
    if (t[0] >= mesh.vertices.size() || t[1] >= mesh.vertices.size() || t[2] >= mesh.vertices.size()) continue;
    std::uint64_t rising = 0, falling = 0;
    int crossings = 0;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      if (above(a) == above(b)) continue;
      ++crossings;
      if (above(b)) {
        rising = edge_key(a, b);
      } else {
        falling = edge_key(a, b);
      }
    }
    if (crossings != 2) continue;
    // Segments run from the falling edge to the rising one, so that the
    // material is on the left seen from +n.
    starting_at.emplace(falling, segments.size());
    segments.push_back({falling, rising, Eigen::Vector3d::Zero()});
  }
  for (auto& s : segments) {
    const auto a = static_cast<std::uint32_t>(s.from >> 32), b = static_cast<std::uint32_t>(s.from & 0xffffffffu);
    s.start = crossing(a, b);
  }

  // 2. Chain: a segment's `to` edge is the next one's `from` edge.
  std::unordered_map<std::uint64_t, std::size_t> ending_at;
  for (std::size_t i = 0; i < segments.size(); ++i) ending_at.emplace(segments[i].to, i);
  std::vector<PlaneContour> contours;
  const auto follow = [&](std::size_t first) {
    PlaneContour contour;
    // Where the plane passes through a vertex, every crossed edge of that
    // vertex gives the vertex itself: one point, not a run of equal ones.
    const auto add = [&contour](const Eigen::Vector3d& p) {
      if (contour.points.empty() || contour.points.back() != p) contour.points.push_back(p);
    };
    std::size_t current = first;
    while (true) {
      Segment& s = segments[current];
      s.used = true;
      add(s.start);
      const auto next = starting_at.find(s.to);
      if (next == starting_at.end()) {  // an open end: add the last point
        const auto a = static_cast<std::uint32_t>(s.to >> 32), b = static_cast<std::uint32_t>(s.to & 0xffffffffu);
        add(crossing(a, b));
        break;
      }
      if (next->second == first) {
        contour.closed = true;
        break;
      }
      if (segments[next->second].used) break;  // a non-manifold edge: stop here
      current = next->second;
    }
    if (contour.closed && contour.points.size() > 1 && contour.points.back() == contour.points.front()) {
      contour.points.pop_back();
    }
    // A plane that only touches a vertex gives a loop of that one point: no contour.
    if (contour.points.size() > 1) contours.push_back(std::move(contour));
  };
  // Open chains first, from their starts (a `from` edge no segment ends at), then loops.
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!segments[i].used && !ending_at.contains(segments[i].from)) follow(i);
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!segments[i].used) follow(i);
  }
  return contours;
}

}  // namespace vakhum
