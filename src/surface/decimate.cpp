// Quadric error metric edge collapse:
//   M. Garland, P. S. Heckbert, "Surface simplification using quadric error
//   metrics", SIGGRAPH 1997 (quadrics, optimal placement, boundary planes);
//   T. K. Dey, H. Edelsbrunner, S. Guha, D. V. Nekhayev, "Topology preserving
//   edge contraction", Publ. Inst. Math. 66 (1999) (the link condition).
// Used to make the guide's medium and small resolutions (§3.3, Table 2).
//
// Data: vertex -> facet lists in one array (CSR built once; a list that
// outgrows its slot moves to the end of the array), a binary heap of edge
// candidates with lazy deletion (each vertex has a version stamp; an entry
// is stale when a stamp changed), and per-vertex marks instead of sets.
#include "vakhum/surface/decimate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_checks.h"

namespace vakhum {
namespace {

using Eigen::Vector3d;
using Index = std::uint32_t;

// Symmetric 4x4 quadric Q = sum w (n, d)(n, d)^T of the planes n.x + d = 0
// (Garland & Heckbert eq. 2); the error of a point p is (p,1)^T Q (p,1).
struct Quadric {
  double xx = 0, xy = 0, xz = 0, xw = 0, yy = 0, yz = 0, yw = 0, zz = 0, zw = 0, ww = 0;

  static Quadric plane(const Vector3d& n, double d, double weight) {
    return {weight * n.x() * n.x(), weight * n.x() * n.y(), weight * n.x() * n.z(), weight * n.x() * d,
            weight * n.y() * n.y(), weight * n.y() * n.z(), weight * n.y() * d,   weight * n.z() * n.z(),
            weight * n.z() * d,     weight * d * d};
  }
  Quadric& operator+=(const Quadric& q) {
    xx += q.xx; xy += q.xy; xz += q.xz; xw += q.xw; yy += q.yy;
    yz += q.yz; yw += q.yw; zz += q.zz; zw += q.zw; ww += q.ww;
    return *this;
  }
  friend Quadric operator+(Quadric a, const Quadric& b) { return a += b; }

  double error(const Vector3d& p) const {
    const double x = p.x(), y = p.y(), z = p.z();
    return x * (xx * x + 2 * (xy * y + xz * z + xw)) + y * (yy * y + 2 * (yz * z + yw)) + z * (zz * z + 2 * zw) + ww;
  }

  // The minimiser of error(): solves A p = -b (eq. 1 of §4), A the upper 3x3.
  // False when A is ill-conditioned (flat or creased neighbourhoods), where
  // the minimiser is a plane or a line and far from the edge.
  bool minimiser(Vector3d& p) const {
    const double c00 = yy * zz - yz * yz, c01 = xz * yz - xy * zz, c02 = xy * yz - xz * yy;
    const double det = xx * c00 + xy * c01 + xz * c02;
    const double trace = xx + yy + zz;
    if (!(std::abs(det) > 1e-10 * trace * trace * trace)) return false;
    const double c11 = xx * zz - xz * xz, c12 = xy * xz - xx * yz, c22 = xx * yy - xy * xy;
    const double bx = -xw, by = -yw, bz = -zw;
    p = Vector3d(c00 * bx + c01 * by + c02 * bz, c01 * bx + c11 * by + c12 * bz, c02 * bx + c12 * by + c22 * bz) / det;
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
  }
};

constexpr Index no_index = std::numeric_limits<Index>::max();

// A heap entry, 16 bytes. Stamps only grow, so the sum of the two
// endpoints' stamps is unchanged exactly when neither has changed.
struct Candidate {
  float cost;
  Index u, v;
  Index stamps;
};
// A 4-ary min-heap of candidates: half the depth of a binary heap, and the
// four children of a node (64 bytes) share about one cache line, which
// matters since most of the decimation time is spent in heap pops.
class CandidateHeap {
 public:
  bool empty() const { return entries_.empty(); }
  void reserve(std::size_t n) { entries_.reserve(n); }
  void clear() { entries_.clear(); }
  /// Appends without ordering; heapify() must follow before pop().
  void append(const Candidate& c) { entries_.push_back(c); }
  void heapify() {
    for (std::size_t i = entries_.size() / 4 + 1; i-- > 0;) sift_down(i);
  }
  void push(const Candidate& c) {
    entries_.push_back(c);
    std::size_t i = entries_.size() - 1;
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(c.cost < entries_[parent].cost)) break;
      entries_[i] = entries_[parent];
      i = parent;
    }
    entries_[i] = c;
  }
  Candidate pop() {
    const Candidate top = entries_.front();
    entries_.front() = entries_.back();
    entries_.pop_back();
    if (!entries_.empty()) sift_down(0);
    return top;
  }

