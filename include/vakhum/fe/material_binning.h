#pragma once
// Grouping element moduli into materials as BONEMAT does (guide chapter IV
// §2; Taddei et al. 2004, Med Eng Phys 26:61): the elements are sorted by E,
// highest first; the highest E not yet grouped leads a new group, and every
// element with E_leader - E <= gap joins it. The group's material has the
// leader's E; its density is the mean of the members' densities (`mean`,
// BONEMAT's default) or the leader's (`max`).
//
// A gap of 0 gives one material per distinct E. `max_materials` (not in
// BONEMAT; the guide's "fewer materials") widens the gap: to the smallest
// gap, found by bisection, for which this same grouping yields at most that
// many materials. The leader-gap grouping from the top is the fewest
// intervals of width `gap` that cover the moduli, so the count only falls as
// the gap grows and bisection finds that smallest gap.

#include <cstddef>
#include <filesystem>
#include <vector>

namespace vakhum {

enum class GroupDensity { mean, max };

struct MaterialGroup {
  double modulus = 0;           ///< the leader's E, MPa
  double density = 0;           ///< mean or leader's density, g/cm^3
  std::size_t elements = 0;     ///< members
};

struct MaterialBinning {
  std::vector<MaterialGroup> groups;   ///< by E, highest first
  std::vector<std::size_t> group_of;   ///< #elements: index into groups
  double gap = 0;                      ///< the gap used (widened for max_materials)
};

/// Groups `moduli` (#elements, MPa) with their `densities` (#elements).
/// `gap` >= 0 (MPa); `max_materials` 0 for no limit. Elements of equal E keep
/// their input order. Throws std::invalid_argument on sizes that differ or a
/// negative gap.
MaterialBinning bin_materials(const std::vector<double>& moduli, const std::vector<double>& densities, double gap,
                              GroupDensity grouping, std::size_t max_materials = 0);

/// Writes BONEMAT's frequency file: the header "rho \t\t E \t\t NUMBER OF
/// ELEMENTS", a blank line, then "%f \t %f \t %d" per material (density, E,
/// elements), in the order of `groups`. (BONEMAT sorted the density and E
/// columns separately, so a printed density need not belong to its E; here
/// each row is one material.) Throws std::runtime_error naming `path` when it
/// cannot be written.
void write_material_frequency(const std::vector<MaterialGroup>& groups, const std::filesystem::path& path);

}  // namespace vakhum
