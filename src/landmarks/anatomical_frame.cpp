// Anatomical frames: guide §7.2 (Eq. 10-12) and the §7.3 summary table.
// Frame conventions: VAKHUM D3.2 Annex I "Local Anatomical Frames"
// (x anterior, y proximal, z lateral for the right side).
#include "vakhum/landmarks/anatomical_frame.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "vakhum/geometry/axis_rotation.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// Below these the points are taken as coincident (mm) or collinear (sine of
// the angle between A and B, or between X and R).
constexpr double coincident_mm = 1e-6;
constexpr double parallel_sine = 1e-9;

RecipePoint point(std::string landmark) { return {std::move(landmark), "", "", false}; }
RecipePoint midpoint(std::string landmark, std::string first, std::string second) {
  return {std::move(landmark), std::move(first), std::move(second), false};
}
RecipePoint neighbour(std::string landmark) { return {std::move(landmark), "", "", true}; }

std::string point_label(const RecipePoint& p) {
  if (p.first.empty()) return p.landmark;
  if (p.landmark.empty()) return "mid(" + p.first + "," + p.second + ")";
  return p.landmark;
}

// The final rotations Rot+ of the §7.3 summary table (same for both sides,
// ERRATA).
Eigen::Matrix3d pelvis_rotation() { return rotation_about_z(degrees_to_radians(-90.0)); }
Eigen::Matrix3d limb_rotation() { return rotation_about_x(degrees_to_radians(-90.0)); }
Eigen::Matrix3d foot_rotation() {
  return rotation_about_x(degrees_to_radians(-90.0)) * rotation_about_z(degrees_to_radians(-90.0));
}

std::vector<FrameRecipe> make_recipes(Protocol protocol) {
  const bool manual = protocol == Protocol::manual_palpation;
  // Body numbers of the two layouts (Table 4 / Table 6 captions).
  const int rthigh = 2, rshank = 3, rfoot = 4;
  const int rpatella = 5, lthigh = manual ? 5 : 6, lshank = manual ? 6 : 7, lfoot = manual ? 7 : 8, lpatella = 9;

  // §7.3 summary, by Table 4 index:
  //   IPELVI 5 6 9 5 6       RAS LAS MSA RAS LAS
  //   RTHIGH 16 15 23 17 23  RLE RME RAC RMI RAC
  //   RSHANK 30 29 25 31 24  RLM RMM RHF RMI RTT
  //   RFOOT_ 40 38 35 39 35  RVM RFM RCA RSM RCA
  //   LTHIGH 47 48 55 49 55  LME LLE LAC LMI LAC
  //   LSHANK 61 62 57 63 56  LMM LLM LHF LMI LTT
  //   LFOOT_ 70 72 67 71 67  LFM LVM LCA LSM LCA
  // For virtual palpation FH replaces AC in the thigh (ERRATA).
  const auto thigh_top = [&](const std::string& side) { return manual ? neighbour(side + "AC") : point(side + "FH"); };
  const RecipePoint msa = midpoint("MSA", "RPS", "LPS");
  const RecipePoint rmi_thigh = midpoint("RMI", "RME", "RLE"), lmi_thigh = midpoint("LMI", "LME", "LLE");
  const RecipePoint rmi_shank = midpoint("RMI", "RMM", "RLM"), lmi_shank = midpoint("LMI", "LMM", "LLM");

  std::vector<FrameRecipe> recipes;
  recipes.push_back({"IPELVI", "pelvis", 1,
                     {point("RAS"), point("LAS"), msa, point("RAS"), point("LAS")},
                     midpoint("", "RAS", "LAS"), pelvis_rotation()});
  recipes.push_back({"RTHIGH", "right thigh", rthigh,
                     {point("RLE"), point("RME"), thigh_top("R"), rmi_thigh, thigh_top("R")},
                     rmi_thigh, limb_rotation()});
  recipes.push_back({"RSHANK", "right shank", rshank,
                     {point("RLM"), point("RMM"), point("RHF"), rmi_shank, point("RTT")},
                     rmi_shank, limb_rotation()});
  recipes.push_back({"RFOOT_", "right foot", rfoot,
                     {point("RVM"), point("RFM"), point("RCA"), point("RSM"), point("RCA")},
                     point("RCA"), foot_rotation()});
  // Patellae (virtual palpation only; no recipe in the guide). Derived from
  // Table 7: RP1 and RP2 are symmetric about the origin in the x = 0 plane
  // and RP3 is on the +y axis.
  const auto patella = [&](const std::string& side, const std::string& description, int body) {
    const RecipePoint middle = midpoint("", side + "P1", side + "P2");
    return FrameRecipe{side + "PATEL", description, body,
                       {point(side + "P1"), point(side + "P2"), point(side + "P3"), middle, point(side + "P3")},
                       middle, limb_rotation()};
  };
  if (!manual) recipes.push_back(patella("R", "right patella", rpatella));
  recipes.push_back({"LTHIGH", "left thigh", lthigh,
                     {point("LME"), point("LLE"), thigh_top("L"), lmi_thigh, thigh_top("L")},
                     lmi_thigh, limb_rotation()});
  recipes.push_back({"LSHANK", "left shank", lshank,
                     {point("LMM"), point("LLM"), point("LHF"), lmi_shank, point("LTT")},
                     lmi_shank, limb_rotation()});
  recipes.push_back({"LFOOT_", "left foot", lfoot,
                     {point("LFM"), point("LVM"), point("LCA"), point("LSM"), point("LCA")},
                     point("LCA"), foot_rotation()});
  if (!manual) recipes.push_back(patella("L", "left patella", lpatella));
  return recipes;
}