 private:
  void sift_down(std::size_t i) {
    const std::size_t n = entries_.size();
    if (i >= n) return;
    const Candidate c = entries_[i];
    while (true) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t least = first;
      const std::size_t last = std::min(first + 4, n);
      for (std::size_t k = first + 1; k < last; ++k) {
        if (entries_[k].cost < entries_[least].cost) least = k;
      }
      if (!(entries_[least].cost < c.cost)) break;
      entries_[i] = entries_[least];
      i = least;
    }
    entries_[i] = c;
  }

  std::vector<Candidate> entries_;
};

// 4 sqrt(3) area / sum of squared edges, from the cross product of two edges.
double facet_quality(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& normal) {
  const double edges = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return edges > 0 ? 2 * std::numbers::sqrt3 * normal.norm() / edges : 0.0;
}

class Decimation {
 public:
  /// `frozen`: empty, or one flag per vertex; a flagged vertex never moves.
  Decimation(const TriMesh& mesh, const DecimateOptions& options, const std::vector<std::uint8_t>& frozen)
      : options_(options) {
    cos_max_turn_ = std::cos(options.max_normal_turn_degrees * std::numbers::pi / 180.0);
    position_ = mesh.vertices;
    facet_ = mesh.triangles;
    build_facet_lists();
    build_quadrics_and_locks();
    for (std::size_t v = 0; v < frozen.size(); ++v) locked_[v] = locked_[v] | frozen[v];
    merged_into_.resize(position_.size());
    for (Index v = 0; v < position_.size(); ++v) merged_into_[v] = v;
    alive_facets_ = facet_.size();
    heap_.reserve(2 * facet_.size());  // 1.5 per facet at first, and the pushes
  }

  void run() {
    const std::size_t target = options_.target_facets;
    const std::size_t total = alive_facets_ - target;
    std::size_t reported = 0;
    // A refused candidate is dropped; it may become possible once its
    // neighbourhood changes, so when the heap runs dry the remaining edges
    // are queued again, as long as the last round collapsed something. One
    // round is the rule on real meshes; the cap bounds the time on
    // pathological ones (each round costs a pass over all edges).
    constexpr int max_rounds = 100;
    bool progressed = true;
    for (int round = 0; round < max_rounds && alive_facets_ > target && progressed; ++round) {
      progressed = false;
      queue_all_edges();
      while (alive_facets_ > target && !heap_.empty()) {
        const Candidate c = heap_.pop();
        if (!vertex_alive_[c.u] || !vertex_alive_[c.v] || stamp_[c.u] + stamp_[c.v] != c.stamps)
          continue;
        if (!collapse(c.u, c.v, true)) continue;
        progressed = true;
        const std::size_t done = facet_.size() - alive_facets_;
        if (options_.progress && done >= reported + 4096) {
          reported = done;
          options_.progress(std::min(done, total), total);
        }
      }
    }
    if (options_.progress) options_.progress(total, total);
  }

  /// The collapses of an earlier decimation of the same mesh (its
  /// collapses()), in their order, where both ends are still free and the
  /// guards still allow them; then run() for the facets left above the
  /// target. Where nothing was frozen, the same result, without the heap.
  void replay(const std::vector<std::pair<Index, Index>>& earlier) {
    for (const auto& [u, v] : earlier) {
      if (alive_facets_ <= options_.target_facets) break;
      if (vertex_alive_[u] && vertex_alive_[v] && !locked_[u] && !locked_[v]) collapse(u, v, false);
    }
    run();
  }

  /// The collapses made, (kept vertex, merged vertex), in order.
  const std::vector<std::pair<Index, Index>>& collapses() const { return collapses_; }

  std::size_t alive_facets() const { return alive_facets_; }

  /// For each input vertex, the vertex of result() it was merged into
  /// (every input vertex of a live facet has one).
  std::vector<Index> result_vertex_of_input() const {
    const std::vector<Index> renumber = result_numbering();
    std::vector<Index> out(position_.size());
    for (Index v = 0; v < position_.size(); ++v) {
      Index root = v;
      while (merged_into_[root] != root) root = merged_into_[root];
      out[v] = renumber[root];
    }
    return out;
  }

