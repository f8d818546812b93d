// An anatomical frame as JSON (see anatomical_frame_json.h).
#include "vakhum/landmarks/anatomical_frame_json.h"

namespace vakhum {

nlohmann::ordered_json anatomical_frame_json(const AnatomicalFrame& frame) {
  const auto xyz = [](const Eigen::Vector3d& v) { return nlohmann::ordered_json{v.x(), v.y(), v.z()}; };
  const Eigen::Matrix3d& r = frame.anatomical_to_table.rotation;
  return {{"segment", frame.segment},
          {"description", frame.description},
          {"body", frame.body},
          {"origin", xyz(frame.anatomical_to_table.translation)},
          {"x", xyz(r.col(0))},
          {"y", xyz(r.col(1))},
          {"z", xyz(r.col(2))}};
}

}  // namespace vakhum
