// BONEMAT's material binning ("gap"; Taddei et al. 2004, Med Eng Phys
// 26:61-69, §2.3) and its frequency file.
#include "vakhum/fe/material_binning.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <stdexcept>

namespace vakhum {
namespace {

// The number of groups of leader-gap binning over `sorted` (descending).
std::size_t group_count(const std::vector<double>& sorted, double gap) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < sorted.size();) {
    const double leader = sorted[i];
    ++count;
    while (i < sorted.size() && leader - sorted[i] <= gap) ++i;
  }
  return count;
}

// The smallest gap >= `gap` with at most `max_materials` groups, to 1e-9 of
// the modulus range (then widened to the tolerance, so the count holds).
double gap_for(const std::vector<double>& sorted, double gap, std::size_t max_materials) {
  if (max_materials == 0 || sorted.empty() || group_count(sorted, gap) <= max_materials) return gap;
  double low = gap, high = sorted.front() - sorted.back();  // one group at most at the full range
  const double tolerance = 1e-9 * high;
  while (high - low > tolerance) {
    const double middle = 0.5 * (low + high);
    if (group_count(sorted, middle) <= max_materials) {
      high = middle;
    } else {
      low = middle;
    }
  }
  return high;
}

}  // namespace

MaterialBinning bin_materials(const std::vector<double>& moduli, const std::vector<double>& densities, double gap,
                              GroupDensity grouping, std::size_t max_materials) {
  if (moduli.size() != densities.size()) {
    throw std::invalid_argument("bin_materials: " + std::to_string(moduli.size()) + " moduli but " +
                                std::to_string(densities.size()) + " densities");
  }
  if (!(gap >= 0)) throw std::invalid_argument("bin_materials: the gap must be >= 0, found " + std::to_string(gap));
  // 1. Sort by E, highest first; a stable sort keeps equal moduli in input order.
  std::vector<std::size_t> order(moduli.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return moduli[a] > moduli[b]; });
  std::vector<double> sorted(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = moduli[order[i]];

  // 2. The gap, widened when there would be more than max_materials groups.
  MaterialBinning binning;
  binning.gap = gap_for(sorted, gap, max_materials);

  // 3. Leaders and members.
  binning.group_of.assign(moduli.size(), 0);
  for (std::size_t i = 0; i < order.size();) {
    MaterialGroup group;
    group.modulus = sorted[i];
    const double leader_density = densities[order[i]];
    double density_sum = 0;
    const std::size_t first = i;
    while (i < order.size() && group.modulus - sorted[i] <= binning.gap) {
      binning.group_of[order[i]] = binning.groups.size();
      density_sum += densities[order[i]];
      ++i;
    }
    group.elements = i - first;
    group.density = grouping == GroupDensity::mean ? density_sum / static_cast<double>(group.elements) : leader_density;
    binning.groups.push_back(group);
  }
  return binning;
}

void write_material_frequency(const std::vector<MaterialGroup>& groups, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
  out << "rho \t\t E \t\t NUMBER OF ELEMENTS\n\n";
  for (const auto& group : groups) {
    char line[128];
    std::snprintf(line, sizeof line, "%f \t %f \t %zu\n", group.density, group.modulus, group.elements);
    out << line;
  }
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace vakhum
