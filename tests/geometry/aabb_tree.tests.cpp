#include "vakhum/geometry/aabb_tree.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "vakhum/geometry/point_triangle_distance.h"

namespace vakhum {
namespace {

// A soup of random small triangles in a 10 mm box (overlapping, many
// sharing no vertex), plus one large triangle across it.
struct Soup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

Soup random_soup(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> position(0.0, 10.0);
  std::uniform_real_distribution<double> offset(-0.7, 0.7);
  Soup soup;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d centre(position(random), position(random), position(random));
    const auto first = static_cast<std::uint32_t>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(centre + Eigen::Vector3d(offset(random), offset(random), offset(random)));
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  const auto first = static_cast<std::uint32_t>(soup.vertices.size());
  soup.vertices.insert(soup.vertices.end(), {{0, 0, 0}, {10, 0, 10}, {0, 10, 5}});
  soup.triangles.push_back({first, first + 1, first + 2});
  return soup;
}

Eigen::AlignedBox3d box_of(const Soup& soup, std::uint32_t t) {
  Eigen::AlignedBox3d box;
  for (const std::uint32_t v : soup.triangles[t]) box.extend(soup.vertices[v]);
  return box;
}

TEST(AabbTree, closest_point_agrees_with_brute_force_on_random_queries) {
  const Soup soup = random_soup(2000, 7);
  const AabbTree tree(soup.vertices, soup.triangles);
  EXPECT_EQ(tree.triangle_count(), soup.triangles.size());
  std::mt19937 random(99);
  std::uniform_real_distribution<double> position(-5.0, 15.0);
  for (int query = 0; query < 500; ++query) {
    const Eigen::Vector3d p(position(random), position(random), position(random));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [a, b, c] : soup.triangles) {
      best = std::min(best, squared_distance_to_triangle(p, soup.vertices[a], soup.vertices[b], soup.vertices[c]));
    }
    const AabbTree::Closest found = tree.closest_point(p);
    ASSERT_NE(found.triangle, AabbTree::no_triangle);
    ASSERT_DOUBLE_EQ(found.squared_distance, best) << "query " << query;
    const auto& [a, b, c] = soup.triangles[found.triangle];
    EXPECT_DOUBLE_EQ(squared_distance_to_triangle(p, soup.vertices[a], soup.vertices[b], soup.vertices[c]), best);
    EXPECT_DOUBLE_EQ((found.point - p).squaredNorm(), best);
  }
}

TEST(AabbTree, closest_point_agrees_with_brute_force_for_queries_a_metre_away) {
  // Far queries see every box at nearly the same distance: the case where
  // pruning is weakest.
  const Soup soup = random_soup(2000, 11);
  const AabbTree tree(soup.vertices, soup.triangles);
  std::mt19937 random(5);
  std::normal_distribution<double> direction(0.0, 1.0);
  for (int query = 0; query < 300; ++query) {
    const Eigen::Vector3d p =
        Eigen::Vector3d(5, 5, 5) + 1200.0 * Eigen::Vector3d(direction(random), direction(random), direction(random)).normalized();
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [a, b, c] : soup.triangles) {
      best = std::min(best, squared_distance_to_triangle(p, soup.vertices[a], soup.vertices[b], soup.vertices[c]));
    }
    ASSERT_DOUBLE_EQ(tree.closest_point(p).squared_distance, best) << "query " << query;
  }
}

TEST(AabbTree, closest_point_within_a_bound_finds_nothing_farther) {
  const Soup soup = random_soup(100, 3);
  const AabbTree tree(soup.vertices, soup.triangles);
  const Eigen::Vector3d far(100, 100, 100);
  const AabbTree::Closest unbounded = tree.closest_point(far);
  EXPECT_EQ(tree.closest_point(far, 0.5 * unbounded.squared_distance).triangle, AabbTree::no_triangle);
  EXPECT_EQ(tree.closest_point(far, 2.0 * unbounded.squared_distance).triangle, unbounded.triangle);
}

