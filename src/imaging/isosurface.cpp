#include "vakhum/imaging/isosurface.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "vakhum/io/parallel.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// ---- The case table (see the header): derived from the face rule. ----

// Corners and edges in the numbering of Lorensen & Cline's Figure 3 (and VTK's).
constexpr int corner_xyz[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
constexpr int edge_corners[12][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}, {4, 5}, {5, 6},
                                     {7, 6}, {4, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr std::size_t max_cell_triangles = 12;

struct CaseTable {
  std::array<std::uint8_t, 256> count{};  ///< triangles of each case
  std::array<std::array<std::uint8_t, 3 * max_cell_triangles>, 256> edges{};  ///< their corners, as cube edges
};

int edge_between(int a, int b) {
  for (int e = 0; e < 12; ++e) {
    if ((edge_corners[e][0] == a && edge_corners[e][1] == b) || (edge_corners[e][0] == b && edge_corners[e][1] == a)) {
      return e;
    }
  }
  throw std::logic_error("isosurface: corners " + std::to_string(a) + ", " + std::to_string(b) + " share no edge");
}

struct CubeFace {
  std::array<int, 4> corner{};  ///< counter-clockwise seen from outside the cube
  std::array<int, 4> edge{};    ///< edge[i] joins corner[i] and corner[i + 1]
};

std::array<CubeFace, 6> cube_faces() {
  std::array<CubeFace, 6> faces;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      CubeFace& face = faces[2 * axis + side];
      std::vector<int> corners;
      for (int c = 0; c < 8; ++c) {
        if (corner_xyz[c][axis] == side) corners.push_back(c);
      }
      // Around +axis: angle in the plane of the two other axes (u x v = +axis).
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto angle = [&](int c) { return std::atan2(corner_xyz[c][v] - 0.5, corner_xyz[c][u] - 0.5); };
      std::sort(corners.begin(), corners.end(), [&](int a, int b) { return angle(a) < angle(b); });
      if (side == 0) std::reverse(corners.begin(), corners.end());  // seen from -axis
      for (int i = 0; i < 4; ++i) face.corner[i] = corners[i];
      for (int i = 0; i < 4; ++i) face.edge[i] = edge_between(face.corner[i], face.corner[(i + 1) % 4]);
    }
  }
  return faces;
}

// The loops of case `mask`: on each face, walking counter-clockwise seen from
// outside, an edge from an outside to an inside corner ("entry") is joined
// to the next edge from inside to outside ("exit"). With two crossings that
// is the only segment; with four (the ambiguous face) it cuts off each
// inside corner: the inside corners are kept apart. The segments are
// directed entry -> exit, which puts the inside on their right seen from
// outside the cube, and the facets made from them counter-clockwise seen
// from the outside (lower HU). A shared face is seen from opposite sides by
// its two cubes, so they use its segments in opposite directions.
std::vector<std::vector<int>> case_loops(int mask, const std::array<CubeFace, 6>& faces) {
  std::array<int, 12> next;
  next.fill(-1);
  const auto inside = [mask](int corner) { return (mask >> corner) & 1; };
  for (const CubeFace& face : faces) {
    for (int i = 0; i < 4; ++i) {
      if (inside(face.corner[i]) || !inside(face.corner[(i + 1) % 4])) continue;  // not an entry
      for (int k = 1; k < 4; ++k) {
        const int j = (i + k) % 4;
        if (inside(face.corner[j]) && !inside(face.corner[(j + 1) % 4])) {
          if (next[face.edge[i]] != -1) throw std::logic_error("isosurface: edge leaves two faces");
          next[face.edge[i]] = face.edge[j];
          break;
        }
      }
    }
  }
  std::vector<std::vector<int>> loops;
  std::array<bool, 12> seen{};
  for (int start = 0; start < 12; ++start) {
    if (next[start] == -1 || seen[start]) continue;
    std::vector<int> loop;
    for (int e = start; !seen[e]; e = next[e]) {
      seen[e] = true;
      loop.push_back(e);
      if (next[e] == -1) throw std::logic_error("isosurface: open loop in case " + std::to_string(mask));
    }
    loops.push_back(loop);
  }
  return loops;
}

