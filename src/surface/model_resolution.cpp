// Table 2 of the guide (§3.3): facets of the full, medium and small models.
#include "vakhum/surface/model_resolution.h"
#include "vakhum/io/parse_error.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

namespace vakhum {
namespace {

constexpr std::nullopt_t na = std::nullopt;

// Table 2, row by row.
constexpr BoneResolutions table2[] = {
    {"L4, L5", 40000, 8000, na},
    {"Coccyx", 6000, 2000, na},
    {"Sacrum", 100000, 30000, na},
    {"Iliac bone", 220000, 85000, 3000},
    {"Femur", 200000, 85000, 3000},
    {"Fabela", 1800, 500, na},
    {"Patella", 15000, 5000, 1000},
    {"Tibia", 120000, 70000, 3000},
    {"Fibula", 52000, 30000, 2000},
    {"Talus", 25000, 8000, 1500},
    {"Calcaneus", 30000, 8000, 1500},
    {"Navicular", 10000, 4000, 700},
    {"Cuboid", 10000, 4000, 700},
    {"Cuneiforms (1 to 3)", 4000, 4000, 700},
    {"Metatarsal bones (1 to 5)", 4000, 4000, 700},
    {"Proximal phalanx (a)", 3500, 3000, 500},
    {"Proximal phalanx (b)", 1500, 1000, 300},
    {"Medium phalanx", 1000, 600, 300},
    {"Distal phalanx", 1000, 300, 100},
    {"Full digital ray", 12000, 4000, 700},
    {"Sesamoid bone", 1500, 550, 100},
    {"Trigon bone", 2000, 550, 100},
    {"Foot", 80000, 15000, 2000},
    {"Prosthetic hip cup", 32500, 8000, 500},
    {"Prosthetic femoral component", 35000, 8000, 1500},
    {"Surgical pin", 55000, 8000, na},
};

// Spellings, after normalise(), and the row they name.
struct Alias {
  std::string_view name;
  std::size_t row;
};
constexpr Alias aliases[] = {
    {"l4 l5", 0}, {"l4", 0}, {"l5", 0}, {"lumbar vertebra", 0},
    {"coccyx", 1},
    {"sacrum", 2},
    {"iliac", 3}, {"ilium", 3}, {"pelvis", 3}, {"pelvic", 3}, {"hip", 3}, {"innominate", 3}, {"coxal", 3},
    {"femur", 4}, {"femoral", 4},
    {"fabela", 5}, {"fabella", 5},
    {"patella", 6},
    {"tibia", 7}, {"tibial", 7},
    {"fibula", 8}, {"fibular", 8},
    {"talus", 9}, {"astragalus", 9},
    {"calcaneus", 10}, {"calcaneum", 10},
    {"navicular", 11},
    {"cuboid", 12},
    {"cuneiform", 13}, {"cuneiforms", 13}, {"medial cuneiform", 13}, {"intermediate cuneiform", 13},
    {"lateral cuneiform", 13},
    {"metatarsal", 14}, {"metatarsals", 14}, {"metatarsus", 14},
    {"proximal phalanx a", 15},
    {"proximal phalanx b", 16},
    {"medium phalanx", 17}, {"middle phalanx", 17},
    {"distal phalanx", 18},
    {"full digital ray", 19}, {"digital ray", 19},
    {"sesamoid", 20}, {"sesamoids", 20},
    {"trigon", 21}, {"trigone", 21}, {"trigonum", 21},
    {"foot", 22},
    {"prosthetic hip cup", 23}, {"hip cup", 23}, {"acetabular cup", 23}, {"cup", 23},
    {"prosthetic femoral component", 24}, {"femoral component", 24},
    {"surgical pin", 25}, {"pin", 25},
};

// Lower case, words only, without side, "bone"/"os" and ordinal numbers:
// "Femur_R" -> "femur", "Cuneiform 2" -> "cuneiform", "Hip bone" -> "hip".
std::string normalise(std::string_view text) {
  static constexpr std::string_view dropped[] = {"r", "l", "right", "left", "rt", "lt", "bone", "bones", "os", "to"};
  std::string result;
  std::string word;
  const auto flush = [&] {
    const bool number = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!word.empty() && !number && std::find(std::begin(dropped), std::end(dropped), word) == std::end(dropped))
      result += (result.empty() ? "" : " ") + word;
    word.clear();
  };
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      flush();
    }
  }
  flush();
  return result;
}

std::string row_names() {
  std::string list;
  for (const BoneResolutions& row : table2) list += (list.empty() ? "" : "; ") + std::string(row.bone);
  return list;
}

}  // namespace

std::span<const BoneResolutions> table2_bone_resolutions() { return table2; }

const BoneResolutions& find_bone_resolutions(std::string_view bone) {
  const std::string key = normalise(bone);
  for (const Alias& alias : aliases) {
    if (alias.name == key) return table2[alias.row];
  }
  if (key == "phalanx" || key == "phalanges" || key == "phalange" || key == "proximal phalanx" ||
      key == "proximal phalanges")
    throw InputError("bone \"" + std::string(bone) +
                     "\" is ambiguous: Table 2 has Proximal phalanx (a), Proximal phalanx (b), Medium "
                                "phalanx and Distal phalanx");
  throw InputError("bone \"" + std::string(bone) + "\" is not in Table 2; expected one of: " + row_names());
}

ModelResolution parse_model_resolution(std::string_view text) {
  const std::string key = normalise(text);
  if (key == "medium") return ModelResolution::medium;
  if (key == "small") return ModelResolution::small;
  throw InputError("resolution \"" + std::string(text) + "\": expected medium or small (Table 2)");
}

std::string_view to_string(ModelResolution resolution) {
  return resolution == ModelResolution::medium ? "medium" : "small";
}

std::size_t model_resolution_facets(std::string_view bone, ModelResolution resolution) {
  const BoneResolutions& row = find_bone_resolutions(bone);
  const std::optional<std::size_t>& facets = resolution == ModelResolution::medium ? row.medium : row.small;
  if (!facets)
    throw InputError("Table 2 gives no " + std::string(to_string(resolution)) + " model of " + std::string(row.bone) +
                     " (NA)");
  return *facets;
}

}  // namespace vakhum
