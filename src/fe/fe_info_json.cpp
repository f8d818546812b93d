// The FE mesh measures as JSON (fe_info_json.h).
#include "vakhum/fe/fe_info_json.h"

#include <Eigen/Geometry>
#include <map>
#include <string>

namespace vakhum {

nlohmann::json fe_quality_json(const FeQuality& q) {
  nlohmann::json out = {{"hexa8_elements", q.hexa8_elements},
                        {"scaled_jacobian_min", q.scaled_jacobian_min},
                        {"scaled_jacobian_p1", q.scaled_jacobian_p1},
                        {"scaled_jacobian_mean", q.scaled_jacobian_mean},
                        {"inverted_elements", q.inverted_elements},
                        {"boundary_faces", q.boundary_faces}};
  if (q.surface) {
    out["surface_volume"] = q.surface->surface_volume;
    out["volume_ratio"] = q.surface->volume_ratio;
    out["hausdorff"] = q.surface->hausdorff;
    out["rms"] = q.surface->rms;
    out["mean_distance"] = q.surface->mean;
    out["distance_samples"] = q.surface->samples;
  }
  return out;
}

nlohmann::json fe_info_json(const FeMesh& mesh, const FeQuality& quality) {
  std::map<std::string, std::size_t> types;
  for (const FeElement& e : mesh.elements) ++types[std::string(element_type_name(e.type))];
  Eigen::AlignedBox3d box;
  for (const auto& p : mesh.nodes) box.extend(p);
  nlohmann::json out = {{"nodes", mesh.nodes.size()},  {"elements", mesh.elements.size()},
                        {"element_types", types},      {"materials", mesh.materials.size()},
                        {"bounding_box", nullptr},     {"volume", quality.volume},
                        {"quality", fe_quality_json(quality)}};
  if (!box.isEmpty()) {
    out["bounding_box"] = {{"min", {box.min().x(), box.min().y(), box.min().z()}},
                           {"max", {box.max().x(), box.max().y(), box.max().z()}}};
  }
  return out;
}

nlohmann::json material_groups_json(const std::vector<MaterialGroup>& groups) {
  nlohmann::json out = nlohmann::json::array();
  for (const MaterialGroup& g : groups) out.push_back({{"E", g.modulus}, {"density", g.density}, {"elements", g.elements}});
  return out;
}

}  // namespace vakhum