// A minimum-length triangulation of one loop (dynamic programming over the
// polygon, edge midpoints as positions) without a diagonal between two
// vertices on one face of the cube.
void triangulate_loop(const std::vector<int>& loop, const std::array<std::array<bool, 12>, 12>& same_face,
                      std::vector<std::array<int, 3>>& out) {
  const std::size_t n = loop.size();
  const auto midpoint = [](int e) {
    std::array<double, 3> p{};
    for (int a = 0; a < 3; ++a) p[a] = 0.5 * (corner_xyz[edge_corners[e][0]][a] + corner_xyz[edge_corners[e][1]][a]);
    return p;
  };
  constexpr double forbidden = std::numeric_limits<double>::infinity();
  const auto weight = [&](std::size_t a, std::size_t b) {
    if (b == a + 1 || (a == 0 && b == n - 1)) return 0.0;  // a side of the loop
    if (same_face[loop[a]][loop[b]]) return forbidden;
    const auto p = midpoint(loop[a]), q = midpoint(loop[b]);
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  };
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, 0.0));
  std::vector<std::vector<std::size_t>> split(n, std::vector<std::size_t>(n, 0));
  for (std::size_t length = 2; length < n; ++length) {
    for (std::size_t i = 0; i + length < n; ++i) {
      const std::size_t j = i + length;
      cost[i][j] = forbidden;
      for (std::size_t k = i + 1; k < j; ++k) {
        const double c = cost[i][k] + cost[k][j] + weight(i, k) + weight(k, j);
        if (c < cost[i][j]) {
          cost[i][j] = c;
          split[i][j] = k;
        }
      }
    }
  }
  if (!(cost[0][n - 1] < forbidden)) throw std::logic_error("isosurface: a loop has no valid triangulation");
  std::vector<std::pair<std::size_t, std::size_t>> todo = {{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j < i + 2) continue;
    const std::size_t k = split[i][j];
    out.push_back({loop[i], loop[k], loop[j]});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
}

CaseTable build_case_table() {
  const auto faces = cube_faces();
  std::array<std::array<bool, 12>, 12> same_face{};
  for (const CubeFace& face : faces) {
    for (int a : face.edge) {
      for (int b : face.edge) same_face[a][b] = true;
    }
  }
  CaseTable table;
  for (int mask = 0; mask < 256; ++mask) {
    std::vector<std::array<int, 3>> triangles;
    for (const auto& loop : case_loops(mask, faces)) triangulate_loop(loop, same_face, triangles);
    if (triangles.size() > max_cell_triangles) throw std::logic_error("isosurface: too many triangles in a case");
    table.count[mask] = static_cast<std::uint8_t>(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      for (int c = 0; c < 3; ++c) table.edges[mask][3 * t + c] = static_cast<std::uint8_t>(triangles[t][c]);
    }
  }
  return table;
}

const CaseTable& case_table() {
  static const CaseTable table = build_case_table();
  return table;
}

// ---- The volume, padded with air, one slice of inside flags at a time. ----

constexpr std::size_t slab_layers = 16;  // cell layers per parallel task
constexpr double min_fraction = 1e-3;    // of an edge, between a vertex and a voxel centre

// Inside flags of one padded slice ((columns + 2) x (rows + 2), the border
// outside), with the first and last inside column of each row (first ==
// width when the row has none).
struct SliceFlags {
  std::vector<std::uint8_t> inside;
  std::vector<std::int32_t> first, last;
};

struct Scratch {
  SliceFlags flags[2];
  std::vector<std::uint32_t> x_id[2], y_id[2], z_id;  // vertex of each crossing edge, by padded voxel index
};

struct Slab {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t head = 0;  ///< vertices of its first slice (shared with the slab before)
  std::size_t tail = 0;  ///< where the vertices of its last slice begin (shared with the slab after)
};

