// Element colours of an FE mesh: matplotlib's viridis (S. van der Walt and
// N. Smith, "A better default colormap for Matplotlib", SciPy 2015) and
// Tableau 10 (M. Stone, Tableau Software, 2016) for the materials.
#include "vakhum/fe/fe_colours.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "vakhum/fe/element_quality.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// matplotlib's viridis at 0, 1/8, ..., 1 (perceptually uniform, readable in grey).
constexpr std::array<std::array<double, 3>, 9> viridis = {{{68, 1, 84},
                                                           {71, 44, 122},
                                                           {59, 81, 139},
                                                           {44, 113, 142},
                                                           {33, 144, 141},
                                                           {39, 173, 129},
                                                           {92, 200, 99},
                                                           {170, 220, 50},
                                                           {253, 231, 37}}};

// Tableau 10, for up to ten materials.
constexpr std::array<Rgb, 10> categorical = {{{31, 119, 180},
                                              {255, 127, 14},
                                              {44, 160, 44},
                                              {214, 39, 40},
                                              {148, 103, 189},
                                              {140, 86, 75},
                                              {227, 119, 194},
                                              {127, 127, 127},
                                              {188, 189, 34},
                                              {23, 190, 207}}};

}  // namespace

std::optional<FeColouring> fe_colouring_from_name(std::string_view name) {
  if (name == "material") return FeColouring::material;
  if (name == "E") return FeColouring::modulus;
  if (name == "quality") return FeColouring::quality;
  return std::nullopt;
}

Rgb fe_colour_map(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
  const auto i = std::min<std::size_t>(7, static_cast<std::size_t>(t));
  const double f = t - static_cast<double>(i);
  Rgb c{};
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<std::uint8_t>(std::lround(viridis[i][k] + f * (viridis[i + 1][k] - viridis[i][k])));
  }
  return c;
}

FeColours fe_element_colours(const FeMesh& mesh, FeColouring colouring) {
  FeColours out;
  out.elements.assign(mesh.elements.size(), fe_bone_colour);
  if (colouring == FeColouring::quality) {
    out.key = FeColourKey{"scaled Jacobian", 0, 1, false, {}};
    for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
      const FeElement& element = mesh.elements[e];
      if (element.type != ElementType::hexa8) continue;  // Verdict's hexahedron measure only
      Hexa8Corners corners;
      for (std::size_t k = 0; k < 8; ++k) corners[k] = mesh.nodes[element.nodes[k]];
      out.elements[e] = fe_colour_map(hexa8_scaled_jacobian(corners));
    }
    return out;
  }
  if (mesh.materials.empty()) {
    if (colouring == FeColouring::modulus) {
      throw InputError("the mesh has no materials to colour by E (map them first: vakhum fe map)");
    }
    return out;
  }
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const FeMaterial& m : mesh.materials) {
    low = std::min(low, m.youngs_modulus);
    high = std::max(high, m.youngs_modulus);
  }
  const double span = high > low ? high - low : 1.0;
  std::map<std::int64_t, Rgb> by_material;
  if (colouring == FeColouring::material && mesh.materials.size() <= categorical.size()) {
    // Few materials: a swatch each, in order of E.
    std::vector<const FeMaterial*> ranked;
    for (const FeMaterial& m : mesh.materials) ranked.push_back(&m);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const FeMaterial* a, const FeMaterial* b) { return a->youngs_modulus < b->youngs_modulus; });
    out.key = FeColourKey{"material: E (MPa)", low, high, true, {}};
    for (std::size_t i = 0; i < ranked.size(); ++i) {
      by_material[ranked[i]->id] = categorical[i];
      out.key->swatches.push_back({ranked[i]->id, ranked[i]->youngs_modulus, categorical[i]});
    }
  } else {
    out.key = FeColourKey{colouring == FeColouring::material ? "material E (MPa)" : "E (MPa)", low, high, false, {}};
    for (const FeMaterial& m : mesh.materials) by_material[m.id] = fe_colour_map((m.youngs_modulus - low) / span);
  }
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto found = by_material.find(mesh.elements[e].material);
    if (found != by_material.end()) out.elements[e] = found->second;
  }
  return out;
}

}  // namespace vakhum
