// §7.1: Table 7 reordered into Table 8, the 7-body layout of Table 4.
#include "vakhum/landmarks/reorder.h"

#include <algorithm>
#include <string>

#include "vakhum/io/parse_error.h"
#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/landmarks/table_frame.h"

namespace vakhum {
namespace {

// Virtual body (Table 6/7) of each manual body (Table 4/8): the patellae
// (virtual 5 and 9) have no manual body.
int virtual_body(int manual_body) { return manual_body <= 4 ? manual_body : manual_body + 1; }

std::vector<ManualLayoutRow> make_layout() {
  std::vector<ManualLayoutRow> rows;
  int number = 0;
  const auto add = [&](int body, int status, const std::string& name, int source_body) {
    rows.push_back({++number, body, status, name, status == 0 ? 0 : source_body});
  };
  // Pelvis (Table 8 rows 1-13).
  for (const char* name : {"IS2", "IPY", "RIT", "LIT", "RAS", "LAS", "RPS", "LPS"}) add(1, 1, name, 1);
  add(1, 0, "MSA", 0);
  for (const char* name : {"RPI", "LPI", "RAC", "LAC"}) add(1, 1, name, 1);
  for (const char side : {'R', 'L'}) {
    const bool right = side == 'R';
    const int thigh = right ? 2 : 5, shank = right ? 3 : 6, foot = right ? 4 : 7;
    const auto sided = [side](const char* acronym) { return std::string(1, side) + acronym; };
    // Thigh (rows 14-23 / 46-55): Table 4 order, FH (status 1) in place of
    // Table 4's AC (status 2).
    for (const char* name : {"GT", "ME", "LE"}) add(thigh, 1, sided(name), virtual_body(thigh));
    add(thigh, 0, sided("MI"), 0);
    for (const char* name : {"LP", "MP", "AT", "LC", "MC", "FH"}) add(thigh, 1, sided(name), virtual_body(thigh));
    // Shank (rows 24-34 / 56-66): the thigh's ME, LE in the shank frame.
    for (const char* name : {"TT", "HF", "MR", "LR", "YT", "MM", "LM"}) add(shank, 1, sided(name), virtual_body(shank));
    add(shank, 0, sided("MI"), 0);
    add(shank, 2, sided("ME"), virtual_body(thigh));
    add(shank, 2, sided("LE"), virtual_body(thigh));
    add(shank, 0, sided("MI"), 0);
    // Foot (rows 35-45 / 67-77): the shank's MM, LM in the foot frame.
    for (const char* name : {"CA", "ST", "TN", "FM", "SM", "VM", "VT", "PT"}) add(foot, 1, sided(name), virtual_body(foot));
    add(foot, 2, sided("MM"), virtual_body(shank));
    add(foot, 2, sided("LM"), virtual_body(shank));
    add(foot, 0, sided("MI"), 0);
  }
  return rows;
}

}  // namespace

const std::vector<ManualLayoutRow>& manual_layout() {
  static const std::vector<ManualLayoutRow> layout = make_layout();
  return layout;
}

LandmarkTable reorder_to_manual_layout(const LandmarkTable& anatomical, const LandmarkTable* global) {
  if (anatomical.has_status || (global != nullptr && global->has_status)) {
    throw InputError(std::string(anatomical.has_status ? "the anatomical table" : "the global table") +
                     " has an S column: reordering expects the 9-body virtual-palpation layout of Tables 6 and 7");
  }
  // A Table 6 given as the anatomical table, or a Table 7 as the global one,
  // would give a wrong Table 8 without any other error.
  require_landmark_frame(anatomical, LandmarkFrame::anatomical, "the anatomical table");
  if (global != nullptr) require_landmark_frame(*global, LandmarkFrame::global, "the global table");
  std::vector<AnatomicalFrame> global_frames;
  if (global != nullptr) global_frames = anatomical_frames(*global, Protocol::virtual_palpation);

  LandmarkTable result;
  result.has_status = true;
  for (const ManualLayoutRow& layout : manual_layout()) {
    LandmarkRow row{layout.number, layout.name, layout.body, layout.status, Eigen::Vector3d::Zero()};
    if (layout.status == 1) {
      const LandmarkRow* source = find_landmark(anatomical, layout.name, layout.source_body);
      const std::string_view name = layout.name;
      if (source != nullptr) {
        row.position = source->position;
      } else if (name != "IS2" && name != "IPY") {
        // Table 8 prints IS2 and IPY as 0 0 0: subject B has no values for them.
        throw InputError("Table 8 row " + std::to_string(layout.number) + ": landmark " + layout.name +
                         " is missing from body " + std::to_string(layout.source_body) + " of the anatomical table");
      }
    } else if (layout.status == 0) {
      // §7.3 summary: the average of the two previous rows.
      if (result.rows.size() < 2 || result.rows.back().number != layout.number - 1 ||
          result.rows[result.rows.size() - 2].number != layout.number - 2) {
        continue;  // its status-2 rows were left out
      }
      row.position = 0.5 * (result.rows.back().position + result.rows[result.rows.size() - 2].position);
    } else {
      if (global == nullptr) continue;  // needs the global-frame table
      const LandmarkRow* source = find_landmark(*global, layout.name, layout.source_body);
      if (source == nullptr) {
        throw InputError("Table 8 row " + std::to_string(layout.number) + " (status 2): landmark " + layout.name +
                         " is missing from body " + std::to_string(layout.source_body) + " of the global table");
      }
      const int frame_body = virtual_body(layout.body);
      const auto frame = std::find_if(global_frames.begin(), global_frames.end(),
                                      [&](const AnatomicalFrame& f) { return f.body == frame_body; });
      // p_AF = Rot_AF^T (p - origin), the neighbour's landmark in this AF.
      row.position = inverse(frame->anatomical_to_table)(source->position);
    }
    result.rows.push_back(std::move(row));
  }
  return result;
}

}  // namespace vakhum
