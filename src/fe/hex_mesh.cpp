// Grid-based hexahedral meshing with a boundary layer: Schneiders 1996,
// "A grid-based algorithm for the generation of hexahedral element meshes",
// Engineering with Computers 12:168-177 (the grid, the cells inside, the
// layer of elements joining them to the surface); Mitchell & Tautges 1995
// (pillowing); validity-guarded smoothing after Knupp 2000, "Achieving
// finite element mesh quality via optimization of the Jacobian matrix norm
// and associated quantities", IJNME 48 (a move is kept only if no element
// gets worse than the floor). The stages are listed in hex_mesh.h.
#include "vakhum/fe/hex_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "vakhum/fe/element_quality.h"
#include "vakhum/geometry/aabb_tree.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/inside_grid.h"
#include "vakhum/surface/mesh_topology.h"

namespace vakhum {
namespace {

constexpr std::size_t max_grid_cells = 50'000'000;
constexpr int grid_padding = 2;
constexpr double shallow_depth = 1.0 / 3.0;  // in cubes, see stage 1  // empty cubes around the box, so that stage 2 never reaches the border

// The grid direction of the outward normal of each of hexa8_faces (fe_mesh.h).
constexpr int face_normal[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
// The grid offset of each hexa8 corner from the cube's (i, j, k).
constexpr int corner_offset[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                     {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// The signed volume the surface encloses (divergence theorem, as in
// mesh_checks.h, about the first vertex for conditioning).
double enclosed_volume(const TriMesh& s) {
  double six_v = 0;
  const Eigen::Vector3d& o = s.vertices.front();
  for (const auto& t : s.triangles) {
    six_v += (s.vertices[t[0]] - o).dot((s.vertices[t[1]] - o).cross(s.vertices[t[2]] - o));
  }
  return six_v / 6.0;
}

// Every edge in exactly two facets, once each way: the parity of stage 1
// and the outward side of stage 4 mean nothing otherwise.
void check_closed(const TriMesh& surface, const std::string& name) {
  const MeshEdges edges = mesh_edges(surface);
  std::size_t open = 0, non_manifold = 0, misoriented = 0;
  for (const auto& e : edges.edges) {
    if (e.count == 1) ++open;
    if (e.count > 2) ++non_manifold;
    if (e.count == 2 && edges.uses[e.first].forward == edges.uses[e.first + 1].forward) ++misoriented;
  }
  if (surface.triangles.empty() || open + non_manifold + misoriented > 0) {
    std::ostringstream message;
    message << name << ": cannot be meshed: the surface must be closed and consistently oriented, but it has "
            << surface.triangles.size() << " facets, " << open << " open edges, " << non_manifold
            << " edges of more than two facets and " << misoriented << " misoriented edges";
    throw InputError(message.str());
  }
}

// The 2 x 2 x 2 cubes around a grid vertex as an 8-bit pattern (bit
// a + 2b + 4c for the cube at offset (a, b, c)). A pattern is manifold when
// its in-cubes are face-connected and so are its out-cubes; then the
// boundary quads around the vertex form one disc. (A grid edge with two
// diagonal in-cubes and two out-cubes around it makes both of its end
// vertices non-manifold, so checking vertices covers the edges too.)
int components(int members) {
  int seen = 0, count = 0;
  for (int start = 0; start < 8; ++start) {
    if (!(members >> start & 1) || (seen >> start & 1)) continue;
    ++count;
    int stack[8], top = 0;
    stack[top++] = start;
    seen |= 1 << start;
    while (top > 0) {
      const int c = stack[--top];
      for (int bit = 1; bit < 8; bit <<= 1) {  // face neighbours differ in one offset
        const int n = c ^ bit;
        if ((members >> n & 1) && !(seen >> n & 1)) {
          seen |= 1 << n;
          stack[top++] = n;
        }
      }
    }
  }
  return count;
}

// A saddle: boundary quads at the vertex facing both ways along one axis
// (an in-cube with an out-cube above it, and another with one below). No
// offset of the vertex's layer copy then lies outside both quads, and their
// layer elements start flat at that corner (stage 3).
bool saddle(int pattern) {
  for (int bit = 1; bit < 8; bit <<= 1) {
    bool up = false, down = false;
    for (int c = 0; c < 8; ++c) {
      if ((c & bit) || !((pattern >> c & 1) ^ (pattern >> (c | bit) & 1))) continue;
      (pattern >> c & 1 ? up : down) = true;  // the in-cube below its out-cube, or above it
    }
    if (up && down) return true;
  }
  return false;
}

// The cube to add to a pattern: the out-cube with the most in-cube face
// neighbours (it joins in-components, or takes one out-cube away from a
// split set of out-cubes), among those that `allowed` (a bit per cube)
// lets in; -1 if none.
int cube_to_add(int pattern, int allowed) {
  int best = -1, best_count = -1;
  for (int c = 0; c < 8; ++c) {
    if ((pattern >> c & 1) || !(allowed >> c & 1)) continue;
    int count = 0;
    for (int bit = 1; bit < 8; bit <<= 1) count += pattern >> (c ^ bit) & 1;
    if (count > best_count) {
      best = c;
      best_count = count;
    }
  }
  return best;
}

// For each pattern: -1 if manifold and not a saddle, else the cube to add
// (cube_to_add with any cube allowed).
std::array<int, 256> manifold_repairs() {
  std::array<int, 256> repair{};
  for (int pattern = 0; pattern < 256; ++pattern) {
    repair[pattern] = -1;
    if (components(pattern) <= 1 && components(~pattern & 255) <= 1 && !saddle(pattern)) continue;
    repair[pattern] = cube_to_add(pattern, 255);
  }
  return repair;
}

struct CubeGrid {
  Eigen::Vector3d origin;  // position of node (0, 0, 0)
  double h = 0;
  std::size_t nx = 0, ny = 0, nz = 0;  // cubes along each axis
  std::size_t cell(std::size_t i, std::size_t j, std::size_t k) const { return i + nx * (j + ny * k); }
  std::size_t node(std::size_t i, std::size_t j, std::size_t k) const { return i + (nx + 1) * (j + (ny + 1) * k); }
};

// Node adjacency, compressed rows: the elements of each node, and the
// nodes joined to it by an element edge.
struct Adjacency {
  std::vector<std::size_t> element_start, elements;
  std::vector<std::size_t> neighbour_start, neighbours;
};

constexpr int hexa8_edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                    {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

Adjacency adjacency(std::size_t node_count, const std::vector<std::array<std::uint32_t, 8>>& hexes) {
  Adjacency a;
  a.element_start.assign(node_count + 1, 0);
  for (const auto& e : hexes) {
    for (std::uint32_t n : e) ++a.element_start[n + 1];
  }
  for (std::size_t n = 0; n < node_count; ++n) a.element_start[n + 1] += a.element_start[n];
  a.elements.resize(a.element_start.back());
  std::vector<std::size_t> fill(a.element_start.begin(), a.element_start.end() - 1);
  for (std::size_t e = 0; e < hexes.size(); ++e) {
    for (std::uint32_t n : hexes[e]) a.elements[fill[n]++] = e;
  }
  // Neighbours: the edge ends over the node's elements, without repeats.
  a.neighbour_start.assign(node_count + 1, 0);
  std::vector<std::vector<std::size_t>> lists(node_count);
  for (const auto& e : hexes) {
    for (const auto& edge : hexa8_edges) {
      lists[e[edge[0]]].push_back(e[edge[1]]);
      lists[e[edge[1]]].push_back(e[edge[0]]);
    }
  }
  for (std::size_t n = 0; n < node_count; ++n) {
    std::sort(lists[n].begin(), lists[n].end());
    lists[n].erase(std::unique(lists[n].begin(), lists[n].end()), lists[n].end());
    a.neighbour_start[n + 1] = a.neighbour_start[n] + lists[n].size();
  }
  a.neighbours.reserve(a.neighbour_start.back());
  for (const auto& list : lists) a.neighbours.insert(a.neighbours.end(), list.begin(), list.end());
  return a;
}

Hexa8Corners corners_of(const std::array<std::uint32_t, 8>& e, const std::vector<Eigen::Vector3d>& x) {
  Hexa8Corners c;
  for (int k = 0; k < 8; ++k) c[k] = x[e[k]];
  return c;
}

}  // namespace

double hex_mesh_element_size(double volume, int level) {
  if (level < 1 || level > 6) {
    throw InputError("hex mesh level " + std::to_string(level) + ": expected 1 to 6");
  }
  if (!(volume > 0)) throw InputError("hex mesh: the solid has no volume");
  return std::cbrt(volume) / 10.0 * std::pow(2.0, -(level - 1) / 2.0);
}

FeMesh hex_mesh(const TriMesh& surface, const HexMeshOptions& options) {
  check_tri_mesh(surface, options.name);
  check_closed(surface, options.name);
  const double volume = enclosed_volume(surface);
  if (!(volume > 0)) {
    throw InputError(options.name + ": cannot be meshed: its facets enclose a volume of " + std::to_string(volume) +
                     " mm^3 (they must face outward, counter-clockwise seen from outside)");
  }
  const double h = options.element_size > 0 ? options.element_size : hex_mesh_element_size(volume, options.level);
  if (!std::isfinite(h)) throw InputError(options.name + ": element size must be finite");
  const std::size_t passes = static_cast<std::size_t>(std::max(0, options.passes));
  const std::size_t total_steps = 6 + passes;
  std::size_t steps_done = 0;
  const auto step = [&] {
    if (options.progress) options.progress(++steps_done, total_steps);
  };

  // 1. The grid, centred on the surface's box, and its cubes inside.
  Eigen::AlignedBox3d box;
  for (const auto& v : surface.vertices) box.extend(v);
  CubeGrid grid;
  grid.h = h;
  std::array<std::size_t, 3> n{};
  for (int axis = 0; axis < 3; ++axis) {
    const double cubes = std::ceil(box.sizes()[axis] / h) + 2 * grid_padding;
    if (cubes * h > 0 && cubes > static_cast<double>(max_grid_cells)) {
      throw InputError(options.name + ": element size " + std::to_string(h) + " mm is too small for the surface");
    }
    n[axis] = static_cast<std::size_t>(cubes);
  }
  grid.nx = n[0];
  grid.ny = n[1];
  grid.nz = n[2];
  if (static_cast<double>(grid.nx) * static_cast<double>(grid.ny) * static_cast<double>(grid.nz) >
      static_cast<double>(max_grid_cells)) {
    std::ostringstream message;
    message << options.name << ": element size " << h << " mm needs a grid of " << grid.nx << " x " << grid.ny
            << " x " << grid.nz << " cubes, more than " << max_grid_cells;
    throw InputError(message.str());
  }
  grid.origin = box.center() - 0.5 * h * Eigen::Vector3d(double(grid.nx), double(grid.ny), double(grid.nz));
  std::vector<std::uint8_t> in = inside_grid(surface, grid.origin + Eigen::Vector3d::Constant(0.5 * h), h, n,
                                             options.threads);
  step();
  // Cubes whose centre is less than a third of a cube inside are taken
  // out: the layer of stage 3 then starts inside the surface nearly
  // everywhere, and its outer nodes move out to the surface, not in past
  // the core. (An isolated cube stays, see below: nothing else would mesh
  // a part that thin.)
  const AabbTree tree(surface.vertices, surface.triangles);
  std::vector<std::uint8_t> inside;  // the cubes whose centre is inside, before the shallow ones are taken out
  {
    std::vector<std::size_t> shallow;
    for (std::size_t k = 1; k + 1 < grid.nz; ++k) {
      for (std::size_t j = 1; j + 1 < grid.ny; ++j) {
        for (std::size_t i = 1; i + 1 < grid.nx; ++i) {
          const std::size_t c = grid.cell(i, j, k);
          if (!in[c]) continue;
          const bool on_boundary = !in[c - 1] || !in[c + 1] || !in[c - grid.nx] || !in[c + grid.nx] ||
                                   !in[c - grid.nx * grid.ny] || !in[c + grid.nx * grid.ny];
          if (on_boundary) shallow.push_back(c);
        }
      }
    }
    std::vector<std::uint8_t> remove(shallow.size(), 0);
    const double depth = shallow_depth * h;
    parallel_for(shallow.size(), options.threads, [&](std::size_t s, std::size_t) {
      const std::size_t c = shallow[s];
      const std::size_t i = c % grid.nx, j = c / grid.nx % grid.ny, k = c / (grid.nx * grid.ny);
      const Eigen::Vector3d centre = grid.origin + h * Eigen::Vector3d(double(i) + 0.5, double(j) + 0.5, double(k) + 0.5);
      remove[s] = tree.closest_point(centre, depth * depth).triangle != AabbTree::no_triangle;
    });
    std::vector<std::uint8_t> eroded = in;
    for (std::size_t s = 0; s < shallow.size(); ++s) {
      if (remove[s]) eroded[shallow[s]] = 0;
    }
    // A cube stays if none of its six face neighbours is left in, so that
    // a part thinner than a cube keeps its last cubes.
    for (std::size_t s = 0; s < shallow.size(); ++s) {
      if (!remove[s]) continue;
      const std::size_t c = shallow[s];
      const std::size_t steps[6] = {1, grid.nx, grid.nx * grid.ny};
      bool wall = true;
      for (int a = 0; a < 3 && wall; ++a) {
        if (eroded[c - steps[a]] || eroded[c + steps[a]]) wall = false;
      }
      if (wall) eroded[c] = 1;
    }
    inside = std::move(in);
    in = std::move(eroded);
  }
  step();

  // 2. Manifold boundary: add cubes until every vertex pattern is manifold
  // and no vertex is a saddle. A cube whose centre is inside the surface
  // (one of the shallow ones) is added first where one would do, so that
  // the boundary stays near the surface. Adding only ever grows the set, so
  // this ends.
  static const std::array<int, 256> repair = manifold_repairs();
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 1; k < grid.nz; ++k) {
      for (std::size_t j = 1; j < grid.ny; ++j) {
        for (std::size_t i = 1; i < grid.nx; ++i) {
          int pattern = 0, pattern_inside = 0;
          for (int c = 0; c < 8; ++c) {
            const std::size_t cell = grid.cell(i - 1 + (c & 1), j - 1 + (c >> 1 & 1), k - 1 + (c >> 2 & 1));
            pattern |= in[cell] << c;
            pattern_inside |= inside[cell] << c;
          }
          if (pattern == 0 || pattern == 255 || repair[pattern] < 0) continue;
          const int shallow_cube = cube_to_add(pattern, pattern_inside);
          const int c = shallow_cube >= 0 ? shallow_cube : repair[pattern];
          in[grid.cell(i - 1 + (c & 1), j - 1 + (c >> 1 & 1), k - 1 + (c >> 2 & 1))] = 1;
          changed = true;
        }
      }
    }
  }
  step();

  // 3. The core hexahedra, the boundary quads, and the boundary layer.
  std::vector<std::uint32_t> node_of(static_cast<std::size_t>(grid.nx + 1) * (grid.ny + 1) * (grid.nz + 1),
                                     0xffffffffu);
  std::vector<Eigen::Vector3d> x;
  std::vector<std::uint8_t> colour;  // parity class of the grid node; + 8 for an outer (layer) node
  std::vector<std::array<std::uint32_t, 8>> hexes;
  struct Quad {
    std::array<std::uint32_t, 4> nodes;  // counter-clockwise seen from outside
    int normal;                          // index into face_normal
  };
  std::vector<Quad> quads;
  for (std::size_t k = 0; k < grid.nz; ++k) {
    for (std::size_t j = 0; j < grid.ny; ++j) {
      for (std::size_t i = 0; i < grid.nx; ++i) {
        if (!in[grid.cell(i, j, k)]) continue;
        std::array<std::uint32_t, 8> e{};
        for (int c = 0; c < 8; ++c) {
          const std::size_t gi = i + std::size_t(corner_offset[c][0]), gj = j + std::size_t(corner_offset[c][1]),
                            gk = k + std::size_t(corner_offset[c][2]);
          std::uint32_t& id = node_of[grid.node(gi, gj, gk)];
          if (id == 0xffffffffu) {
            id = static_cast<std::uint32_t>(x.size());
            x.push_back(grid.origin + h * Eigen::Vector3d(double(gi), double(gj), double(gk)));
            colour.push_back(static_cast<std::uint8_t>((gi & 1) + 2 * (gj & 1) + 4 * (gk & 1)));
          }
          e[c] = id;
        }
        for (int f = 0; f < 6; ++f) {
          const std::size_t ni = i + std::size_t(face_normal[f][0] + 1) - 1;
          const std::size_t nj = j + std::size_t(face_normal[f][1] + 1) - 1;
          const std::size_t nk = k + std::size_t(face_normal[f][2] + 1) - 1;
          if (in[grid.cell(ni, nj, nk)]) continue;
          quads.push_back({{e[hexa8_faces[f][0]], e[hexa8_faces[f][1]], e[hexa8_faces[f][2]], e[hexa8_faces[f][3]]}, f});
        }
        hexes.push_back(e);
      }
    }
  }
  in.clear();
  in.shrink_to_fit();
  inside.clear();
  inside.shrink_to_fit();
  node_of.clear();
  node_of.shrink_to_fit();

  // The outer copy of each boundary node starts a little outside it, along
  // the mean of its quads' normals, so that every layer element starts with
  // volume; where that inverts one, the offset is halved.
  const std::size_t core_nodes = x.size();
  std::vector<std::uint32_t> outer_of(core_nodes, 0xffffffffu);
  std::vector<Eigen::Vector3d> normal(core_nodes, Eigen::Vector3d::Zero());
  for (const Quad& q : quads) {
    for (std::uint32_t v : q.nodes) {
      normal[v] += Eigen::Vector3d(face_normal[q.normal][0], face_normal[q.normal][1], face_normal[q.normal][2]);
      if (outer_of[v] == 0xffffffffu) {
        outer_of[v] = static_cast<std::uint32_t>(x.size());
        x.push_back(x[v]);
        colour.push_back(static_cast<std::uint8_t>(colour[v] + 8));
      }
    }
  }
  std::vector<double> offset(core_nodes, 0.25 * h);
  const std::size_t core_hexes = hexes.size();
  for (const Quad& q : quads) {
    hexes.push_back({q.nodes[0], q.nodes[1], q.nodes[2], q.nodes[3], outer_of[q.nodes[0]], outer_of[q.nodes[1]],
                     outer_of[q.nodes[2]], outer_of[q.nodes[3]]});
  }
  for (int attempt = 0; attempt < 12; ++attempt) {
    for (std::size_t v = 0; v < core_nodes; ++v) {
      if (outer_of[v] == 0xffffffffu) continue;
      const double length = normal[v].norm();
      x[outer_of[v]] = x[v] + (length > 0 ? offset[v] / length : 0.0) * normal[v];
    }
    bool all_valid = true;
    for (std::size_t e = core_hexes; e < hexes.size(); ++e) {
      if (hexa8_min_corner_determinant(corners_of(hexes[e], x)) > 0) continue;
      all_valid = false;
      for (int c = 0; c < 4; ++c) offset[hexes[e][c]] *= 0.5;
    }
    if (all_valid) break;
  }
  step();

  // 4. Relaxation, one colour class at a time. Two nodes of the same class
  // never share an element (their grid indices differ by 2 somewhere, or
  // they are the inner and outer copy of one index, which are in different
  // classes), so the nodes of a class move in parallel without conflict.
  const Adjacency adj = adjacency(x.size(), hexes);
  std::vector<double> quality(hexes.size());
  for (std::size_t e = 0; e < hexes.size(); ++e) quality[e] = hexa8_scaled_jacobian(corners_of(hexes[e], x));
  std::vector<std::vector<std::size_t>> classes(16);
  for (std::size_t v = 0; v < x.size(); ++v) classes[colour[v]].push_back(v);
  const std::vector<std::uint8_t> is_outer = [&] {
    std::vector<std::uint8_t> o(x.size(), 0);
    for (std::size_t v = core_nodes; v < x.size(); ++v) o[v] = 1;
    return o;
  }();
  const double quality_floor = options.min_scaled_jacobian;
  // The scaled Jacobian is a ratio of small numbers when two nodes nearly
  // meet (two outer nodes sent to the same point of a crest) and can then
  // look fine for an element with no volume; so no edge at the moving node
  // may become shorter than h/50, or than it was where it was shorter.
  const double edge_floor = 0.02 * h;
  const auto edges_kept = [&](std::size_t v, const Eigen::Vector3d& from) {
    for (std::size_t a = adj.neighbour_start[v]; a < adj.neighbour_start[v + 1]; ++a) {
      const Eigen::Vector3d& w = x[adj.neighbours[a]];
      if ((x[v] - w).norm() < std::min(edge_floor, (from - w).norm())) return false;
    }
    return true;
  };

  // Tries x[v] = target, then half and a quarter of the way: the first
  // that keeps every element of v at the quality floor, or at its old
  // quality where that was below the floor, and its edges (above), is kept.
  const auto try_move = [&](std::size_t v, const Eigen::Vector3d& target) {
    const Eigen::Vector3d start = x[v];
    double new_quality[32];  // a node has at most 8 core + 12 layer elements
    const std::size_t first = adj.element_start[v], count = adj.element_start[v + 1] - first;
    for (const double fraction : {1.0, 0.5, 0.25}) {
      x[v] = start + fraction * (target - start);
      bool ok = edges_kept(v, start);
      for (std::size_t a = 0; a < count && ok; ++a) {
        const std::size_t e = adj.elements[first + a];
        new_quality[a] = hexa8_scaled_jacobian(corners_of(hexes[e], x));
        ok = new_quality[a] >= std::min(quality_floor, quality[e]);
      }
      if (ok) {
        for (std::size_t a = 0; a < count; ++a) quality[adj.elements[first + a]] = new_quality[a];
        return;
      }
    }
    x[v] = start;
  };

  // Each outer node keeps the last surface point it was sent to: it bounds
  // the next closest-point search (the node moves little between passes,
  // so most of the tree is pruned).
  std::vector<Eigen::Vector3d> surface_point(x.size() - core_nodes);
  for (std::size_t v = 0; v < core_nodes; ++v) {
    if (outer_of[v] != 0xffffffffu) surface_point[outer_of[v] - core_nodes] = x[outer_of[v]];
  }
  const auto project = [&](std::size_t outer, const Eigen::Vector3d& p) {
    Eigen::Vector3d& last = surface_point[outer - core_nodes];
    const double bound = (p - last).norm() + 1e-9 * h;
    AabbTree::Closest found = tree.closest_point(p, bound * bound);
    if (found.triangle == AabbTree::no_triangle) found = tree.closest_point(p);
    last = found.point;
    return found.point;
  };

  for (std::size_t pass = 0; pass < passes; ++pass) {
    for (const auto& members : classes) {
      constexpr std::size_t block = 512;
      parallel_for((members.size() + block - 1) / block, options.threads, [&](std::size_t b, std::size_t) {
        const std::size_t end = std::min(members.size(), (b + 1) * block);
        for (std::size_t m = b * block; m < end; ++m) {
          const std::size_t v = members[m];
          Eigen::Vector3d average = Eigen::Vector3d::Zero();
          int count = 0;
          for (std::size_t a = adj.neighbour_start[v]; a < adj.neighbour_start[v + 1]; ++a) {
            const std::size_t w = adj.neighbours[a];
            // An outer node is smoothed among outer nodes only: within the
            // surface, not towards the inside.
            if (is_outer[v] && !is_outer[w]) continue;
            average += x[w];
            ++count;
          }
          if (count == 0) continue;
          average /= count;
          Eigen::Vector3d target;
          if (is_outer[v]) {
            // The first pass goes straight to the surface; later ones
            // smooth in it, half way to the neighbours' mean, then project.
            target = project(v, pass == 0 ? x[v] : 0.5 * (x[v] + average));
          } else {
            target = 0.5 * (x[v] + average);
          }
          // Nodes deep inside the grid have nowhere to go.
          if ((target - x[v]).squaredNorm() < 1e-12 * h * h) continue;
          try_move(v, target);
        }
      });
    }
    step();
  }

  // 5. Volume: bilinear faces with their corners on a curved surface cut
  // under it where it is convex and bridge over it where it is concave.
  // Where the surface is a paraboloid over a face, the mean gap between
  // them is 2/3 of the gap at the face's centre plus 1/3 of the mean gap at
  // its corners (the mean of u^2 + v^2 over the square [-1, 1]^2 is 2/3).
  // Each outer node moves along its normal by the mean of that estimate
  // over its faces, three times, under the quality rule of stage 4: the
  // faces then balance the surface in the mean (a least-squares fit rather
  // than interpolation), and the mesh keeps the solid's volume.
  const std::size_t layer_count = hexes.size() - core_hexes;
  const std::size_t outer_count = x.size() - core_nodes;
  for (int round = 0; round < 3; ++round) {
    std::vector<Eigen::Vector3d> node_surface(outer_count);
    parallel_for(outer_count, options.threads, [&](std::size_t o, std::size_t) {
      node_surface[o] = tree.closest_point(x[core_nodes + o]).point;
    });
    std::vector<double> mean_gap(layer_count);
    std::vector<Eigen::Vector3d> face_normal_of(layer_count);
    parallel_for(layer_count, options.threads, [&](std::size_t f, std::size_t) {
      const auto& e = hexes[core_hexes + f];
      const Eigen::Vector3d centre = 0.25 * (x[e[4]] + x[e[5]] + x[e[6]] + x[e[7]]);
      const Eigen::Vector3d across = (x[e[6]] - x[e[4]]).cross(x[e[7]] - x[e[5]]);  // diagonals: outward
      const Eigen::Vector3d normal_f = across.squaredNorm() > 0 ? across.normalized() : Eigen::Vector3d::Zero();
      double corner_gap = 0;
      for (int c = 4; c < 8; ++c) corner_gap += 0.25 * (node_surface[e[c] - core_nodes] - x[e[c]]).dot(normal_f);
      const double centre_gap = (tree.closest_point(centre).point - centre).dot(normal_f);
      mean_gap[f] = 2.0 / 3.0 * centre_gap + 1.0 / 3.0 * corner_gap;
      face_normal_of[f] = normal_f;
    });
    std::vector<double> shift(outer_count, 0.0);
    std::vector<Eigen::Vector3d> node_normal(outer_count, Eigen::Vector3d::Zero());
    std::vector<int> faces_of(outer_count, 0);
    for (std::size_t f = 0; f < layer_count; ++f) {
      for (int c = 4; c < 8; ++c) {
        const std::size_t o = hexes[core_hexes + f][c] - core_nodes;
        shift[o] += mean_gap[f];
        node_normal[o] += face_normal_of[f];
        ++faces_of[o];
      }
    }
    for (std::size_t o = 0; o < outer_count; ++o) {
      if (faces_of[o] == 0 || node_normal[o].squaredNorm() == 0) continue;
      const std::size_t v = core_nodes + o;
      try_move(v, x[v] + shift[o] / faces_of[o] * node_normal[o].normalized());
    }
  }
  step();

  // 6. Elements still below the floor (they began below it in the layer,
  // where the mean of a node's quad normals suits some of its quads
  // poorly, and the smoothing did not lift them): each of their
  // nodes tries steps of h/4, h/10 and h/40 along the axes and keeps the one
  // that raises the worst of its elements most, the worst never falling.
  // Outer nodes may leave the surface here: an element's validity comes
  // first. Few elements, so one thread.
  for (int round = 0; round < 40; ++round) {
    std::vector<std::size_t> nodes;
    for (std::size_t e = 0; e < hexes.size(); ++e) {
      if (quality[e] < quality_floor) nodes.insert(nodes.end(), hexes[e].begin(), hexes[e].end());
    }
    if (nodes.empty()) break;
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    bool improved = false;
    for (const std::size_t v : nodes) {
      const std::size_t first = adj.element_start[v], count = adj.element_start[v + 1] - first;
      const Eigen::Vector3d start = x[v];
      // The worst scaled Jacobian around v; -infinity where an edge at v
      // became too short.
      const auto worst = [&] {
        if (!edges_kept(v, start)) return -std::numeric_limits<double>::infinity();
        double w = 1.0;
        for (std::size_t a = 0; a < count; ++a) {
          w = std::min(w, hexa8_scaled_jacobian(corners_of(hexes[adj.elements[first + a]], x)));
        }
        return w;
      };
      double best = worst();
      Eigen::Vector3d best_at = start;
      for (const double length : {0.25 * h, 0.1 * h, 0.025 * h}) {
        for (int axis = 0; axis < 3; ++axis) {
          for (const double sign : {-1.0, 1.0}) {
            Eigen::Vector3d candidate = start;
            candidate[axis] += sign * length;
            x[v] = candidate;
            const double w = worst();
            if (w > best) {
              best = w;
              best_at = candidate;
            }
          }
        }
      }
      x[v] = best_at;
      if (best_at != start) improved = true;
      for (std::size_t a = 0; a < count; ++a) {
        const std::size_t e = adj.elements[first + a];
        quality[e] = hexa8_scaled_jacobian(corners_of(hexes[e], x));
      }
    }
    if (!improved) break;
  }
  step();

  // The output, with ids 1..N in creation order.
  FeMesh mesh;
  std::ostringstream title;
  title << "vakhum hex_mesh ";
  if (options.element_size > 0) {
    title << "element size " << h << " mm";
  } else {
    title << "level " << options.level << ", element size " << h << " mm";
  }
  mesh.title = title.str();
  mesh.nodes = std::move(x);
  mesh.node_ids.resize(mesh.nodes.size());
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) mesh.node_ids[v] = static_cast<std::int64_t>(v + 1);
  mesh.elements.reserve(hexes.size());
  for (std::size_t e = 0; e < hexes.size(); ++e) {
    FeElement element;
    element.id = static_cast<std::int64_t>(e + 1);
    element.type = ElementType::hexa8;
    element.nodes.assign(hexes[e].begin(), hexes[e].end());
    mesh.elements.push_back(std::move(element));
  }
  return mesh;
}

}  // namespace vakhum