std::string segment_label(const FrameRecipe& recipe) {
  return recipe.description + " (" + recipe.segment + ", body " + std::to_string(recipe.body) + ")";
}

// The position of a recipe point in the table.
Eigen::Vector3d locate(const LandmarkTable& table, const FrameRecipe& recipe, const RecipePoint& p) {
  const auto find = [&](const std::string& name, bool neighbour_row) {
    try {
      return find_landmark(table, name, recipe.body, neighbour_row);
    } catch (const InputError& error) {
      throw InputError(segment_label(recipe) + ": " + error.what());
    }
  };
  if (!p.landmark.empty()) {
    if (const LandmarkRow* row = find(p.landmark, p.neighbour)) return row->position;
  }
  if (p.first.empty()) {
    throw InputError(segment_label(recipe) + ": landmark " + p.landmark +
                     (p.neighbour ? " (status 2, the neighbouring segment's point)" : "") + " is missing from body " +
                     std::to_string(recipe.body));
  }
  const LandmarkRow* a = find(p.first, false);
  const LandmarkRow* b = find(p.second, false);
  if (a == nullptr || b == nullptr) {
    std::string missing = a == nullptr ? p.first : "";
    if (b == nullptr) missing += (missing.empty() ? "" : " and ") + p.second;
    throw InputError(segment_label(recipe) + ": landmark " + missing + " is missing from body " +
                     std::to_string(recipe.body) + " (needed for " + point_label(p) +
                     (p.landmark.empty() ? "" : " = mid(" + p.first + "," + p.second + ")") + ")");
  }
  return 0.5 * (a->position + b->position);
}

Eigen::Vector3d unit(const Eigen::Vector3d& v, double minimum, const std::string& what) {
  const double length = v.norm();
  if (!(length > minimum)) throw InputError(what);
  return v / length;
}

}  // namespace

std::string_view protocol_name(Protocol protocol) {
  return protocol == Protocol::virtual_palpation ? "virtual" : "manual";
}

const std::vector<FrameRecipe>& frame_recipes(Protocol protocol) {
  static const std::vector<FrameRecipe> virtual_recipes = make_recipes(Protocol::virtual_palpation);
  static const std::vector<FrameRecipe> manual_recipes = make_recipes(Protocol::manual_palpation);
  return protocol == Protocol::virtual_palpation ? virtual_recipes : manual_recipes;
}