class Extractor {
 public:
  Extractor(const Volume& volume, double threshold)
      : v_(volume), threshold_(threshold), width_(volume.columns + 2), height_(volume.rows + 2) {
    level_ = static_cast<std::int16_t>(std::ceil(threshold));
    axis_x_ = volume.direction.col(0) * volume.column_spacing;
    axis_y_ = volume.direction.col(1) * volume.row_spacing;
    axis_z_ = volume.direction.col(2);
    const std::size_t nz = volume.slices;
    const double first_step = nz > 1 ? volume.slice_offsets[1] - volume.slice_offsets[0]
                                     : std::min(volume.column_spacing, volume.row_spacing);
    const double last_step = nz > 1 ? volume.slice_offsets[nz - 1] - volume.slice_offsets[nz - 2] : first_step;
    offsets_.push_back(-first_step);
    offsets_.insert(offsets_.end(), volume.slice_offsets.begin(), volume.slice_offsets.end());
    offsets_.push_back(volume.slice_offsets.back() + last_step);
  }

  std::size_t layers() const { return v_.slices + 1; }

  void run_slab(std::size_t first_layer, std::size_t end_layer, Scratch& s, Slab& out) const {
    const std::size_t plane = width_ * height_;
    for (int b = 0; b < 2; ++b) {
      s.flags[b].inside.resize(plane);
      s.flags[b].first.resize(height_);
      s.flags[b].last.resize(height_);
      s.x_id[b].resize(plane);
      s.y_id[b].resize(plane);
    }
    s.z_id.resize(plane);
    int cur = 0;
    slice_flags(first_layer, s.flags[cur]);
    slice_vertices(first_layer, s.flags[cur], s.x_id[cur], s.y_id[cur], out.vertices);
    out.head = out.vertices.size();
    for (std::size_t k = first_layer; k < end_layer; ++k) {
      const int nxt = 1 - cur;
      slice_flags(k + 1, s.flags[nxt]);
      z_vertices(k, s.flags[cur], s.flags[nxt], s.z_id, out.vertices);
      if (k + 1 == end_layer) out.tail = out.vertices.size();
      slice_vertices(k + 1, s.flags[nxt], s.x_id[nxt], s.y_id[nxt], out.vertices);
      layer_cells(s.flags[cur], s.flags[nxt], s.x_id[cur], s.y_id[cur], s.x_id[nxt], s.y_id[nxt], s.z_id,
                  out.triangles);
      cur = nxt;
    }
  }

 private:
  // HU of padded voxel (i, j, k): air outside the volume.
  double hu(std::size_t i, std::size_t j, std::size_t k) const {
    if (i == 0 || j == 0 || k == 0 || i == width_ - 1 || j == height_ - 1 || k == v_.slices + 1) return outside_hu;
    return v_.voxels[(i - 1) + v_.columns * ((j - 1) + v_.rows * (k - 1))];
  }

  double fraction(double from, double to) const {
    return std::clamp((threshold_ - from) / (to - from), min_fraction, 1.0 - min_fraction);
  }

  Eigen::Vector3d point(double i, double j, double z) const {
    return v_.origin + axis_x_ * (i - 1.0) + axis_y_ * (j - 1.0) + axis_z_ * z;
  }

  void slice_flags(std::size_t k, SliceFlags& f) const {
    const std::int32_t none = static_cast<std::int32_t>(width_);
    if (k == 0 || k == v_.slices + 1) {
      std::memset(f.inside.data(), 0, f.inside.size());
      std::fill(f.first.begin(), f.first.end(), none);
      std::fill(f.last.begin(), f.last.end(), -1);
      return;
    }
    std::memset(f.inside.data(), 0, width_);
    std::memset(f.inside.data() + (height_ - 1) * width_, 0, width_);
    f.first.front() = f.first.back() = none;
    f.last.front() = f.last.back() = -1;
    const std::int16_t level = level_;
    const std::size_t nx = v_.columns;
    for (std::size_t j = 0; j < v_.rows; ++j) {
      const std::int16_t* src = v_.voxels.data() + nx * (j + v_.rows * (k - 1));
      std::uint8_t* dst = f.inside.data() + (j + 1) * width_;
      dst[0] = dst[width_ - 1] = 0;
      std::uint8_t any = 0;
      for (std::size_t i = 0; i < nx; ++i) {
        const std::uint8_t b = src[i] >= level;
        dst[i + 1] = b;
        any |= b;
      }
      std::int32_t first = none, last = -1;
      if (any) {
        first = 1;
        while (!dst[first]) ++first;
        last = static_cast<std::int32_t>(nx);
        while (!dst[last]) --last;
      }
      f.first[j + 1] = first;
      f.last[j + 1] = last;
    }
  }

