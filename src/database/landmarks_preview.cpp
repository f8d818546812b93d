// The preview of a landmarks entry (database/landmarks_preview.h): guide chapter VII.
#include "vakhum/database/landmarks_preview.h"

#include <nlohmann/json.hpp>

#include "vakhum/database/subject_inputs.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/landmarks/anatomical_frame_json.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/full_skeleton.h"

namespace vakhum {
namespace {

using json = nlohmann::ordered_json;

json point_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

template <class T>
json optional_json(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

}  // namespace

LandmarksPreviewInputs landmarks_preview_inputs(const Catalog& catalog, const CatalogEntry& entry) {
  if (entry.kind != "landmarks") {
    throw InputError(entry.path + ": not a landmark table (its kind is " + entry.kind + ")");
  }
  LandmarksPreviewInputs inputs{entry, {}};
  if (!entry.facts.subject) return inputs;
  // The subject's bone models in the table's CT frame: its side's, its dataset's.
  for (CatalogEntry& mesh : subject_bone_meshes(catalog, *entry.facts.subject, {"medium", "small", "full"})) {
    if (entry.facts.side && mesh.facts.side && *mesh.facts.side != *entry.facts.side) continue;
    if (entry.facts.dataset && in_upper_dataset(*entry_bone(mesh)) != (*entry.facts.dataset == 1)) continue;
    inputs.meshes.push_back(std::move(mesh));
  }
  return inputs;
}

std::string landmarks_preview_json(const std::filesystem::path& root, const LandmarksPreviewInputs& inputs) {
  const CatalogEntry& entry = inputs.landmarks;
  const LandmarkTable table = read_landmark_table(entry_input(root, entry));
  const Protocol protocol = [&] {
    try {
      return infer_protocol(table);
    } catch (const InputError& error) {
      throw InputError(entry.path + ": " + error.what());
    }
  }();
  json points = json::array();
  for (const LandmarkRow& row : table.rows) {
    points.push_back({{"number", row.number},
                      {"name", row.name},
                      {"body", row.body},
                      {"status", row.status == no_status ? json(nullptr) : json(row.status)},
                      {"position", point_json(row.position)}});
  }
  json frames = json::array();
  json not_computed = json::array();
  for (const FrameRecipe& recipe : frame_recipes(protocol)) {
    try {
      frames.push_back(anatomical_frame_json(anatomical_frame(table, recipe)));
    } catch (const InputError& error) {
      not_computed.push_back({{"segment", recipe.segment}, {"description", recipe.description}, {"why", error.what()}});
    }
  }
  const bool virtual_palpation = protocol == Protocol::virtual_palpation;
  json meshes = json::array();
  for (const CatalogEntry& mesh : virtual_palpation ? inputs.meshes : std::vector<CatalogEntry>{}) {
    meshes.push_back({{"id", mesh.id},
                      {"path", mesh.path},
                      {"bone", optional_json(mesh.facts.bone)},
                      {"side", optional_json(mesh.facts.side)},
                      {"resolution", optional_json(mesh.facts.resolution)}});
  }
  return json{{"file", entry.path},
              {"subject", optional_json(entry.facts.subject)},
              {"side", optional_json(entry.facts.side)},
              {"dataset", optional_json(entry.facts.dataset)},
              {"protocol", protocol_name(protocol)},
              {"frame", virtual_palpation ? "ct" : "technical"},
              {"units", "mm"},
              {"points", points},
              {"frames", frames},
              {"not_computed", not_computed},
              {"meshes", meshes}}
      .dump();
}

}  // namespace vakhum
