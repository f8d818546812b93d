// The density and elasticity relations: values worked by hand.
#include "vakhum/fe/bone_density.h"

#include <gtest/gtest.h>

#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

TEST(BoneDensity, the_defaults_are_pegg_and_gills_vakhum_pelvis_relations) {
  const BoneDensityRelations defaults;
  // rho = -0.021075 + 0.000786 * 1000 = 0.764925; E = 2017.3 * 0.764925^2.46 (computed in Python).
  EXPECT_NEAR(density_from_hu(defaults, 1000), 0.764925, 1e-12);
  EXPECT_NEAR(modulus_from_hu(defaults, 1000), 1043.452952511637, 1e-9);
}

TEST(BoneDensity, a_non_positive_density_or_modulus_becomes_1e_6_as_in_bonemat) {
  BoneDensityRelations r;
  r.calibration = {0, 0.001};
  r.elasticity.relations[0] = {-5, 1000, 1};
  EXPECT_EQ(density_from_hu(r, -1000), 1e-6);
  EXPECT_EQ(density_from_hu(r, 0), 1e-6);  // <= 0, not only < 0
  EXPECT_EQ(modulus_from_density(r, 0.004), 1e-6);  // -5 + 4 = -1 MPa
  EXPECT_EQ(modulus_from_density(r, 0.005), 1e-6);  // exactly 0
  EXPECT_NEAR(modulus_from_density(r, 0.010), 5.0, 1e-12);
  // A small positive E is kept: air in the defaults, 2017.3 * (1e-6)^2.46.
  EXPECT_NEAR(modulus_from_hu(BoneDensityRelations{}, -1000), 3.5056656118361167e-12, 1e-25);
}

TEST(BoneDensity, three_elasticity_intervals_put_a_threshold_in_the_middle_interval) {
  BoneDensityRelations r;
  r.elasticity = {3, {PowerRelation{100, 0, 1}, PowerRelation{0, 1000, 2}, PowerRelation{300, 0, 1}}, 0.5, 1.0};
  EXPECT_NEAR(modulus_from_density(r, 0.4999), 100, 1e-12);
  EXPECT_NEAR(modulus_from_density(r, 0.5), 250, 1e-12);   // 1000 * 0.5^2, interval 2
  EXPECT_NEAR(modulus_from_density(r, 1.0), 1000, 1e-12);  // 1000 * 1^2, still interval 2
  EXPECT_NEAR(modulus_from_density(r, 1.0001), 300, 1e-12);
}

TEST(BoneDensity, the_ash_correction_applies_per_interval_and_clamps_too) {
  BoneDensityRelations r;
  r.calibration = {0, 0.001};
  r.ash_correction = true;
  r.correction = {3, {LinearRelation{-1, 1}, LinearRelation{0.1, 2}, LinearRelation{0, 0.5}}, 0.4, 0.8};
  EXPECT_EQ(density_from_hu(r, 300), 1e-6);            // 0.3 -> -0.7
  EXPECT_NEAR(density_from_hu(r, 400), 0.9, 1e-12);           // 0.4 -> 0.1 + 0.8 at t1
  EXPECT_NEAR(density_from_hu(r, 800), 1.7, 1e-12);           // 0.8 -> 0.1 + 1.6 at t2
  EXPECT_NEAR(density_from_hu(r, 1000), 0.5, 1e-12);          // 1.0 -> 0.5
  r.ash_correction = false;
  EXPECT_NEAR(density_from_hu(r, 300), 0.3, 1e-12);
}

TEST(BoneDensity, relations_out_of_range_are_refused_naming_the_context) {
  BoneDensityRelations r;
  r.elasticity.intervals = 2;
  EXPECT_THROW(check_bone_density_relations(r, "params.txt"), InputError);
  r.elasticity.intervals = 3;
  r.elasticity.threshold1 = 2;
  r.elasticity.threshold2 = 1;
  try {
    check_bone_density_relations(r, "params.txt");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("params.txt: elasticity", 0), 0u) << error.what();
  }
}

}  // namespace
}  // namespace vakhum