  // The vertices on the x and y edges of padded slice k, row by row.
  void slice_vertices(std::size_t k, const SliceFlags& f, std::vector<std::uint32_t>& x_id,
                      std::vector<std::uint32_t>& y_id, std::vector<Eigen::Vector3d>& vertices) const {
    const double z = offsets_[k];
    for (std::size_t j = 0; j < height_; ++j) {
      const std::uint8_t* row = f.inside.data() + j * width_;
      if (f.last[j] >= 0) {
        for (std::int32_t i = f.first[j] - 1; i <= f.last[j]; ++i) {
          if (row[i] == row[i + 1]) continue;
          x_id[j * width_ + i] = static_cast<std::uint32_t>(vertices.size());
          vertices.push_back(point(i + fraction(hu(i, j, k), hu(i + 1, j, k)), double(j), z));
        }
      }
      if (j + 1 == height_ || (f.last[j] < 0 && f.last[j + 1] < 0)) continue;
      const std::uint8_t* up = row + width_;
      const std::int32_t lo = std::min(f.first[j], f.first[j + 1]), hi = std::max(f.last[j], f.last[j + 1]);
      for (std::int32_t i = lo; i <= hi; ++i) {
        if (row[i] == up[i]) continue;
        y_id[j * width_ + i] = static_cast<std::uint32_t>(vertices.size());
        vertices.push_back(point(double(i), double(j) + fraction(hu(i, j, k), hu(i, j + 1, k)), z));
      }
    }
  }

  // The vertices on the edges from padded slice k to k + 1.
  void z_vertices(std::size_t k, const SliceFlags& a, const SliceFlags& b, std::vector<std::uint32_t>& z_id,
                  std::vector<Eigen::Vector3d>& vertices) const {
    const double z0 = offsets_[k], dz = offsets_[k + 1] - offsets_[k];
    for (std::size_t j = 0; j < height_; ++j) {
      if (a.last[j] < 0 && b.last[j] < 0) continue;
      const std::uint8_t* lower = a.inside.data() + j * width_;
      const std::uint8_t* upper = b.inside.data() + j * width_;
      const std::int32_t lo = std::min(a.first[j], b.first[j]), hi = std::max(a.last[j], b.last[j]);
      for (std::int32_t i = lo; i <= hi; ++i) {
        if (lower[i] == upper[i]) continue;
        z_id[j * width_ + i] = static_cast<std::uint32_t>(vertices.size());
        vertices.push_back(point(double(i), double(j), z0 + dz * fraction(hu(i, j, k), hu(i, j, k + 1))));
      }
    }
  }

  // The facets of the cells between padded slices k (a) and k + 1 (b).
  void layer_cells(const SliceFlags& a, const SliceFlags& b, const std::vector<std::uint32_t>& xa,
                   const std::vector<std::uint32_t>& ya, const std::vector<std::uint32_t>& xb,
                   const std::vector<std::uint32_t>& yb, const std::vector<std::uint32_t>& z,
                   std::vector<std::array<std::uint32_t, 3>>& triangles) const {
    const CaseTable& table = case_table();
    const std::size_t w = width_;
    for (std::size_t j = 0; j + 1 < height_; ++j) {
      const std::int32_t hi = std::max({a.last[j], a.last[j + 1], b.last[j], b.last[j + 1]});
      if (hi < 0) continue;
      const std::int32_t lo = std::min({a.first[j], a.first[j + 1], b.first[j], b.first[j + 1]}) - 1;
      const std::size_t r = j * w;
      const std::uint8_t* a0 = a.inside.data() + r;
      const std::uint8_t* a1 = a0 + w;
      const std::uint8_t* b0 = b.inside.data() + r;
      const std::uint8_t* b1 = b0 + w;
      // Edge e of cell i is ids[e][i] (edge numbering of edge_corners).
      const std::uint32_t* ids[12] = {xa.data() + r,     ya.data() + r + 1,     xa.data() + r + w,
                                      ya.data() + r,     xb.data() + r,         yb.data() + r + 1,
                                      xb.data() + r + w, yb.data() + r,         z.data() + r,
                                      z.data() + r + 1,  z.data() + r + w + 1, z.data() + r + w};
      for (std::int32_t i = lo; i <= hi; ++i) {
        const unsigned mask = a0[i] | (a0[i + 1] << 1) | (a1[i + 1] << 2) | (a1[i] << 3) | (b0[i] << 4) |
                              (b0[i + 1] << 5) | (b1[i + 1] << 6) | (b1[i] << 7);
        const std::size_t count = table.count[mask];
        const std::uint8_t* e = table.edges[mask].data();
        for (std::size_t t = 0; t < count; ++t, e += 3) {
          triangles.push_back({ids[e[0]][i], ids[e[1]][i], ids[e[2]][i]});
        }
      }
    }
  }

