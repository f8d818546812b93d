#pragma once
// The measures of bone surface models (guide chapter III) as JSON, as
// `vakhum mesh info --json` and `vakhum mesh distance --json` print them and
// the Python module returns them (vakhum.mesh_info, vakhum.mesh_distance):
// one list of keys for both.
//
// mesh_summary_json (mesh_summary, mesh_summary.h; `mesh info --quick`):
//   vertices, facets, bounding_box {min, max} (mm; null for an empty mesh),
//   area_mm2, volume_mm3 (|signed|), signed_volume_mm3.
// mesh_report_json (check_mesh, mesh_checks.h): the keys of
//   mesh_summary_json and unused_vertices, normals ("outward",
//   "inward", or "undefined" for an open surface or a zero volume),
//   components, boundary_edges, non_manifold_edges, non_manifold_vertices,
//   degenerate_facets, degenerate_ratio, duplicate_facets, misoriented_edges,
//   self_intersections, self_intersections_capped, closed, manifold,
//   consistently_oriented, watertight.
// surface_distance_json (surface_distance, mesh_distance.h): a_to_b and
//   b_to_a {max_mm, mean_mm, rms_mm, max_at [x, y, z], samples, area_mm2},
//   hausdorff_mm, mean_mm, rms_mm.
#include <nlohmann/json.hpp>

#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"
#include "vakhum/surface/mesh_summary.h"

namespace vakhum {

nlohmann::json mesh_summary_json(const MeshSummary& summary);

nlohmann::json mesh_report_json(const MeshReport& report, const MeshCheckOptions& options);

nlohmann::json surface_distance_json(const SurfaceDistance& distance);

}  // namespace vakhum
