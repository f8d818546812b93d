// AFs of PGD segments from their CAL landmarks: §6.1 (CAL records), §7.3
// summary (recipes, manual palpation, Table 4 layout), Eq. 10-12.
#include "vakhum/kinematics/segment_anatomical_frame.h"

#include <algorithm>
#include <string>

#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/landmarks/landmark_table.h"

namespace vakhum {
namespace {

std::string segment_label(std::string_view segment) {
  return "segment " + std::string(segment) + " (" + std::string(segment_name(segment)) + ")";
}

// Table 4 body of a segment code: its place in Eq. 6 (IPE 1 ... LFO 7).
int table4_body(std::string_view segment) {
  const auto it = std::find(segment_codes.begin(), segment_codes.end(), segment);
  if (it == segment_codes.end()) {
    throw InputError("segment " + std::string(segment) +
                     ": no anatomical frame recipe (§7.3 covers IPE RTH RSH RFO LTH LSH LFO)");
  }
  return static_cast<int>(it - segment_codes.begin()) + 1;
}

bool is_thigh(std::string_view segment) { return segment == "RTH" || segment == "LTH"; }

}  // namespace

const FrameRecipe& segment_frame_recipe(std::string_view segment) {
  const int body = table4_body(segment);
  for (const FrameRecipe& recipe : frame_recipes(Protocol::manual_palpation)) {
    if (recipe.body == body) return recipe;
  }
  throw InputError(segment_label(segment) + ": no anatomical frame recipe");  // unreachable for the 7 codes
}

namespace {

// The thigh's hip centre in its technical frame (the header's two choices).
Eigen::Vector3d hip_centre_in_thigh(const Trial& trial, std::string_view thigh, const CalRecord* head,
                                    const LandmarkAssignment& overrides, HipCentre hip_centre) {
  const FrameRecipe& recipe = segment_frame_recipe(thigh);
  const std::string side(1, thigh.front());
  if (hip_centre == HipCentre::femoral_head) {
    if (head == nullptr) {
      throw InputError(segment_label(thigh) + ": no CAL record " + side + "FH (femoral head centre): the thigh's " +
                       "anatomical frame (§7.3 " + recipe.segment + ") needs the hip centre in the thigh");
    }
    return head->position;
  }
  const std::string name = side + "AC";
  const auto cals = calibration_landmarks(trial);
  const auto it = std::find_if(cals.begin(), cals.end(), [&](const CalRecord* cal) {
    return cal->landmark == name && segment_of_landmark(name, overrides) == "IPE";
  });
  if (it == cals.end()) {
    throw InputError(segment_label(thigh) + ": no CAL record " + name + " of the pelvis (IPE): the hip centre " +
                     "from the acetabulum needs it");
  }
  const RigidTransform pelvis_to_global = reference_pose(trial, "IPE");
  const RigidTransform thigh_to_global = reference_pose(trial, thigh);
  return inverse(thigh_to_global)(pelvis_to_global((*it)->position));
}

}  // namespace

AnatomicalFrame segment_anatomical_frame(const Trial& trial, std::string_view segment,
                                         const LandmarkAssignment& overrides, HipCentre hip_centre) {
  const FrameRecipe& recipe = segment_frame_recipe(segment);
  LandmarkTable table;
  table.has_status = true;
  const CalRecord* head = nullptr;
  const std::string head_name = std::string(1, segment.front()) + "FH";
  for (const CalRecord* cal : calibration_landmarks(trial)) {
    if (segment_of_landmark(cal->landmark, overrides) != segment) continue;
    table.rows.push_back({static_cast<int>(table.rows.size()) + 1, cal->landmark, recipe.body, 1, cal->position});
    if (cal->landmark == head_name) head = cal;
  }
  if (is_thigh(segment)) {
    // Table 4's status-2 hip centre of the thigh (xAC).
    table.rows.push_back({static_cast<int>(table.rows.size()) + 1, std::string(1, segment.front()) + "AC",
                          recipe.body, 2, hip_centre_in_thigh(trial, segment, head, overrides, hip_centre)});
  }
  try {
    return anatomical_frame(table, recipe);
  } catch (const InputError& error) {
    throw InputError(segment_label(segment) + ", anatomical frame from its CAL records: " + error.what());
  }
}

}  // namespace vakhum
