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
#include "vakhum/io/parallel.h"

namespace vakhum {
namespace {

constexpr std::uint32_t leaf_size = 4;

// The nodes of the subtrees over n and n + 1 triangles: the median split
// makes a subtree's shape a function of its size alone, so each subtree's
// place in nodes_ is known before it is built, and subtrees can be built at
// once. The halves of n and of n + 1 are both among k and k + 1, k = n / 2:
// one step down serves both, O(log n) steps in all.
std::pair<std::uint32_t, std::uint32_t> subtree_nodes_pair(std::uint32_t n) {
  const auto nodes = [](std::uint32_t size, std::pair<std::uint32_t, std::uint32_t> halves, std::uint32_t k) {
    if (size <= leaf_size) return 1u;
    const auto of = [&](std::uint32_t half) { return half == k ? halves.first : halves.second; };  // half is k or k + 1
    return 1u + of(size / 2) + of(size - size / 2);
  };
  if (n + 1 <= leaf_size) return {1u, 1u};
  const std::uint32_t k = n / 2;
  const auto halves = subtree_nodes_pair(k);
  return {nodes(n, halves, k), nodes(n + 1, halves, k)};
}

std::uint32_t subtree_nodes(std::uint32_t n) { return subtree_nodes_pair(n).first; }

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
  const auto count = static_cast<std::uint32_t>(order.size());
  nodes_.resize(subtree_nodes(count));
  // The top levels here, the subtrees below them (about 4 a thread) on
  // all threads (io/parallel.h) when the tree is big enough to gain.
  std::vector<Subtree> below;
  const std::size_t threads = count >= 16384 ? default_thread_count() : 1;
  int depth = 0;
  while (threads > 1 && (std::size_t{1} << depth) < 4 * threads && depth < 8) ++depth;
  build(order, boxes, centroids, {0, count, 0}, depth, &below);
  parallel_for(below.size(), threads, [&](std::size_t k, std::size_t) {
    build(order, boxes, centroids, below[k], 0, nullptr);
  });

  triangle_ids_ = std::move(order);
  corners_.resize(triangle_ids_.size());
  slot_boxes_.resize(triangle_ids_.size());
  for (std::size_t slot = 0; slot < triangle_ids_.size(); ++slot) {
    const auto& [a, b, c] = triangles[triangle_ids_[slot]];
    corners_[slot] = {vertices[a], vertices[b], vertices[c]};
    slot_boxes_[slot] = boxes[triangle_ids_[slot]];
  }
}

void AabbTree::build(std::vector<std::uint32_t>& order, const std::vector<Eigen::AlignedBox3d>& boxes,
                     const std::vector<Eigen::Vector3d>& centroids, const Subtree& subtree, int depth,
                     std::vector<Subtree>* below) {
  const auto [begin, end, index] = subtree;
  if (below != nullptr && depth == 0) {
    below->push_back(subtree);
    return;
  }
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
    return;
  }
  // Median split on the longest axis; if all centroids coincide the split
  // by position is arbitrary, and halving the range still bounds the depth.
  Eigen::Index axis = 0;
  centroid_box.sizes().maxCoeff(&axis);
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                   [&](std::uint32_t i, std::uint32_t j) { return centroids[i][axis] < centroids[j][axis]; });
  const std::uint32_t right = index + 1 + subtree_nodes(middle - begin);  // after the left subtree
  nodes_[index].first = right;
  nodes_[index].count = 0;
  build(order, boxes, centroids, {begin, middle, index + 1}, depth - 1, below);
  build(order, boxes, centroids, {middle, end, right}, depth - 1, below);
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

std::vector<std::pair<std::uint32_t, std::uint32_t>> AabbTree::overlapping_pairs(
    const std::function<bool(std::uint32_t, std::uint32_t)>& keep, std::size_t max_pairs, std::size_t threads) const {
  using Pair = std::pair<std::uint32_t, std::uint32_t>;
  if (nodes_.empty()) return {};
  // The search cut into parts, as pairs_within and pairs_between would
  // recurse: (a, a) the pairs within node a, (a, b) those between nodes a
  // and b. Cut breadth first into at least 64 parts (fewer for a small
  // tree), whatever the thread count, so that the order is the same.
  constexpr std::size_t wanted_parts = 64;
  std::vector<Pair> pending{{0u, 0u}}, parts;
  for (std::size_t next = 0; next < pending.size(); ++next) {
    const auto [a, b] = pending[next];
    const Node& node_a = nodes_[a];
    const Node& node_b = nodes_[b];
    const bool room = parts.size() + (pending.size() - next) < wanted_parts;  // parts, if the cutting stopped here
    if (a == b) {
      if (node_a.count > 0 || !room) {
        parts.emplace_back(a, a);
      } else {
        pending.insert(pending.end(), {{a + 1, a + 1}, {node_a.first, node_a.first}, {a + 1, node_a.first}});
      }
      continue;
    }
    if (!node_a.box.intersects(node_b.box)) continue;
    if ((node_a.count > 0 && node_b.count > 0) || !room) {
      parts.emplace_back(a, b);
      continue;
    }
    const bool split_a =  // as pairs_between splits
        node_b.count > 0 || (node_a.count == 0 && node_a.box.diagonal().squaredNorm() >= node_b.box.diagonal().squaredNorm());
    if (split_a) {
      pending.insert(pending.end(), {{a + 1, b}, {node_a.first, b}});
    } else {
      pending.insert(pending.end(), {{a, b + 1}, {a, node_b.first}});
    }
  }
  std::vector<std::vector<Pair>> found(parts.size());
  parallel_for(parts.size(), threads, [&](std::size_t k, std::size_t) {
    std::vector<Pair>& pairs = found[k];
    const auto visit = [&](std::uint32_t i, std::uint32_t j) {
      if (keep(i, j)) pairs.emplace_back(i, j);
      return max_pairs == 0 || pairs.size() < max_pairs;
    };
    const auto [a, b] = parts[k];
    if (a == b) {
      pairs_within(a, visit);
    } else {
      pairs_between(a, b, visit);
    }
  });
  std::vector<Pair> pairs;
  for (const std::vector<Pair>& part : found) {
    const std::size_t room = max_pairs == 0 ? part.size() : std::min(part.size(), max_pairs - pairs.size());
    pairs.insert(pairs.end(), part.begin(), part.begin() + static_cast<std::ptrdiff_t>(room));
    if (max_pairs != 0 && pairs.size() == max_pairs) break;
  }
  return pairs;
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
