// The synthetic subject's landmark, alignment and registration tables
// (synthetic/subject_tables.h).
#include "vakhum/synthetic/subject_tables.h"

#include <algorithm>

#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"

namespace vakhum::synthetic {

const std::vector<std::string_view>& table6_acronyms() {
  static const std::vector<std::string_view> acronyms = {
      "AS", "PS", "IT", "PY", "PP", "IC", "PI", "AC",                      // 1 pelvis
      "GT", "AT", "ME", "LE", "MP", "LP", "MC", "LC", "FH",                // 2 femur
      "TT", "MR", "LR", "YT", "MM", "HF", "LM",                            // 3 shank
      "CA", "ST", "PT", "TN", "FM", "SM", "VM", "VT",                      // 4 foot
      "PA", "PM", "PL", "P1", "P2", "P3", "P4"};                           // 5 patella
  return acronyms;
}

int table6_body(std::string_view acronym, Side side) {
  const auto& all = table6_acronyms();
  const auto at = static_cast<int>(std::find(all.begin(), all.end(), acronym) - all.begin());
  const int right_body = at < 8 ? 1 : at < 17 ? 2 : at < 24 ? 3 : at < 32 ? 4 : 5;
  if (side == Side::right || right_body == 1) return right_body;
  return right_body + 4;
}

LandmarkTable table6_layout(const std::map<std::string, Eigen::Vector3d, std::less<>>& landmarks) {
  LandmarkTable table;
  int n = 1;
  for (Side side : {Side::right, Side::left}) {
    for (const std::string_view acronym : table6_acronyms()) {
      LandmarkRow row;
      row.number = n++;
      row.name = side_letter(side) + std::string(acronym);
      row.body = table6_body(acronym, side);
      const auto found = landmarks.find(row.name);
      if (found == landmarks.end()) throw InputError("landmark " + row.name + " is missing");
      row.position = found->second;
      table.rows.push_back(row);
    }
  }
  return table;
}

int dataset_of(Bone bone) {
  switch (bone) {
    case Bone::hemipelvis:
    case Bone::femur:
    case Bone::patella: return 1;
    default: return 2;
  }
}

LandmarkTable palpated_landmarks(const CtDatasetPlan& dataset, Side side, double scale) {
  const auto landmarks = standing_landmarks(scale);
  const auto& acronyms = table6_acronyms();
  LandmarkTable table;
  constexpr double inside = 2.0;
  for (std::size_t i = 0; i < acronyms.size(); ++i) {
    const std::string name = side_letter(side) + std::string(acronyms[i]);
    const Eigen::Vector3d ct = dataset.standing_to_ct(landmarks.at(name));
    if (ct.z() < dataset.slice_z.front() + inside || ct.z() > dataset.slice_z.back() - inside) continue;
    LandmarkRow row;
    row.number = static_cast<int>(i) + 1 + (side == Side::left ? static_cast<int>(acronyms.size()) : 0);
    row.name = name;
    row.body = table6_body(acronyms[i], side);
    row.position = ct;
    table.rows.push_back(row);
  }
  return table;
}

Alignment subject_alignment() {
  Alignment alignment;
  const RigidTransform c = low_to_up();
  alignment.matrix.topLeftCorner<3, 3>() = c.rotation;
  alignment.matrix.topRightCorner<3, 1>() = c.translation;
  return alignment;
}

RegistrationTable subject_registration(const std::string& subject, const std::vector<CtDatasetPlan>& datasets) {
  // Eq. 9: A_s = R_CT A_CT + d_CT, with A_s in the standing frame.
  RegistrationTable table;
  for (std::string_view segment : table3_segments) {
    const bool upper = segment == "pelvis" || segment.ends_with("thigh") || segment.ends_with("patella");
    const CtDatasetPlan& dataset = datasets.at(upper ? 0 : 1);
    const RigidTransform ct_to_standing = inverse(dataset.standing_to_ct);
    SegmentRegistration row;
    row.subject = subject;
    row.segment = std::string(segment);
    row.theta = rotation_vector_from_matrix(ct_to_standing.rotation) * (180.0 / M_PI);
    row.translation = ct_to_standing.translation;
    table.entries.push_back(row);
  }
  return table;
}

}  // namespace vakhum::synthetic