Eigen::Matrix3d anatomical_rotation(const std::array<Eigen::Vector3d, 5>& p, const Eigen::Matrix3d& final_rotation,
                                    const std::string& context) {
  // Eq. 10
  const Eigen::Vector3d a = unit(p[1] - p[0], coincident_mm, context + ": P1 and P2 coincide (Eq. 10)");
  const Eigen::Vector3d b = unit(p[2] - p[1], coincident_mm, context + ": P2 and P3 coincide (Eq. 10)");
  const Eigen::Vector3d x = unit(a.cross(b), parallel_sine, context + ": P1, P2, P3 are collinear (Eq. 10)");
  // Eq. 11
  const Eigen::Vector3d r = unit(p[4] - p[3], coincident_mm, context + ": P4 and P5 coincide (Eq. 11)");
  const Eigen::Vector3d y =
      unit(x.cross(r), parallel_sine, context + ": P5 - P4 is normal to the plane of P1, P2, P3 (Eq. 11)");
  const Eigen::Vector3d z = x.cross(y);
  // Eq. 12, then the final alignment of the §7.3 table.
  Eigen::Matrix3d rot15;
  rot15.col(0) = x;
  rot15.col(1) = y;
  rot15.col(2) = z;
  return rot15 * final_rotation;
}

AnatomicalFrame anatomical_frame(const LandmarkTable& table, const FrameRecipe& recipe) {
  std::array<Eigen::Vector3d, 5> points;
  std::string names;
  for (std::size_t i = 0; i < 5; ++i) {
    points[i] = locate(table, recipe, recipe.points[i]);
    names += (i == 0 ? "" : ", ") + std::string("P") + std::to_string(i + 1) + "=" + point_label(recipe.points[i]);
  }
  AnatomicalFrame frame;
  frame.segment = recipe.segment;
  frame.description = recipe.description;
  frame.body = recipe.body;
  frame.anatomical_to_table.rotation =
      anatomical_rotation(points, recipe.final_rotation, segment_label(recipe) + " [" + names + "]");
  frame.anatomical_to_table.translation = locate(table, recipe, recipe.origin);
  return frame;
}

std::vector<AnatomicalFrame> anatomical_frames(const LandmarkTable& table, Protocol protocol) {
  std::vector<AnatomicalFrame> frames;
  for (const FrameRecipe& recipe : frame_recipes(protocol)) frames.push_back(anatomical_frame(table, recipe));
  return frames;
}

Protocol infer_protocol(const LandmarkTable& table) {
  const std::vector<int> bodies = table_bodies(table);
  const int largest = bodies.empty() ? 0 : bodies.back();
  std::string patella;
  for (const LandmarkRow& row : table.rows) {
    const std::string_view code = std::string_view(row.name).substr(std::min<std::size_t>(1, row.name.size()));
    if (code == "PA" || code == "PM" || code == "PL" || code == "P1" || code == "P2" || code == "P3" ||
        code == "P4") {
      patella = row.name;
      break;
    }
  }
  const bool virtual_layout = largest > 7 || !patella.empty();
  if (!table.has_status && virtual_layout) return Protocol::virtual_palpation;
  if (table.has_status && !virtual_layout && largest <= 7) return Protocol::manual_palpation;
  std::string why;
  if (table.has_status) {
    why = "it has an S column (manual palpation, Table 4) but " +
          (largest > 7 ? "body " + std::to_string(largest) : "patella landmark " + patella) +
          " (virtual palpation, Table 6)";
  } else {
    why = "it has no S column (virtual palpation, Table 6) but only bodies 1-" + std::to_string(largest) +
          " and no patella landmark (manual palpation, Table 4)";
  }
  throw InputError("cannot tell the palpation protocol from the table's layout: " + why +
                   "; give --protocol virtual or --protocol manual");
}

}  // namespace vakhum
