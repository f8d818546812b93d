#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/io/parse_error.h"

#include <algorithm>
#include <stdexcept>

#include "vakhum/io/text_scanner.h"

namespace vakhum {

std::string_view segment_name(std::string_view code) {
  static const std::map<std::string_view, std::string_view> names = {
      {"IPE", "pelvis"},     {"RTH", "right thigh"}, {"RSH", "right shank"}, {"RFO", "right foot"},
      {"LTH", "left thigh"}, {"LSH", "left shank"},  {"LFO", "left foot"}};
  const auto it = names.find(code);
  return it == names.end() ? code : it->second;
}

std::string_view segment_subscript(std::string_view code) {
  static const std::map<std::string_view, std::string_view> names = {
      {"IPE", "pelvic"}, {"RTH", "rthigh"}, {"RSH", "rshank"}, {"RFO", "rfoot"},
      {"LTH", "lthigh"}, {"LSH", "lshank"}, {"LFO", "lfoot"}};
  const auto it = names.find(code);
  return it == names.end() ? code : it->second;
}

static bool in(std::string_view acronym, std::initializer_list<std::string_view> list) {
  return std::find(list.begin(), list.end(), acronym) != list.end();
}

// Table 4: body of each acronym.
static std::string default_segment(std::string_view landmark) {
  if (landmark == "IS2" || landmark == "IPY" || landmark == "MSA") return "IPE";
  if (landmark.size() != 3 || (landmark[0] != 'R' && landmark[0] != 'L')) return "";
  const char side = landmark[0];
  const std::string_view acronym = landmark.substr(1);
  if (in(acronym, {"IT", "AS", "PS", "PI", "AC", "PY", "PP", "IC"})) return "IPE";
  const std::string prefix(1, side);
  if (in(acronym, {"FH", "GT", "LE", "ME", "MI", "LC", "MC", "LP", "MP", "AT"})) return prefix + "TH";
  if (in(acronym, {"TT", "HF", "MR", "LR", "YT", "MM", "LM"})) return prefix + "SH";
  if (in(acronym, {"CA", "ST", "TN", "FM", "SM", "VM", "VT", "PT"})) return prefix + "FO";
  return "";
}

std::string segment_of_landmark(std::string_view landmark, const LandmarkAssignment& overrides) {
  const auto it = overrides.find(landmark);
  if (it != overrides.end()) return it->second;
  return default_segment(landmark);
}

LandmarkAssignment parse_landmark_assignment(const std::vector<std::string>& entries) {
  LandmarkAssignment result;
  for (const std::string& entry : entries) {
    const std::string_view item = trim(entry);
    if (item.empty()) continue;
    const std::size_t equals = item.find('=');
    if (equals == std::string_view::npos || equals == 0 || equals + 1 == item.size()) {
      throw InputError("landmark assignment '" + std::string(item) + "': expected LANDMARK=SEGMENT, e.g. RAC=RTH");
    }
    result[std::string(trim(item.substr(0, equals)))] = std::string(trim(item.substr(equals + 1)));
  }
  return result;
}

}  // namespace vakhum
