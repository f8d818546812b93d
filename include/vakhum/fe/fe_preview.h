#pragma once
// The browser preview of an FE mesh (guide chapter IV): its boundary
// surface (fe/fe_boundary_faces.h: the faces only one element has; each
// quad split into two triangles along its 0-2 diagonal) as glTF binary
// (surface/mesh_glb.h: positions in metres, decimated when large), every
// triangle in the colour of its element (fe/fe_colours.h: by E, by
// material or by quality, as `vakhum fe render` colours its picture).
//
// The scene's extras carry what the colours mean, for the page's colour bar
// (three.js: gltf.scene.userData.vakhum_legend):
//   "vakhum_legend": {"quantity": "E" | "material" | "quality",
//                     "unit": "MPa" (E and material) or "" (quality),
//                     "min", "max": the range of the bar (E: the smallest
//                               and largest E of the mesh's materials, MPa),
//                     "colormap": "viridis" | "tableau10",
//                     "stops": the bar's sRGB colours "#rrggbb" from min to
//                              max, evenly spaced (viridis),
//                     "materials": [{"id", "E", "colour": "#rrggbb"}] by
//                              increasing E (discrete material colours only)}
// (no legend for a mesh without materials coloured by material: all one
// bone colour), and "vakhum_fe": {"elements", "nodes", "materials",
// "boundary_faces"}.

#include <cstddef>
#include <string>

#include "vakhum/fe/fe_colours.h"
#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

struct FePreviewOptions {
  FeColouring colouring = FeColouring::modulus;
  std::size_t max_triangles = 200000;  ///< mesh_glb's: decimate beyond this many triangles
  std::string name = "fe mesh";        ///< the glTF scene's and mesh's name
};

/// The .glb bytes. Throws InputError (io/parse_error.h) for a mesh without
/// solid elements (hexa8, tetra4), or coloured by E without materials.
std::string fe_preview_glb(const FeMesh& mesh, const FePreviewOptions& options = {});

}  // namespace vakhum
