// BONEMAT's density and elasticity relations (Taddei et al. 2004, Med Eng
// Phys 26:61; Pegg & Gill 2016, J Biomech 49:3116 for the defaults).
#include "vakhum/fe/bone_density.h"

#include <cmath>

#include "vakhum/io/parse_error.h"

namespace vakhum {

double density_from_hu(const BoneDensityRelations& relations, double hu) {
  double density = relations.calibration.a + relations.calibration.b * hu;
  if (density <= 0) density = clamped_density;
  if (relations.ash_correction) {
    const LinearRelation& r = relations.correction.relation_for(density);
    density = r.a + r.b * density;
    if (density <= 0) density = clamped_density;
  }
  return density;
}

double modulus_from_density(const BoneDensityRelations& relations, double density) {
  const PowerRelation& r = relations.elasticity.relation_for(density);
  const double modulus = r.a + r.b * std::pow(density, r.c);
  return modulus <= 0 ? clamped_modulus : modulus;
}

namespace {

template <typename Relation>
void check_intervals(const IntervalRelations<Relation>& set, const std::string& context, const char* what) {
  if (set.intervals != 1 && set.intervals != 3) {
    throw InputError(context + ": " + what + ": expected 1 or 3 intervals, found " + std::to_string(set.intervals));
  }
  if (set.intervals == 3 && !(set.threshold1 <= set.threshold2)) {
    throw InputError(context + ": " + what + ": expected threshold 1 <= threshold 2, found " +
                     std::to_string(set.threshold1) + " > " + std::to_string(set.threshold2));
  }
}

}  // namespace

void check_bone_density_relations(const BoneDensityRelations& relations, const std::string& context) {
  check_intervals(relations.correction, context, "ash density correction");
  check_intervals(relations.elasticity, context, "elasticity");
  bool finite = std::isfinite(relations.calibration.a) && std::isfinite(relations.calibration.b) &&
                std::isfinite(relations.correction.threshold1) && std::isfinite(relations.correction.threshold2) &&
                std::isfinite(relations.elasticity.threshold1) && std::isfinite(relations.elasticity.threshold2);
  for (const auto& r : relations.correction.relations) finite = finite && std::isfinite(r.a) && std::isfinite(r.b);
  for (const auto& r : relations.elasticity.relations) {
    finite = finite && std::isfinite(r.a) && std::isfinite(r.b) && std::isfinite(r.c);
  }
  if (!finite) throw InputError(context + ": a density or elasticity coefficient is not a finite number");
}

}  // namespace vakhum
