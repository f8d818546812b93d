#pragma once
// The density and elasticity relations of BONEMAT (guide chapter IV §2):
// from the CT number of an element to its density and Young's modulus.
//
//   calibration  rho_QCT = a + b HU                      (g/cm^3)
//   correction   rho_ash = a + b rho_QCT, optional, in one interval or in
//                three split by two rho_QCT thresholds
//   elasticity   E = a + b rho^c, in one interval or in three split by two
//                rho thresholds                          (MPa)
//
// With three intervals, interval 1 is rho < t1, 2 is t1 <= rho <= t2 and
// 3 is rho > t2 (BONEMAT and py_bonemat_abaqus alike, so a value on a
// threshold belongs to the middle interval).
//
// Clamping, as BONEMAT does: a calibrated density <= 0 and a modulus <= 0
// become 1e-6 (clamped_density, clamped_modulus), so that the power law is
// never evaluated on a negative density and no element has E <= 0. The
// corrected density is clamped the same way (py_bonemat_abaqus clamps it;
// the LHP rewrite of BONEMAT does not). py_bonemat clamps only values < 0,
// which differs only at exactly 0. A small positive E (air: 2017.3 *
// 1e-6^2.46, about 3.5e-12 MPa) is kept here as there; the floor on the
// materials' E is BonematOptions::min_modulus (py_bonemat's minVal).
//
// Defaults: the values Pegg & Gill (2016, J Biomech 49(13):3116-3121) used
// for the VAKHUM half-pelvis CT, rho_app = -0.021075 + 0.000786 HU and
// E = 2017.3 rho_app^2.46, no ash correction.

#include <array>
#include <cstddef>
#include <string>

namespace vakhum {

/// y = a + b x.
struct LinearRelation {
  double a = 0;
  double b = 1;
};

/// y = a + b x^c.
struct PowerRelation {
  double a = 0;
  double b = 1;
  double c = 1;
};

/// One relation, or three split by thresholds t1 <= t2 on the input value.
template <typename Relation>
struct IntervalRelations {
  std::size_t intervals = 1;            ///< 1 or 3
  std::array<Relation, 3> relations{};  ///< relations[0] only when intervals == 1
  double threshold1 = 0;                ///< t1, with three intervals
  double threshold2 = 0;                ///< t2 >= t1, with three intervals

  /// The relation of `x`: 0 below t1, 1 on [t1, t2], 2 above t2.
  const Relation& relation_for(double x) const {
    if (intervals == 1 || x < threshold1) return relations[0];
    return x <= threshold2 ? relations[1] : relations[2];
  }
};

/// A density at or below 0 becomes this (g/cm^3), as in BONEMAT.
inline constexpr double clamped_density = 1e-6;
/// A modulus at or below 0 becomes this (MPa), as in BONEMAT.
inline constexpr double clamped_modulus = 1e-6;

struct BoneDensityRelations {
  LinearRelation calibration{-0.021075, 0.000786};  ///< rho_QCT of HU, Pegg & Gill 2016
  bool ash_correction = false;                      ///< apply `correction` to rho_QCT
  IntervalRelations<LinearRelation> correction;     ///< rho_ash of rho_QCT
  IntervalRelations<PowerRelation> elasticity{1, {PowerRelation{0, 2017.3, 2.46}}, 0, 0};  ///< E of rho
};

/// rho_QCT, then rho_ash when the correction is on, each clamped (<= 0 -> clamped_density).
double density_from_hu(const BoneDensityRelations& relations, double hu);

/// E(rho), clamped (<= 0 -> clamped_modulus).
double modulus_from_density(const BoneDensityRelations& relations, double density);

/// modulus_from_density(density_from_hu(hu)).
inline double modulus_from_hu(const BoneDensityRelations& relations, double hu) {
  return modulus_from_density(relations, density_from_hu(relations, hu));
}

/// Throws InputError, the message beginning with `context`, unless the
/// interval counts are 1 or 3, the thresholds are ordered and every
/// coefficient is finite.
void check_bone_density_relations(const BoneDensityRelations& relations, const std::string& context);

}  // namespace vakhum