  // Live vertices renumbered in input order; live facets in input order.
  TriMesh result(const TriMesh& input) const {
    TriMesh out;
    out.patches = input.patches;
    out.amira_parameters = input.amira_parameters;
    const std::vector<Index> renumber = result_numbering();
    for (Index v = 0; v < position_.size(); ++v) {
      if (renumber[v] != no_index) out.vertices.push_back(position_[v]);
    }
    out.triangles.reserve(alive_facets_);
    for (Index f = 0; f < facet_.size(); ++f) {
      if (!facet_alive_[f]) continue;
      out.triangles.push_back({renumber[facet_[f][0]], renumber[facet_[f][1]], renumber[facet_[f][2]]});
      if (!input.triangle_patch.empty()) out.triangle_patch.push_back(input.triangle_patch[f]);
    }
    return out;
  }

 private:
  // The index in result() of each vertex of a live facet, no_index for the others.
  std::vector<Index> result_numbering() const {
    std::vector<Index> renumber(position_.size(), no_index);
    for (Index f = 0; f < facet_.size(); ++f) {
      if (!facet_alive_[f]) continue;
      for (const Index v : facet_[f]) renumber[v] = 0;
    }
    Index next = 0;
    for (Index& r : renumber) {
      if (r != no_index) r = next++;
    }
    return renumber;
  }

  // Stage 1: the facets around each vertex, as CSR.
  void build_facet_lists() {
    const std::size_t n = position_.size();
    list_start_.assign(n + 1, 0);
    for (std::size_t f = 0; f < facet_.size(); ++f) {
      for (const Index v : facet_[f]) ++list_start_[v + 1];
    }
    for (std::size_t v = 0; v < n; ++v) list_start_[v + 1] += list_start_[v];
    list_size_.assign(n, 0);
    list_capacity_.resize(n);
    for (std::size_t v = 0; v < n; ++v) list_capacity_[v] = static_cast<Index>(list_start_[v + 1] - list_start_[v]);
    lists_.resize(list_start_[n]);
    for (Index f = 0; f < facet_.size(); ++f) {
      for (const Index v : facet_[f]) lists_[list_start_[v] + list_size_[v]++] = f;
    }
    list_start_.pop_back();
    compact_size_ = lists_.size();
    facet_alive_.assign(facet_.size(), 1);
    vertex_alive_.assign(n, 1);
    stamp_.assign(n, 0);
    mark_.assign(n, 0);
  }

