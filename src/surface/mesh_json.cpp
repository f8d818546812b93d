// The surface measures as JSON (mesh_json.h).
#include "vakhum/surface/mesh_json.h"

#include <cmath>

namespace vakhum {
namespace {

nlohmann::json xyz(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

nlohmann::json one_sided_json(const OneSidedDistance& s) {
  return {{"max_mm", s.max}, {"mean_mm", s.mean},         {"rms_mm", s.rms},
          {"max_at", xyz(s.max_at)}, {"samples", s.sample_count}, {"area_mm2", s.area}};
}

// What the sign of a closed surface's volume says of its normals.
const char* normals_direction(const MeshReport& report) {
  if (!report.closed() || report.signed_volume == 0.0) return "undefined";
  return report.signed_volume > 0.0 ? "outward" : "inward";
}

}  // namespace

nlohmann::json mesh_summary_json(const MeshSummary& s) {
  nlohmann::json out = {{"vertices", s.vertex_count},
                        {"facets", s.triangle_count},
                        {"bounding_box", nullptr},
                        {"area_mm2", s.area},
                        {"volume_mm3", std::abs(s.signed_volume)},
                        {"signed_volume_mm3", s.signed_volume}};
  if (!s.bounding_box.isEmpty()) {
    out["bounding_box"] = {{"min", xyz(s.bounding_box.min())}, {"max", xyz(s.bounding_box.max())}};
  }
  return out;
}

nlohmann::json mesh_report_json(const MeshReport& r, const MeshCheckOptions& options) {
  nlohmann::json out = mesh_summary_json(
      MeshSummary{r.vertex_count, r.triangle_count, r.bounding_box, r.area, r.signed_volume});
  out.update({{"unused_vertices", r.unused_vertex_count},
              {"normals", normals_direction(r)},
              {"components", r.component_count},
              {"boundary_edges", r.boundary_edge_count},
              {"non_manifold_edges", r.non_manifold_edge_count},
              {"non_manifold_vertices", r.non_manifold_vertex_count},
              {"degenerate_facets", r.degenerate_triangle_count},
              {"degenerate_ratio", options.degenerate_ratio},
              {"duplicate_facets", r.duplicate_triangle_count},
              {"misoriented_edges", r.misoriented_edge_count},
              {"self_intersections", r.self_intersection_count},
              {"self_intersections_capped", r.self_intersections_capped},
              {"closed", r.closed()},
              {"manifold", r.manifold()},
              {"consistently_oriented", r.consistently_oriented()},
              {"watertight", r.watertight()}});
  return out;
}

nlohmann::json surface_distance_json(const SurfaceDistance& d) {
  return {{"a_to_b", one_sided_json(d.a_to_b)},
          {"b_to_a", one_sided_json(d.b_to_a)},
          {"hausdorff_mm", d.hausdorff},
          {"mean_mm", d.mean},
          {"rms_mm", d.rms}};
}

}  // namespace vakhum
