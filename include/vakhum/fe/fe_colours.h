#pragma once
// The colours of an FE mesh's elements (guide chapter IV: meshes "with and
// without materials"), shared by the picture (fe/fe_render.h) and the
// browser preview (fe/fe_preview.h), so that both show one mesh alike:
//   material  each material its own colour: Tableau 10 ranked by E for up
//             to ten materials, else the modulus map; one bone colour for a
//             mesh without materials;
//   modulus   Young's modulus of the element's material on a continuous
//             map from the smallest E of the mesh's materials to the largest;
//   quality   the hexa8 scaled Jacobian (fe/element_quality.h), 0 to 1.
// The continuous map is matplotlib's viridis (van der Walt and Smith, 2015:
// perceptually uniform, readable in grey and by colour-blind readers),
// sampled at 0, 1/8, ..., 1 and interpolated linearly in sRGB.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/fe/fe_mesh.h"
#include "vakhum/imaging/rgb_image.h"

namespace vakhum {


enum class FeColouring {
  material,  ///< each material its own colour, ranked by E; one bone colour without materials
  modulus,   ///< Young's modulus of the element's material, continuous colour bar (MPa)
  quality,   ///< the element's scaled Jacobian (fe/element_quality.h), 0 to 1
};

/// The colouring of a name: "material", "E", "quality"; nullopt otherwise.
std::optional<FeColouring> fe_colouring_from_name(std::string_view name);

/// The name of fe_colour_map, for legends: "viridis".
inline constexpr std::string_view fe_colour_map_name = "viridis";

/// The continuous map at t in [0, 1] (clamped; NaN gives 0): sRGB.
Rgb fe_colour_map(double t);

/// The colour of elements that no material or measure colours: ivory.
inline constexpr Rgb fe_bone_colour = {226, 214, 190};

/// One swatch of a discrete key: a material and its colour.
struct FeSwatch {
  std::int64_t material = 0;  ///< FeMaterial::id
  double youngs_modulus = 0;  ///< MPa
  Rgb colour{};
};

/// What the colours mean: a continuous bar from `low` to `high`, or one
/// swatch per material (`discrete`).
struct FeColourKey {
  std::string label;  ///< "E (MPa)", "material: E (MPa)", "material E (MPa)", "scaled Jacobian"
  double low = 0, high = 1;
  bool discrete = false;
  std::vector<FeSwatch> swatches;  ///< by increasing E, when discrete
};

struct FeColours {
  std::vector<Rgb> elements;       ///< one per FeMesh::elements
  std::optional<FeColourKey> key;  ///< none when every element has the bone colour
};

/// The colour of every element. Throws InputError (io/parse_error.h) if
/// `modulus` colouring is asked of a mesh without materials.
FeColours fe_element_colours(const FeMesh& mesh, FeColouring colouring);

}  // namespace vakhum