  // Stage 2: area-weighted facet quadrics, boundary penalty planes, and the
  // vertices that must not move (non-manifold edges, degenerate facets).
  void build_quadrics_and_locks() {
    const std::size_t n = position_.size();
    quadric_.assign(n, Quadric{});
    locked_.assign(n, 0);
    boundary_.assign(n, 0);
    for (const auto& t : facet_) {
      if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
        for (const Index v : t) locked_[v] = 1;
        continue;
      }
      const Vector3d cross = facet_normal(t);
      const double length = cross.norm();
      if (length == 0) continue;
      const Vector3d normal = cross / length;
      const Quadric q = Quadric::plane(normal, -normal.dot(position_[t[0]]), 0.5 * length);
      for (const Index v : t) quadric_[v] += q;
    }
    // Edges (u,w) from u's facets: seen twice inside, once on a boundary.
    std::vector<std::pair<Index, Index>> seen;  // (w, facet of the last sighting)
    std::vector<int> count;
    for (Index u = 0; u < n; ++u) {
      seen.clear();
      count.clear();
      for (const Index f : facet_list(u)) {
        const auto& t = facet_[f];
        for (int k = 0; k < 3; ++k) {
          if (t[k] != u) continue;
          for (const Index w : {t[(k + 1) % 3], t[(k + 2) % 3]}) {
            std::size_t i = 0;
            while (i < seen.size() && seen[i].first != w) ++i;
            if (i == seen.size()) {
              seen.emplace_back(w, f);
              count.push_back(0);
            }
            ++count[i];
          }
        }
      }
      for (std::size_t i = 0; i < seen.size(); ++i) {
        const Index w = seen[i].first;
        if (count[i] > 2) locked_[u] = locked_[w] = 1;
        if (count[i] != 1) continue;
        boundary_[u] = 1;
        if (options_.boundary_weight <= 0 || w < u) continue;
        // Garland & Heckbert §6.1: a plane through the edge, perpendicular
        // to its facet, weighted like a facet plane of the edge's length.
        const Vector3d edge = position_[w] - position_[u];
        const Vector3d across = edge.cross(facet_normal(facet_[seen[i].second]));
        if (across.squaredNorm() == 0) continue;
        const Vector3d m = across.normalized();
        const Quadric q = Quadric::plane(m, -m.dot(position_[u]), options_.boundary_weight * edge.squaredNorm());
        quadric_[u] += q;
        quadric_[w] += q;
      }
    }
  }

  Vector3d facet_normal(const std::array<Index, 3>& t) const {
    return (position_[t[1]] - position_[t[0]]).cross(position_[t[2]] - position_[t[0]]);
  }

  struct ListView {
    const Index* first;
    const Index* last;
    const Index* begin() const { return first; }
    const Index* end() const { return last; }
  };
  ListView facet_list(Index v) const {
    const Index* start = lists_.data() + list_start_[v];
    return {start, start + list_size_[v]};
  }

  // Stage 3: the heap of every live edge (u < w), each once. The candidates
  // of blocks of vertices are made at once (io/parallel.h), each block's in
  // vertex order, and appended in block order: the heap one thread would make.
  void queue_all_edges() {
    heap_.clear();
    constexpr std::size_t block = 8192;
    const std::size_t blocks = (position_.size() + block - 1) / block;
    std::vector<std::vector<Candidate>> found(blocks);
    parallel_for(blocks, options_.threads, [&](std::size_t b, std::size_t) {
      std::vector<Index> neighbours;
      const auto end = static_cast<Index>(std::min(position_.size(), (b + 1) * block));
      for (auto u = static_cast<Index>(b * block); u < end; ++u) {
        if (!vertex_alive_[u] || locked_[u]) continue;
        neighbours.clear();  // w > u, in the order u's facets give them
        for (const Index f : facet_list(u)) {
          if (!facet_alive_[f]) continue;
          for (const Index w : facet_[f]) {
            if (w > u && !locked_[w] && std::find(neighbours.begin(), neighbours.end(), w) == neighbours.end()) {
              neighbours.push_back(w);
            }
          }
        }
        for (const Index w : neighbours) {
          Vector3d p;
          found[b].push_back({static_cast<float>(placement(u, w, p)), u, w, stamp_[u] + stamp_[w]});
        }
      }
    });
    for (const std::vector<Candidate>& candidates : found) {
      for (const Candidate& c : candidates) heap_.append(c);
    }
    heap_.heapify();
  }

  // The edges from u to its neighbours, pushed as candidates (after u moved).
  void queue_edges_of(Index u) {
    if (locked_[u]) return;
    const Index epoch = next_epoch();
    for (const Index f : facet_list(u)) {
      if (!facet_alive_[f]) continue;
      for (const Index w : facet_[f]) {
        if (w == u || mark_[w] == epoch || locked_[w]) continue;
        mark_[w] = epoch;
        Vector3d p;
        heap_.push({static_cast<float>(placement(u, w, p)), u, w, stamp_[u] + stamp_[w]});
      }
    }
  }

  Index next_epoch() {
    if (++epoch_ == 0) {  // wrapped: clear the marks
      std::fill(mark_.begin(), mark_.end(), 0);
      epoch_ = 1;
    }
    return epoch_;
  }

  // The position that merges u and v, and its quadric error.
  double placement(Index u, Index v, Vector3d& p) const {
    const Quadric q = quadric_[u] + quadric_[v];
    const Vector3d& a = position_[u];
    const Vector3d& b = position_[v];
    // The minimiser is taken when it lies near the edge; far away it comes
    // from a nearly flat neighbourhood and would stretch the facets.
    if (q.minimiser(p) && (p - 0.5 * (a + b)).squaredNorm() <= 4 * (b - a).squaredNorm()) {
      return std::max(0.0, q.error(p));
    }
    const Vector3d mid = 0.5 * (a + b);
    double best = q.error(a);
    p = a;
    if (const double e = q.error(b); e < best) {
      best = e;
      p = b;
    }
    if (const double e = q.error(mid); e < best) {
      best = e;
      p = mid;
    }
    return std::max(0.0, best);
  }

  // Stage 4: one collapse of v into u, when the guards allow it; u's edges
  // are queued again when `requeue`.
  bool collapse(Index u, Index v, bool requeue) {
    // (a) The link condition. Marks: neighbours of u get `in_u`; those also
    // next to v are moved to `in_both` and counted.
    const Index in_u = next_epoch();
    Index opposite[2] = {no_index, no_index};
    int edge_facets = 0;
    for (const Index f : facet_list(u)) {
      if (!facet_alive_[f]) continue;
      const auto& t = facet_[f];
      const bool has_v = t[0] == v || t[1] == v || t[2] == v;
      for (const Index w : t) {
        if (w == u || w == v) continue;
        mark_[w] = in_u;
        if (has_v) {
          if (edge_facets < 2) opposite[edge_facets] = w;
          ++edge_facets;
        }
      }
    }
    if (edge_facets == 0 || edge_facets > 2) return false;
    // Both ends on the boundary but the edge inside: the collapse would pinch
    // the surface at one vertex (the boundary "virtual vertex" of the link).
    if (edge_facets == 2 && boundary_[u] && boundary_[v]) return false;
    const Index in_both = next_epoch();
    int common = 0;
    for (const Index f : facet_list(v)) {
      if (!facet_alive_[f]) continue;
      for (const Index w : facet_[f]) {
        if (w != u && w != v && mark_[w] == in_u) {
          mark_[w] = in_both;
          ++common;
        }
      }
    }
    if (common != edge_facets) return false;
    // The link edge between the two opposite vertices: u, v and both of them
    // bound a tetrahedron, which the collapse would flatten into two facets.
    if (edge_facets == 2 && has_facet(u, opposite[0], opposite[1]) && has_facet(v, opposite[0], opposite[1]))
      return false;

    // (b) Placement and the facet guards.
    Vector3d p;
    placement(u, v, p);
    if (!facets_stay_sound(u, v, p) || !facets_stay_sound(v, u, p)) return false;

    // (c) The collapse: facets on the edge die, v's facets move to u.
    for (const Index f : facet_list(u)) {
      if (!facet_alive_[f]) continue;
      const auto& t = facet_[f];
      if (t[0] == v || t[1] == v || t[2] == v) {
        facet_alive_[f] = 0;
        --alive_facets_;
      }
    }
    merged_.clear();
    for (const Index f : facet_list(u)) {
      if (facet_alive_[f]) merged_.push_back(f);
    }
    for (const Index f : facet_list(v)) {
      if (!facet_alive_[f]) continue;
      for (Index& w : facet_[f]) {
        if (w == v) w = u;
      }
      merged_.push_back(f);
    }
    store_list(u, merged_);
    list_size_[v] = 0;
    vertex_alive_[v] = 0;
    merged_into_[v] = u;
    boundary_[u] = boundary_[u] | boundary_[v];
    position_[u] = p;
    quadric_[u] += quadric_[v];
    ++stamp_[u];
    collapses_.emplace_back(u, v);
    if (requeue) queue_edges_of(u);
    return true;
  }

  bool has_facet(Index a, Index b, Index c) const {
    for (const Index f : facet_list(a)) {
      if (!facet_alive_[f]) continue;
      const auto& t = facet_[f];
      const bool has_b = t[0] == b || t[1] == b || t[2] == b;
      const bool has_c = t[0] == c || t[1] == c || t[2] == c;
      if (has_b && has_c) return true;
    }
    return false;
  }

  // Do the facets of `moving` that stay (those without `other`) keep their
  // orientation, within the allowed turn, and their shape when `moving` goes to p?
  bool facets_stay_sound(Index moving, Index other, const Vector3d& p) const {
    for (const Index f : facet_list(moving)) {
      if (!facet_alive_[f]) continue;
      const auto& t = facet_[f];
      if (t[0] == other || t[1] == other || t[2] == other) continue;
      Vector3d corner[3] = {position_[t[0]], position_[t[1]], position_[t[2]]};
      const Vector3d before = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
      for (int k = 0; k < 3; ++k) {
        if (t[k] == moving) corner[k] = p;
      }
      const Vector3d after = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
      // Does the facet flip, or turn too far, when its corner goes to p?
      const double turn = before.dot(after);
      if (!(turn > cos_max_turn_ * before.norm() * after.norm()) || after.squaredNorm() == 0) return false;
      const double quality = facet_quality(corner[0], corner[1], corner[2], after);
      if (quality < options_.min_facet_quality &&
          quality < facet_quality(position_[t[0]], position_[t[1]], position_[t[2]], before))
        return false;
    }
    return true;
  }

  // Writes u's new facet list in its slot, or at the end when it outgrew it;
  // the array is compacted when moved lists have doubled it.
  void store_list(Index u, const std::vector<Index>& list) {
    const auto size = static_cast<Index>(list.size());
    if (size > list_capacity_[u]) {
      if (lists_.size() + size > 2 * compact_size_ + 1024) compact_lists();
      list_start_[u] = lists_.size();
      list_capacity_[u] = size;
      lists_.resize(lists_.size() + size);
    }
    std::copy(list.begin(), list.end(), lists_.begin() + static_cast<std::ptrdiff_t>(list_start_[u]));
    list_size_[u] = size;
  }

  void compact_lists() {
    std::vector<Index> packed;
    packed.reserve(lists_.size());
    for (Index v = 0; v < position_.size(); ++v) {
      const std::size_t start = packed.size();
      for (const Index f : facet_list(v)) {
        if (facet_alive_[f]) packed.push_back(f);
      }
      list_start_[v] = start;
      list_size_[v] = list_capacity_[v] = static_cast<Index>(packed.size() - start);
    }
    lists_ = std::move(packed);
    compact_size_ = lists_.size();
  }

  const DecimateOptions& options_;
  double cos_max_turn_ = 0;
  std::vector<Vector3d> position_;
  std::vector<std::array<Index, 3>> facet_;
  std::vector<std::uint8_t> facet_alive_;
  std::size_t alive_facets_ = 0;
  std::vector<Quadric> quadric_;
  std::vector<std::uint8_t> vertex_alive_, locked_, boundary_;
  std::vector<Index> stamp_;
  std::vector<Index> mark_;
  Index epoch_ = 0;
  std::vector<std::size_t> list_start_;
  std::vector<Index> list_size_, list_capacity_;
  std::vector<Index> lists_;
  std::size_t compact_size_ = 0;
  std::vector<Index> merged_;
  std::vector<Index> merged_into_;  // the vertex each collapsed one went into (itself while alive)
  std::vector<std::pair<Index, Index>> collapses_;
  CandidateHeap heap_;
};

}  // namespace

