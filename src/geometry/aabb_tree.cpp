// AabbTree: Ericson, "Real-Time Collision Detection" (2005), ch. 6.
// Build top down (§6.2): each node's triangles are split at the median of
// their centroids along the longest axis of the centroids' box, down to
// leaves of at most leaf_size triangles. Closest point (§6.5.1 idea, as a
// best-first stack): children are entered nearest box first and skipped
// when their box is farther than the best triangle so far; in a leaf, a
// triangle whose own box is farther is skipped without the exact test. Overlapping
// pairs (§6.3.2): simultaneous descent of two subtrees, splitting the
// larger one, pruned where their boxes are disjoint.
#include "vakhum/geometry/aabb_tree.h"

#include <algorithm>
#include <numeric>

#include "vakhum/geometry/point_triangle_distance.h"

namespace vakhum {
namespace {

constexpr std::uint32_t leaf_size = 4;

}  // namespace

AabbTree::AabbTree(const std::vector<Eigen::Vector3d>& vertices,
                   const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  if (triangles.empty()) return;
  std::vector<Eigen::AlignedBox3d> boxes(triangles.size());
  std::vector<Eigen::Vector3d> centroids(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto& [a, b, c] = triangles[i];
    boxes[i] = Eigen::AlignedBox3d(vertices[a]);
    boxes[i].extend(vertices[b]).extend(vertices[c]);
    centroids[i] = (vertices[a] + vertices[b] + vertices[c]) / 3.0;
  }
  std::vector<std::uint32_t> order(triangles.size());
  std::iota(order.begin(), order.end(), 0u);
  nodes_.reserve(2 * triangles.size() / leaf_size + 1);
  build(order, boxes, centroids, 0, static_cast<std::uint32_t>(order.size()));

  triangle_ids_ = std::move(order);
  corners_.resize(triangle_ids_.size());
  slot_boxes_.resize(triangle_ids_.size());
  for (std::size_t slot = 0; slot < triangle_ids_.size(); ++slot) {
    const auto& [a, b, c] = triangles[triangle_ids_[slot]];
    corners_[slot] = {vertices[a], vertices[b], vertices[c]};
    slot_boxes_[slot] = boxes[triangle_ids_[slot]];
  }
}

std::uint32_t AabbTree::build(std::vector<std::uint32_t>& order, std::vector<Eigen::AlignedBox3d>& boxes,
                              std::vector<Eigen::Vector3d>& centroids, std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d centroid_box;
  for (std::uint32_t i = begin; i < end; ++i) {
    box.extend(boxes[order[i]]);
    centroid_box.extend(centroids[order[i]]);
  }
  nodes_[index].box = box;
  if (end - begin <= leaf_size) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  // Median split on the longest axis; if all centroids coincide the split
  // by position is arbitrary, and halving the range still bounds the depth.
  Eigen::Index axis = 0;
  centroid_box.sizes().maxCoeff(&axis);
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                   [&](std::uint32_t i, std::uint32_t j) { return centroids[i][axis] < centroids[j][axis]; });
  build(order, boxes, centroids, begin, middle);
  const std::uint32_t right = build(order, boxes, centroids, middle, end);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

Eigen::AlignedBox3d AabbTree::bounds() const { return nodes_.empty() ? Eigen::AlignedBox3d() : nodes_[0].box; }

AabbTree::Closest AabbTree::closest_point(const Eigen::Vector3d& query, double max_squared_distance) const {
  Closest best;
  best.squared_distance = max_squared_distance;
  if (nodes_.empty()) return best;
  struct Pending {
    std::uint32_t node;
    double squared_distance;  // from the query to the node's box
  };
  // Depth is about log2(F / leaf_size); 128 entries cover any tree we
  // build (a median split halves the range at each level).
  std::array<Pending, 128> stack;
  std::size_t size = 0;
  stack[size++] = {0, nodes_[0].box.squaredExteriorDistance(query)};
  while (size > 0) {
    const Pending top = stack[--size];
    if (top.squared_distance >= best.squared_distance) continue;
    const Node& node = nodes_[top.node];
    if (node.count > 0) {
      for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
        // The triangle's own box first: a far query sees many leaves at
        // nearly the best distance, and most of their triangles are pruned here.
        if (slot_boxes_[slot].squaredExteriorDistance(query) >= best.squared_distance) continue;
        const auto& [a, b, c] = corners_[slot];
        const Eigen::Vector3d point = closest_point_on_triangle(query, a, b, c);
        const double d2 = (point - query).squaredNorm();
        if (d2 < best.squared_distance) best = {point, d2, triangle_ids_[slot]};
      }
      continue;
    }
    const std::uint32_t left = top.node + 1;
    const std::uint32_t right = node.first;
    const double d_left = nodes_[left].box.squaredExteriorDistance(query);
    const double d_right = nodes_[right].box.squaredExteriorDistance(query);
    // Push the farther child first so that the nearer one is popped first.
    const bool left_first = d_left <= d_right;
    const Pending near{left_first ? left : right, left_first ? d_left : d_right};
    const Pending far{left_first ? right : left, left_first ? d_right : d_left};
    if (far.squared_distance < best.squared_distance) stack[size++] = far;
    if (near.squared_distance < best.squared_distance) stack[size++] = near;
  }
  return best;
}

