// BONEMAT's gap binning against cases grouped by hand.
#include "vakhum/fe/material_binning.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../test_support/scratch.h"

namespace vakhum {
namespace {

// Sorted: 10 (e0), 9.5 (e1), 8.9 (e2), 8 (e3), 7.6 (e4), 3 (e5). With gap 1:
// 10 leads {10, 9.5} (8.9 is 1.1 below); 8.9 leads {8.9, 8} (7.6 is 1.3
// below); then {7.6} and {3}.
const std::vector<double> moduli = {9.5, 10, 8, 8.9, 3, 7.6};
const std::vector<double> densities = {2, 1, 4, 3, 6, 5};

TEST(MaterialBinning, the_leader_starts_a_group_and_members_join_within_the_gap) {
  const MaterialBinning b = bin_materials(moduli, densities, 1.0, GroupDensity::mean);
  ASSERT_EQ(b.groups.size(), 4u);
  EXPECT_EQ(b.groups[0].modulus, 10);
  EXPECT_EQ(b.groups[0].elements, 2u);
  EXPECT_DOUBLE_EQ(b.groups[0].density, 1.5);  // mean of 1 and 2
  EXPECT_EQ(b.groups[1].modulus, 8.9);
  EXPECT_DOUBLE_EQ(b.groups[1].density, 3.5);
  EXPECT_EQ(b.groups[2].modulus, 7.6);
  EXPECT_EQ(b.groups[3].modulus, 3);
  EXPECT_EQ(b.group_of, (std::vector<std::size_t>{0, 0, 1, 1, 3, 2}));
  EXPECT_EQ(b.gap, 1.0);
}

TEST(MaterialBinning, max_grouping_gives_the_leaders_density) {
  const MaterialBinning b = bin_materials(moduli, densities, 1.0, GroupDensity::max);
  EXPECT_EQ(b.groups[0].density, 1);  // the density of E = 10, not the largest density
  EXPECT_EQ(b.groups[1].density, 3);
}

TEST(MaterialBinning, a_member_exactly_one_gap_below_joins) {
  const MaterialBinning b = bin_materials({5, 4, 3}, {1, 1, 1}, 1.0, GroupDensity::mean);
  ASSERT_EQ(b.groups.size(), 2u);  // {5, 4}, {3}
  EXPECT_EQ(b.groups[0].elements, 2u);
}

TEST(MaterialBinning, gap_zero_gives_one_material_per_distinct_modulus) {
  const MaterialBinning b = bin_materials({3, 2, 3}, {1, 2, 3}, 0.0, GroupDensity::mean);
  ASSERT_EQ(b.groups.size(), 2u);
  EXPECT_EQ(b.groups[0].elements, 2u);
  EXPECT_DOUBLE_EQ(b.groups[0].density, 2);  // mean of 1 and 3
  EXPECT_EQ(b.group_of, (std::vector<std::size_t>{0, 1, 0}));
}

TEST(MaterialBinning, max_materials_widens_the_gap_to_the_smallest_that_is_enough) {
  // Two groups need 7.6 in the first (gap >= 10 - 7.6 = 2.4): then {10 .. 7.6}, {3}.
  const MaterialBinning b = bin_materials(moduli, densities, 1.0, GroupDensity::mean, 2);
  ASSERT_EQ(b.groups.size(), 2u);
  EXPECT_NEAR(b.gap, 2.4, 1e-8);
  EXPECT_GE(b.gap, 2.4);
  EXPECT_EQ(b.groups[0].modulus, 10);
  EXPECT_EQ(b.groups[0].elements, 5u);
  EXPECT_DOUBLE_EQ(b.groups[0].density, 3);  // (1 + 2 + 3 + 4 + 5) / 5
  EXPECT_EQ(b.groups[1].modulus, 3);
  // A limit already met keeps the gap.
  EXPECT_EQ(bin_materials(moduli, densities, 1.0, GroupDensity::mean, 4).gap, 1.0);
}

TEST(MaterialBinning, the_frequency_file_has_bonemats_layout_one_material_a_row) {
  const ScratchDirectory scratch;
  const MaterialBinning b = bin_materials(moduli, densities, 1.0, GroupDensity::mean);
  write_material_frequency(b.groups, scratch / "frequency.txt");
  std::ifstream in(scratch / "frequency.txt");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "rho \t\t E \t\t NUMBER OF ELEMENTS\n\n"
            "1.500000 \t 10.000000 \t 2\n"
            "3.500000 \t 8.900000 \t 2\n"
            "5.000000 \t 7.600000 \t 1\n"
            "6.000000 \t 3.000000 \t 1\n");
}

}  // namespace
}  // namespace vakhum