TEST(AabbTree, overlapping_pairs_are_exactly_the_pairs_whose_boxes_overlap) {
  const Soup soup = random_soup(800, 11);
  const AabbTree tree(soup.vertices, soup.triangles);
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t i = 0; i < soup.triangles.size(); ++i) {
    for (std::uint32_t j = i + 1; j < soup.triangles.size(); ++j) {
      if (box_of(soup, i).intersects(box_of(soup, j))) expected.emplace(i, j);
    }
  }
  const auto all = [](std::uint32_t, std::uint32_t) { return true; };
  const auto pairs = tree.overlapping_pairs(all, 0, 1);
  for (const auto& [i, j] : pairs) EXPECT_LT(i, j);
  EXPECT_EQ(std::set(pairs.begin(), pairs.end()), expected);
  EXPECT_EQ(pairs.size(), expected.size());  // each pair once
  // The same pairs in the same order on 2 and 3 threads.
  EXPECT_EQ(tree.overlapping_pairs(all, 0, 2), pairs);
  EXPECT_EQ(tree.overlapping_pairs(all, 0, 3), pairs);
}

TEST(AabbTree, overlapping_pairs_are_those_kept_and_at_most_max_pairs) {
  const Soup soup = random_soup(800, 11);
  const AabbTree tree(soup.vertices, soup.triangles);
  const auto odd = [](std::uint32_t i, std::uint32_t j) { return (i + j) % 2 == 1; };
  const auto pairs = tree.overlapping_pairs(odd, 0, 2);
  ASSERT_GT(pairs.size(), 5u);
  for (const auto& [i, j] : pairs) EXPECT_EQ((i + j) % 2, 1u);
  const auto first = tree.overlapping_pairs(odd, 5, 2);
  EXPECT_EQ(first, std::vector(pairs.begin(), pairs.begin() + 5));
}

TEST(AabbTree, triangles_overlapping_a_box_are_found_as_by_brute_force) {
  const Soup soup = random_soup(1000, 5);
  const AabbTree tree(soup.vertices, soup.triangles);
  const Eigen::AlignedBox3d query(Eigen::Vector3d(2, 3, 4), Eigen::Vector3d(5, 4.5, 8));
  std::set<std::uint32_t> expected;
  for (std::uint32_t t = 0; t < soup.triangles.size(); ++t) {
    if (box_of(soup, t).intersects(query)) expected.insert(t);
  }
  std::set<std::uint32_t> found;
  tree.for_each_overlapping(query, [&](std::uint32_t t) {
    found.insert(t);
    return true;
  });
  EXPECT_EQ(found, expected);
  EXPECT_FALSE(expected.empty());
}

TEST(AabbTree, an_empty_tree_answers_no_triangle_and_no_pairs) {
  const AabbTree tree({}, {});
  EXPECT_EQ(tree.triangle_count(), 0u);
  EXPECT_TRUE(tree.bounds().isEmpty());
  EXPECT_EQ(tree.closest_point(Eigen::Vector3d::Zero()).triangle, AabbTree::no_triangle);
  bool visited = false;
  EXPECT_TRUE(tree.overlapping_pairs([&](std::uint32_t, std::uint32_t) { return visited = true; }).empty());
  EXPECT_FALSE(visited);
}

TEST(AabbTree, many_triangles_with_the_same_centroid_still_build_and_answer) {
  Soup soup;
  soup.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles.assign(1000, {0, 1, 2});
  const AabbTree tree(soup.vertices, soup.triangles);
  EXPECT_DOUBLE_EQ(tree.closest_point(Eigen::Vector3d(0.2, 0.2, 3)).squared_distance, 9.0);
  EXPECT_EQ(tree.overlapping_pairs([](std::uint32_t, std::uint32_t) { return true; }).size(), 1000u * 999u / 2u);
}

}  // namespace
}  // namespace vakhum
