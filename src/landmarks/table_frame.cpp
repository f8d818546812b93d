// The frame of a landmark table, told from its numbers (guide §7.1-7.3).
#include "vakhum/landmarks/table_frame.h"

#include <optional>

#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/landmarks/anatomical_frame.h"

namespace vakhum {
namespace {

constexpr double origin_tolerance_mm = 1.0;   // printed tables round to 0.001 mm
constexpr double axis_tolerance = 0.01;       // about 0.6 degrees
constexpr double centroid_limit_mm = 500.0;  // beyond the femoral head's 411 mm

// The AF origin of a recipe when the table has what it needs.
std::optional<Eigen::Vector3d> recipe_origin(const LandmarkTable& table, const FrameRecipe& recipe) {
  const RecipePoint& p = recipe.origin;
  if (!p.landmark.empty()) {
    if (const LandmarkRow* row = find_landmark(table, p.landmark, recipe.body, p.neighbour)) return row->position;
  }
  if (p.first.empty()) return std::nullopt;
  const LandmarkRow* a = find_landmark(table, p.first, recipe.body);
  const LandmarkRow* b = find_landmark(table, p.second, recipe.body);
  if (a == nullptr || b == nullptr) return std::nullopt;
  return 0.5 * (a->position + b->position);
}

std::string mm_rounded(double value) { return format_rounded(value, 1) + " mm"; }

// Whether one body is in its own AF, and a sentence saying what showed it.
std::optional<std::pair<bool, std::string>> judge_body(const LandmarkTable& table, const FrameRecipe& recipe) {
  const std::string body = "body " + std::to_string(recipe.body) + " (" + recipe.description + ")";
  try {
    const AnatomicalFrame frame = anatomical_frame(table, recipe);
    const double offset = frame.anatomical_to_table.translation.norm();
    const double turn = (frame.anatomical_to_table.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (offset > origin_tolerance_mm) {
      return std::pair{false, body + ": its " + recipe.segment + " anatomical frame (Eq. 10-12) has its origin " +
                                  mm_rounded(offset) + " from the table's origin"};
    }
    if (turn > axis_tolerance) {
      return std::pair{false, body + ": the axes of its " + recipe.segment +
                                  " anatomical frame (Eq. 10-12) are not the table's, an entry of Rot_AF - I is " +
                                  format_rounded(turn, 3)};
    }
    return std::pair{true, std::string()};
  } catch (const InputError&) {
    // Landmarks missing or degenerate: weaker evidence below.
  }
  try {
    if (const std::optional<Eigen::Vector3d> origin = recipe_origin(table, recipe)) {
      if (origin->norm() > origin_tolerance_mm) {
        return std::pair{false, body + ": its " + recipe.segment + " anatomical frame origin lies " +
                                    mm_rounded(origin->norm()) + " from the table's origin"};
      }
      return std::pair{true, std::string()};
    }
  } catch (const InputError&) {
    // An ambiguous table: fall through to the centroid.
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if (table.rows[i].body != recipe.body || is_neighbour_row(table, i)) continue;
    sum += table.rows[i].position;
    ++count;
  }
  if (count == 0) return std::nullopt;
  const double distance = (sum / count).norm();
  if (distance > centroid_limit_mm) {
    return std::pair{false, body + ": the centroid of its landmarks lies " + mm_rounded(distance) +
                                " from the table's origin, farther than any body's landmarks from its own AF origin"};
  }
  return std::nullopt;  // near the origin: no proof either way
}

}  // namespace

LandmarkFrameEvidence landmark_table_frame(const LandmarkTable& table) {
  const Protocol protocol = table.has_status ? Protocol::manual_palpation : Protocol::virtual_palpation;
  LandmarkFrameEvidence evidence;
  std::string bodies;
  for (const FrameRecipe& recipe : frame_recipes(protocol)) {
    const auto judged = judge_body(table, recipe);
    if (!judged) continue;
    if (!judged->first) return {LandmarkFrame::global, judged->second};
    if (!bodies.empty()) bodies += ' ';
    bodies += std::to_string(recipe.body);
  }
  if (bodies.empty()) return {LandmarkFrame::unknown, "no body holds the landmarks of its anatomical frame"};
  return {LandmarkFrame::anatomical, "bodies " + bodies + " each sit in their own anatomical frame, origin within " +
                                         mm_rounded(origin_tolerance_mm) + " of 0 and axes along X Y Z"};
}

void require_landmark_frame(const LandmarkTable& table, LandmarkFrame expected, const std::string& name) {
  const LandmarkFrameEvidence evidence = landmark_table_frame(table);
  if (evidence.frame == LandmarkFrame::unknown || evidence.frame == expected) return;
  if (expected == LandmarkFrame::anatomical) {
    throw InputError(name + ": the table is in one global frame, not in anatomical frames: " + evidence.reason +
                     "; expected each body in its own anatomical frame, as in Table 7 (vakhum landmarks reframe "
                     "makes one from a Table 6)");
  }
  throw InputError(name + ": the table is in anatomical frames, not in one global frame: " + evidence.reason +
                   "; expected the CT global frame of Table 6, the table before reframing");
}

}  // namespace vakhum