  const Volume& v_;
  double threshold_;
  std::size_t width_, height_;
  std::int16_t level_ = 0;
  Eigen::Vector3d axis_x_, axis_y_, axis_z_;
  std::vector<double> offsets_;  ///< of the padded slices, mm
};

}  // namespace

TriMesh isosurface(const Volume& volume, double threshold, const IsosurfaceOptions& options) {
  check_volume(volume, "isosurface");
  if (!(threshold > outside_hu)) {
    throw InputError("isosurface: the threshold (" + format_shortest(threshold) + " HU) must be above the air (" +
                     std::to_string(outside_hu) + " HU) the volume is padded with");
  }
  TriMesh mesh;
  if (volume.voxels.empty() || threshold > std::numeric_limits<std::int16_t>::max()) return mesh;
  case_table();  // built once, before the threads
  const Extractor extractor(volume, threshold);
  const std::size_t slab_count = (extractor.layers() + slab_layers - 1) / slab_layers;
  const std::size_t threads = std::min(options.threads == 0 ? default_thread_count() : options.threads, slab_count);
  std::vector<Scratch> scratch(threads);
  std::vector<Slab> slabs(slab_count);
  parallel_for(
      slab_count, threads,
      [&](std::size_t s, std::size_t thread) {
        Slab slab;  // filled here, not in place: neighbouring slabs would share cache lines
        extractor.run_slab(s * slab_layers, std::min((s + 1) * slab_layers, extractor.layers()), scratch[thread],
                           slab);
        slabs[s] = std::move(slab);
      },
      options.progress);
  scratch.clear();

  // Join the slabs: the last slice of each is the first of the next.
  std::vector<std::size_t> start(slab_count + 1, 0);
  for (std::size_t s = 0; s < slab_count; ++s) {
    if (s + 1 < slab_count && slabs[s].vertices.size() - slabs[s].tail != slabs[s + 1].head) {
      throw std::logic_error("isosurface: slabs disagree on a shared slice");
    }
    start[s + 1] = start[s] + slabs[s].tail;
  }
  std::vector<std::size_t> first_triangle(slab_count + 1, 0);
  for (std::size_t s = 0; s < slab_count; ++s) first_triangle[s + 1] = first_triangle[s] + slabs[s].triangles.size();
  if (start.back() > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError("isosurface: more than 2^32 vertices; use a higher threshold or a smaller volume");
  }
  // The table winds facets for a right-handed grid; a mirrored one (an
  // orthonormal direction of determinant -1) turns them inside out.
  const bool mirrored = volume.direction.determinant() < 0;
  mesh.vertices.resize(start.back());
  mesh.triangles.resize(first_triangle.back());
  parallel_for(slab_count, threads, [&](std::size_t s, std::size_t) {
    Slab& slab = slabs[s];
    std::copy(slab.vertices.begin(), slab.vertices.begin() + static_cast<std::ptrdiff_t>(slab.tail),
              mesh.vertices.begin() + static_cast<std::ptrdiff_t>(start[s]));
    const auto here = static_cast<std::uint32_t>(start[s]);
    const auto after = static_cast<std::uint32_t>(start[s + 1]);
    const auto tail = static_cast<std::uint32_t>(slab.tail);
    auto* out = mesh.triangles.data() + first_triangle[s];
    for (const auto& t : slab.triangles) {
      for (int c = 0; c < 3; ++c) (*out)[c] = t[c] < tail ? here + t[c] : after + (t[c] - tail);
      if (mirrored) std::swap((*out)[1], (*out)[2]);
      ++out;
    }
    slab = Slab();
  });
  return mesh;
}

}  // namespace vakhum
