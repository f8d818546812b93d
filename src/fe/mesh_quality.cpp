// Mesh quality figures (mesh_quality.h): Verdict's scaled Jacobian per
// hexahedron (Stimpson et al. 2007), exact element volumes
// (element_geometry.h), and Metro-style area-weighted sampling of the
// outer faces (Cignoni, Rocchini, Scopigno 1998) against the surface.
#include "vakhum/fe/mesh_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "vakhum/fe/element_geometry.h"
#include "vakhum/fe/element_quality.h"
#include "vakhum/fe/fe_boundary_faces.h"
#include "vakhum/geometry/aabb_tree.h"
#include "vakhum/io/parallel.h"

namespace vakhum {
namespace {

constexpr int samples_per_side = 4;

struct Sample {
  Eigen::Vector3d point;
  double weight;
};

// The samples of one face (see mesh_quality.h).
void face_samples(const FeMesh& mesh, const FeFace& face, std::vector<Sample>& out) {
  const int n = samples_per_side;
  for (std::uint32_t v : face.nodes) out.push_back({mesh.nodes[v], 0.0});
  if (face.nodes.size() == 4) {
    const Eigen::Vector3d& p0 = mesh.nodes[face.nodes[0]];
    const Eigen::Vector3d& p1 = mesh.nodes[face.nodes[1]];
    const Eigen::Vector3d& p2 = mesh.nodes[face.nodes[2]];
    const Eigen::Vector3d& p3 = mesh.nodes[face.nodes[3]];
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const double u = (a + 0.5) / n, v = (b + 0.5) / n;
        const Eigen::Vector3d x = (1 - u) * (1 - v) * p0 + u * (1 - v) * p1 + u * v * p2 + (1 - u) * v * p3;
        const Eigen::Vector3d du = (1 - v) * (p1 - p0) + v * (p2 - p3);
        const Eigen::Vector3d dv = (1 - u) * (p3 - p0) + u * (p2 - p1);
        out.push_back({x, du.cross(dv).norm() / (n * n)});
      }
    }
  } else {
    const Eigen::Vector3d& a = mesh.nodes[face.nodes[0]];
    const Eigen::Vector3d e1 = mesh.nodes[face.nodes[1]] - a, e2 = mesh.nodes[face.nodes[2]] - a;
    const double weight = 0.5 * e1.cross(e2).norm() / (n * n);
    // Centroids of the upright sub-triangles, then of the inverted ones.
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) out.push_back({a + ((3 * i + 1) * e1 + (3 * j + 1) * e2) / (3.0 * n), weight});
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n - 1; ++j) {
        out.push_back({a + ((3 * i + 2) * e1 + (3 * j + 2) * e2) / (3.0 * n), weight});
      }
    }
  }
}

}  // namespace

FeQuality fe_quality(const FeMesh& mesh, const TriMesh* surface) {
  check_fe_mesh(mesh, "fe_quality");
  FeQuality q;
  q.elements = mesh.elements.size();
  std::vector<double> scaled;
  for (const FeElement& element : mesh.elements) {
    if (element.type == ElementType::hexa8) {
      Hexa8Corners c;
      for (int k = 0; k < 8; ++k) c[k] = mesh.nodes[element.nodes[k]];
      scaled.push_back(hexa8_scaled_jacobian(c));
      if (hexa8_min_corner_determinant(c) <= 0) ++q.inverted_elements;
      q.volume += hexa8_volume(c);
      ++q.hexa8_elements;
    } else if (element.type == ElementType::tetra4) {
      Tetra4Corners c;
      for (int k = 0; k < 4; ++k) c[k] = mesh.nodes[element.nodes[k]];
      const double v = tetra4_volume(c);
      if (v <= 0) ++q.inverted_elements;
      q.volume += v;
      ++q.tetra4_elements;
    } else {
      ++q.other_elements;
    }
  }
  if (!scaled.empty()) {
    std::sort(scaled.begin(), scaled.end());
    q.scaled_jacobian_min = scaled.front();
    // Nearest rank: the ceil(0.01 N)-th smallest value.
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.01 * static_cast<double>(scaled.size())));
    q.scaled_jacobian_p1 = scaled[std::max<std::size_t>(rank, 1) - 1];
    double sum = 0;
    for (double s : scaled) sum += s;
    q.scaled_jacobian_mean = sum / static_cast<double>(scaled.size());
  }
  const std::vector<FeFace> faces = fe_boundary_faces(mesh);
  q.boundary_faces = faces.size();
  if (surface == nullptr) return q;

  check_tri_mesh(*surface, "fe_quality surface");
  FeQuality::SurfaceFit fit;
  if (!surface->vertices.empty()) {
    const Eigen::Vector3d& o = surface->vertices.front();
    double six_v = 0;
    for (const auto& t : surface->triangles) {
      six_v += (surface->vertices[t[0]] - o).dot((surface->vertices[t[1]] - o).cross(surface->vertices[t[2]] - o));
    }
    fit.surface_volume = six_v / 6.0;
  }
  fit.volume_ratio = fit.surface_volume != 0 ? q.volume / fit.surface_volume : 0.0;
  const AabbTree tree(surface->vertices, surface->triangles);
  // Blocks of faces, each block's sums kept apart and added in order, so
  // the figures do not depend on the thread count.
  constexpr std::size_t block = 1024;
  const std::size_t blocks = (faces.size() + block - 1) / block;
  struct Sums {
    double max = 0, weight = 0, weighted = 0, weighted_squares = 0;
    std::size_t count = 0;
  };
  std::vector<Sums> sums(blocks);
  parallel_for(blocks, 0, [&](std::size_t b, std::size_t) {
    std::vector<Sample> samples;
    Sums& s = sums[b];
    for (std::size_t f = b * block; f < std::min(faces.size(), (b + 1) * block); ++f) {
      samples.clear();
      face_samples(mesh, faces[f], samples);
      for (const Sample& sample : samples) {
        const double d = std::sqrt(tree.closest_point(sample.point).squared_distance);
        s.max = std::max(s.max, d);
        s.weight += sample.weight;
        s.weighted += sample.weight * d;
        s.weighted_squares += sample.weight * d * d;
        ++s.count;
      }
    }
  });
  Sums total;
  for (const Sums& s : sums) {
    total.max = std::max(total.max, s.max);
    total.weight += s.weight;
    total.weighted += s.weighted;
    total.weighted_squares += s.weighted_squares;
    total.count += s.count;
  }
  fit.hausdorff = total.max;
  fit.mean = total.weight > 0 ? total.weighted / total.weight : 0.0;
  fit.rms = total.weight > 0 ? std::sqrt(total.weighted_squares / total.weight) : 0.0;
  fit.samples = total.count;
  q.surface = fit;
  return q;
}

}  // namespace vakhum
