#pragma once
// AabbTree: a bounding volume hierarchy of axis-aligned boxes over the
// triangles of a mesh (Ericson, "Real-Time Collision Detection" (2005),
// ch. 6: top-down build, §6.2.1 median split on the longest axis of the
// centroids; §6.5.1 closest point by best-first descent with pruning;
// §6.3 tree-versus-tree descent for overlapping pairs).
//
// The tree copies the corners of each triangle, so it does not refer to
// the arrays it was built from. Queries are const and safe to run from
// several threads at once.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace vakhum {

class AabbTree {
 public:
  static constexpr std::uint32_t no_triangle = std::numeric_limits<std::uint32_t>::max();

  struct Closest {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< closest point on the surface
    double squared_distance = std::numeric_limits<double>::infinity();
    std::uint32_t triangle = no_triangle;  ///< index into the triangles the tree was built from
  };

  AabbTree() = default;
  /// @param[in] vertices   #V positions
  /// @param[in] triangles  #F corner indices into vertices, each < #V (not checked)
  AabbTree(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<std::uint32_t, 3>>& triangles);

  std::size_t triangle_count() const { return triangle_ids_.size(); }
  /// The box of all triangles; empty for an empty tree.
  Eigen::AlignedBox3d bounds() const;

  /// The exact closest point of all triangles to `query`. Only triangles
  /// closer than sqrt(max_squared_distance) are looked at; if none is, the
  /// answer has triangle == no_triangle. An empty tree answers no_triangle.
  Closest closest_point(const Eigen::Vector3d& query,
                        double max_squared_distance = std::numeric_limits<double>::infinity()) const;

  /// The pairs (i, j), i < j, of distinct triangles whose boxes overlap
  /// (touching counts) and for which keep(i, j) is true, at most max_pairs
  /// of them (0: all). The search is cut into subtrees and pairs of
  /// subtrees, searched on `threads` threads (0: default_thread_count(),
  /// io/parallel.h), so `keep` must be safe to call from several threads;
  /// the pairs come in an order that does not depend on the thread count.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping_pairs(
      const std::function<bool(std::uint32_t, std::uint32_t)>& keep, std::size_t max_pairs = 0,
      std::size_t threads = 0) const;

  /// Calls visit(i) for each triangle whose box overlaps `box` (touching
  /// counts); stops when visit returns false.
  void for_each_overlapping(const Eigen::AlignedBox3d& box, const std::function<bool(std::uint32_t)>& visit) const;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    std::uint32_t first = 0;  ///< leaf: first slot in triangle_ids_; inner: index of the right child
    std::uint32_t count = 0;  ///< leaf: number of triangles; inner: 0 (the left child is the next node)
  };
  struct Subtree {
    std::uint32_t begin, end;  ///< its triangles: order[begin, end)
    std::uint32_t index;       ///< its root in nodes_
  };
  /// Builds `subtree`; `depth` levels down, the subtrees go to `below`
  /// unbuilt, when it is not null.
  void build(std::vector<std::uint32_t>& order, const std::vector<Eigen::AlignedBox3d>& boxes,
             const std::vector<Eigen::Vector3d>& centroids, const Subtree& subtree, int depth,
             std::vector<Subtree>* below);
  bool pairs_within(std::uint32_t node, const std::function<bool(std::uint32_t, std::uint32_t)>& visit) const;
  bool pairs_between(std::uint32_t a, std::uint32_t b,
                     const std::function<bool(std::uint32_t, std::uint32_t)>& visit) const;

  std::vector<Node> nodes_;                             ///< depth first; nodes_[0] is the root
  std::vector<std::uint32_t> triangle_ids_;             ///< leaf slots -> input triangle index
  std::vector<std::array<Eigen::Vector3d, 3>> corners_;  ///< corners of each leaf slot
  std::vector<Eigen::AlignedBox3d> slot_boxes_;          ///< box of each leaf slot
};

}  // namespace vakhum
