#pragma once
// The measures of an FE mesh (guide chapter IV; fe_quality, mesh_quality.h)
// as JSON, as `vakhum fe info --json` (and `fe mesh --json`'s "quality")
// print them and vakhum.fe_info returns them in Python: one list of keys.
//
// fe_quality_json: hexa8_elements, scaled_jacobian_min, scaled_jacobian_p1,
//   scaled_jacobian_mean, inverted_elements, boundary_faces; with a surface
//   also surface_volume, volume_ratio, hausdorff, rms, mean_distance (mm),
//   distance_samples.
// fe_info_json: nodes, elements, element_types {name: count}, materials,
//   bounding_box {min, max} (mm; null without nodes), volume (mm^3), quality.
// material_groups_json: the BONEMAT groups (material_binning.h), stiffest
//   first, as `fe map --json`'s "materials" and BonematResult.materials in
//   Python: [{E (MPa), density (g/cm^3), elements}].
#include <nlohmann/json.hpp>
#include <vector>

#include "vakhum/fe/fe_mesh.h"
#include "vakhum/fe/material_binning.h"
#include "vakhum/fe/mesh_quality.h"

namespace vakhum {

nlohmann::json fe_quality_json(const FeQuality& quality);

/// `quality` is fe_quality(mesh, ...).
nlohmann::json fe_info_json(const FeMesh& mesh, const FeQuality& quality);

nlohmann::json material_groups_json(const std::vector<MaterialGroup>& groups);

}  // namespace vakhum