void AabbTree::for_each_overlapping_pair(const std::function<bool(std::uint32_t, std::uint32_t)>& visit) const {
  if (!nodes_.empty()) pairs_within(0, visit);
}

bool AabbTree::pairs_within(std::uint32_t index,
                            const std::function<bool(std::uint32_t, std::uint32_t)>& visit) const {
  const Node& node = nodes_[index];
  if (node.count > 0) {
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      for (std::uint32_t j = i + 1; j < node.first + node.count; ++j) {
        if (!slot_boxes_[i].intersects(slot_boxes_[j])) continue;
        if (!visit(std::min(triangle_ids_[i], triangle_ids_[j]), std::max(triangle_ids_[i], triangle_ids_[j]))) {
          return false;
        }
      }
    }
    return true;
  }
  return pairs_within(index + 1, visit) && pairs_within(node.first, visit) &&
         pairs_between(index + 1, node.first, visit);
}

bool AabbTree::pairs_between(std::uint32_t a, std::uint32_t b,
                             const std::function<bool(std::uint32_t, std::uint32_t)>& visit) const {
  const Node& node_a = nodes_[a];
  const Node& node_b = nodes_[b];
  if (!node_a.box.intersects(node_b.box)) return true;
  if (node_a.count > 0 && node_b.count > 0) {
    for (std::uint32_t i = node_a.first; i < node_a.first + node_a.count; ++i) {
      for (std::uint32_t j = node_b.first; j < node_b.first + node_b.count; ++j) {
        if (!slot_boxes_[i].intersects(slot_boxes_[j])) continue;
        if (!visit(std::min(triangle_ids_[i], triangle_ids_[j]), std::max(triangle_ids_[i], triangle_ids_[j]))) {
          return false;
        }
      }
    }
    return true;
  }
  // Split the inner node with the larger box (or the only inner node).
  const bool split_a =
      node_b.count > 0 || (node_a.count == 0 && node_a.box.diagonal().squaredNorm() >= node_b.box.diagonal().squaredNorm());
  if (split_a) return pairs_between(a + 1, b, visit) && pairs_between(node_a.first, b, visit);
  return pairs_between(a, b + 1, visit) && pairs_between(a, node_b.first, visit);
}

void AabbTree::for_each_overlapping(const Eigen::AlignedBox3d& box,
                                    const std::function<bool(std::uint32_t)>& visit) const {
  if (nodes_.empty()) return;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const std::uint32_t index = stack.back();
    stack.pop_back();
    const Node& node = nodes_[index];
    if (!node.box.intersects(box)) continue;
    if (node.count > 0) {
      for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
        if (slot_boxes_[slot].intersects(box) && !visit(triangle_ids_[slot])) return;
      }
      continue;
    }
    stack.push_back(node.first);
    stack.push_back(index + 1);
  }
}

}  // namespace vakhum
