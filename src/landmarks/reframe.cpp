// §7.1: landmarks re-expressed in their segment's anatomical frame.
#include "vakhum/landmarks/reframe.h"

#include <algorithm>

#include "vakhum/io/parse_error.h"

namespace vakhum {

LandmarkTable reframe_landmarks(const LandmarkTable& table, const std::vector<AnatomicalFrame>& frames) {
  LandmarkTable result = table;
  for (LandmarkRow& row : result.rows) {
    const auto frame = std::find_if(frames.begin(), frames.end(), [&](const AnatomicalFrame& f) { return f.body == row.body; });
    if (frame == frames.end()) {
      throw InputError("landmark " + row.name + " (N=" + std::to_string(row.number) + "): body " +
                       std::to_string(row.body) + " has no anatomical frame in this protocol");
    }
    // p_AF = Rot_AF^T (p - origin)
    row.position = inverse(frame->anatomical_to_table)(row.position);
  }
  return result;
}

LandmarkTable reframe_landmarks(const LandmarkTable& table, Protocol protocol) {
  return reframe_landmarks(table, anatomical_frames(table, protocol));
}

}  // namespace vakhum
