#pragma once
// The guide's model resolutions (§3.3) and Table 2: the facet counts of the
// medium and small models of each bone, the targets of decimate().

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace vakhum {

enum class ModelResolution { medium, small };

/// One row of Table 2.
struct BoneResolutions {
  std::string_view bone;              ///< the name as Table 2 prints it
  std::size_t full_above;             ///< "Full": more than this many facets (indicative only)
  std::optional<std::size_t> medium;  ///< facets of the medium model; empty where Table 2 says NA
  std::optional<std::size_t> small;   ///< facets of the small model; empty where Table 2 says NA
};

/// The 26 rows of Table 2, in its order.
std::span<const BoneResolutions> table2_bone_resolutions();

/// The Table 2 row of a bone. Names are matched case-insensitively, with
/// '_', '-' and spaces alike, and ignore a side ("_r", "left"), the words
/// "bone"/"os", and plurals; common spellings are accepted: "femur",
/// "pelvis" / "hip bone" / "iliac", "fabella" (Table 2: "Fabela"), "l4",
/// "cuneiform 2", "metatarsal", "trigone", "femoral component", "pin", ...
/// Throws InputError (io/parse_error.h) naming the bone and the accepted names for
/// an unknown or ambiguous one ("phalanx": four rows).
const BoneResolutions& find_bone_resolutions(std::string_view bone);

/// "medium" or "small" (any case); InputError (io/parse_error.h) otherwise.
ModelResolution parse_model_resolution(std::string_view text);
std::string_view to_string(ModelResolution resolution);

/// The facet count Table 2 gives `bone` at `resolution`. Throws
/// InputError (io/parse_error.h) for an unknown bone, and for an NA entry
/// ("Table 2 gives no small model of the sacrum (NA)").
std::size_t model_resolution_facets(std::string_view bone, ModelResolution resolution);

}  // namespace vakhum
