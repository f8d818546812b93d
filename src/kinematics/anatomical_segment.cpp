#include "vakhum/kinematics/anatomical_segment.h"

#include <algorithm>
#include <map>

#include "vakhum/io/parse_error.h"

namespace vakhum {

const std::vector<std::string>& guide_landmarks(std::string_view segment, SegmentLandmarks option) {
  // §6.1, first option.
  static const std::map<std::string_view, std::vector<std::string>> all = {
      {"IPE", {"IPY", "RIT", "RAS", "RPS", "RPI", "RAC", "IS2", "LPI", "LPS", "LAS", "LIT", "LAC"}},
      {"RTH", {"RFH", "RGT", "RLE", "RLC", "RLP", "RMP", "RAT", "RMC", "RME"}},
      {"RSH", {"RYT", "RHF", "RLR", "RMR", "RTT", "RMM", "RLM"}},
      {"RFO", {"RCA", "RST", "RTN", "RFM", "RSM", "RVM", "RVT", "RPT"}},
      {"LTH", {"LFH", "LGT", "LLE", "LLC", "LLP", "LMP", "LAT", "LMC", "LME"}},
      {"LSH", {"LYT", "LHF", "LLR", "LMR", "LTT", "LMM", "LLM"}},
      {"LFO", {"LCA", "LST", "LTN", "LFM", "LSM", "LVM", "LVT", "LPT"}}};
  // §6.1, second option.
  static const std::map<std::string_view, std::vector<std::string>> subset = {
      {"IPE", {"RAS", "RPS", "LPI", "LPS"}}, {"RTH", {"RFH", "RGT", "RLE", "RME"}},
      {"RSH", {"RHF", "RTT", "RMM", "RLM"}}, {"RFO", {"RCA", "RFM", "RSM", "RVM"}},
      {"LTH", {"LFH", "LGT", "LLE", "LME"}}, {"LSH", {"LHF", "LTT", "LMM", "LLM"}},
      {"LFO", {"LCA", "LFM", "LSM", "LVM"}}};
  static const std::vector<std::string> none;
  const auto& table = option == SegmentLandmarks::all ? all : subset;
  const auto it = table.find(segment);
  return it == table.end() ? none : it->second;
}

LandmarkSet anatomical_segment(const Trial& trial, std::string_view segment, SegmentLandmarks option,
                               const LandmarkAssignment& overrides) {
  std::vector<const CalRecord*> mine;
  for (const CalRecord* cal : calibration_landmarks(trial)) {
    if (segment_of_landmark(cal->landmark, overrides) == segment) mine.push_back(cal);
  }
  const auto find = [&](const std::string& name) {
    const auto it = std::find_if(mine.begin(), mine.end(), [&](const CalRecord* c) { return c->landmark == name; });
    return it == mine.end() ? nullptr : *it;
  };

  std::vector<const CalRecord*> chosen;
  const auto& listed = guide_landmarks(segment, option);
  for (const auto& name : listed) {
    if (const CalRecord* cal = find(name)) {
      chosen.push_back(cal);
    } else if (option == SegmentLandmarks::subset) {
      throw InputError("segment " + std::string(segment) + " (" + std::string(segment_name(segment)) +
                       "): landmark " + name + " of the 4-landmark subset (§6.1) has no CAL record");
    }
  }
  if (option == SegmentLandmarks::all) {
    for (const CalRecord* cal : mine) {
      if (std::find(chosen.begin(), chosen.end(), cal) == chosen.end()) chosen.push_back(cal);
    }
  }

  LandmarkSet set;
  set.points.resize(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    set.names.push_back(chosen[i]->landmark);
    set.points.col(static_cast<Eigen::Index>(i)) = chosen[i]->position;
  }
  return set;
}

}  // namespace vakhum
