#pragma once
// What the FE format tests share: the comparison of a mesh read back with
// the one written (the scratch folder: test_support/scratch.h).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum::test {

/// Expects `read` to hold the nodes, elements and materials of `written`:
/// the same ids, types and connectivity, coordinates within `tolerance`
/// relative to max(1, |x|) (0: bit-exact).
inline void expect_same_mesh(const FeMesh& written, const FeMesh& read, double tolerance, bool compare_property = true,
                             bool compare_materials = true) {
  ASSERT_EQ(read.node_ids, written.node_ids);
  ASSERT_EQ(read.nodes.size(), written.nodes.size());
  for (std::size_t n = 0; n < written.nodes.size(); ++n) {
    for (int k = 0; k < 3; ++k) {
      const double a = written.nodes[n][k], b = read.nodes[n][k];
      if (tolerance == 0) {
        ASSERT_EQ(a, b) << "node " << written.node_ids[n] << " coordinate " << k;
      } else {
        ASSERT_NEAR(a, b, tolerance * std::max(1.0, std::abs(a))) << "node " << written.node_ids[n] << " coordinate " << k;
      }
    }
  }
  ASSERT_EQ(read.elements.size(), written.elements.size());
  for (std::size_t e = 0; e < written.elements.size(); ++e) {
    const FeElement& a = written.elements[e];
    const FeElement& b = read.elements[e];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.type, a.type) << "element " << a.id << ": " << element_type_name(a.type) << " read as " << element_type_name(b.type);
    EXPECT_EQ(b.nodes, a.nodes) << "element " << a.id;
    if (compare_materials) {
      EXPECT_EQ(b.material, a.material) << "element " << a.id;
    }
    if (compare_property) {
      EXPECT_EQ(b.property, a.property) << "element " << a.id;
    }
  }
  if (!compare_materials) return;
  ASSERT_EQ(read.materials.size(), written.materials.size());
  for (std::size_t m = 0; m < written.materials.size(); ++m) {
    EXPECT_EQ(read.materials[m].id, written.materials[m].id);
    EXPECT_NEAR(read.materials[m].youngs_modulus, written.materials[m].youngs_modulus,
                std::max(tolerance, 1e-15) * std::abs(written.materials[m].youngs_modulus));
    EXPECT_NEAR(read.materials[m].poisson_ratio, written.materials[m].poisson_ratio, std::max(tolerance, 1e-15));
    EXPECT_EQ(read.materials[m].density.has_value(), written.materials[m].density.has_value());
    if (written.materials[m].density && read.materials[m].density) {
      EXPECT_NEAR(*read.materials[m].density, *written.materials[m].density, std::max(tolerance, 1e-15) * std::abs(*written.materials[m].density));
    }
  }
}

}  // namespace vakhum::test
