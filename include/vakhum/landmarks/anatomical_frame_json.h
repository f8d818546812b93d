#pragma once
// An anatomical frame (Eq. 10-12, §7.3) as JSON, as `vakhum landmarks frames
// --json` prints it and the website's landmarks preview serves it:
// {"segment", "description", "body", "origin": [x, y, z], "x": [...],
//  "y": [...], "z": [...]}: the origin and unit axes in the table's frame, mm.
#include <nlohmann/json.hpp>

#include "vakhum/landmarks/anatomical_frame.h"

namespace vakhum {

nlohmann::ordered_json anatomical_frame_json(const AnatomicalFrame& frame);

}  // namespace vakhum