DecimateResult decimate(const TriMesh& mesh, const DecimateOptions& options) {
  DecimateResult result;
  result.input_facets = mesh.triangles.size();
  result.target_facets = options.target_facets;
  if (options.target_facets >= mesh.triangles.size()) {
    result.mesh = mesh;
    return result;
  }
  if (mesh.vertices.size() >= no_index || mesh.triangles.size() >= no_index)
    throw InputError("decimate: " + std::to_string(mesh.triangles.size()) + " facets and " +
                     std::to_string(mesh.vertices.size()) + " vertices; at most 2^32 - 2 of each are supported");
  check_tri_mesh(mesh, "decimate");
  // The final check and repair: when the result has facets that cross
  // (self_intersecting_pairs, mesh_checks.h), the input vertices merged into
  // their corners, and their neighbours, are frozen and the decimation is
  // made again from the input, replaying the last one's collapses away from
  // the frozen vertices; a few rounds at most, each freezing more.
  constexpr int max_repairs = 4;
  std::vector<std::uint8_t> frozen;
  std::vector<std::pair<Index, Index>> collapses;  // the last round's
  for (int repair = 0;; ++repair) {
    Decimation decimation(mesh, options, frozen);
    if (repair == 0) {
      decimation.run();
    } else {
      decimation.replay(collapses);
    }
    collapses = decimation.collapses();
    result.target_reached = decimation.alive_facets() <= options.target_facets;
    result.mesh = decimation.result(mesh);
    MeshCheckOptions all;
    all.max_self_intersections = 0;
    all.threads = options.threads;
    const std::vector<FacetPair> crossing = self_intersecting_pairs(result.mesh, all);
    if (crossing.empty() || repair == max_repairs) break;
    std::vector<std::uint8_t> bad_vertex(result.mesh.vertices.size(), 0);
    for (const auto& [i, j] : crossing) {
      for (const Index v : result.mesh.triangles[i]) bad_vertex[v] = 1;
      for (const Index v : result.mesh.triangles[j]) bad_vertex[v] = 1;
    }
    const std::vector<Index> merged = decimation.result_vertex_of_input();
    frozen.resize(mesh.vertices.size(), 0);
    for (const auto& t : mesh.triangles) {
      const bool touches = std::any_of(t.begin(), t.end(), [&](Index v) {
        return merged[v] != no_index && bad_vertex[merged[v]];
      });
      if (touches) {
        for (const Index v : t) frozen[v] = 1;
      }
    }
  }
  return result;
}

}  // namespace vakhum
