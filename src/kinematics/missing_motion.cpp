// Segments a trial names but cannot move (§6.2-6.3: Eq. 4-5 need URP and DOF).
#include "vakhum/kinematics/missing_motion.h"

#include <algorithm>

namespace vakhum {

std::vector<MissingMotion> segments_without_motion(const Trial& trial, const LandmarkAssignment& overrides) {
  // 1. The segments the trial names, in file order, with their landmarks.
  std::vector<MissingMotion> named;
  const auto entry = [&named](const std::string& segment) -> MissingMotion& {
    const auto it = std::find_if(named.begin(), named.end(), [&](const MissingMotion& m) { return m.segment == segment; });
    if (it != named.end()) return *it;
    named.push_back({segment, false, false, {}});
    return named.back();
  };
  for (const PgdRecord& record : trial.records) {
    if (const auto* urp = std::get_if<UrpRecord>(&record)) entry(urp->segment).has_urp = true;
    if (const auto* dof = std::get_if<DofRecord>(&record)) entry(dof->segment).has_dof = true;
    if (const auto* cal = std::get_if<CalRecord>(&record)) {
      const std::string segment = segment_of_landmark(cal->landmark, overrides);
      if (!segment.empty()) entry(segment).landmarks.push_back(cal->landmark);
    }
  }
  // 2. Those that cannot move, the known codes in Eq. 6 order first.
  std::vector<MissingMotion> missing;
  for (const auto code : segment_codes) {
    for (const MissingMotion& m : named) {
      if (m.segment == code && !(m.has_urp && m.has_dof)) missing.push_back(m);
    }
  }
  for (const MissingMotion& m : named) {
    const bool known = std::find(segment_codes.begin(), segment_codes.end(), m.segment) != segment_codes.end();
    if (!known && !(m.has_urp && m.has_dof)) missing.push_back(m);
  }
  return missing;
}

std::string describe_missing_motion(const MissingMotion& missing) {
  std::string text = "segment " + missing.segment + " (" + std::string(segment_name(missing.segment)) + ") has no ";
  text += !missing.has_dof && !missing.has_urp ? "URP or DOF record" : !missing.has_dof ? "DOF record" : "URP record";
  if (!missing.landmarks.empty()) {
    text += " (its landmarks";
    for (const std::string& name : missing.landmarks) text += " " + name;
    text += ")";
  }
  return text;
}

}  // namespace vakhum
