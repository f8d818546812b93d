#pragma once
// A picture of a finite-element mesh: the guide's "TIFF image of each mesh"
// (chapter IV). The outer faces of the solid elements are drawn flat-shaded
// with their element edges, in an orthographic view, coloured by material,
// by Young's modulus or by element quality, with a colour bar and a title.
//
// Software rendering (a z-buffer rasteriser, supersampled 2 x 2), so that it
// runs on any machine, headless, and gives the same pixels everywhere.
//
// Views assume the CT frame (DICOM LPS: +x to the patient's left, +y
// posterior, +z cranial), in which the guide's bones and meshes are:
//   front   seen from anterior, the patient's left on the picture's right
//   back    seen from posterior
//   right   seen from the patient's right ("side" is the same)
//   left    seen from the patient's left
//   top     seen from above, anterior up
//   bottom  seen from below, anterior up
//   iso     from anterior, right and above (30 degrees up, 40 degrees round)

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/fe/fe_colours.h"
#include "vakhum/fe/fe_mesh.h"
#include "vakhum/imaging/rgb_image.h"

namespace vakhum {

enum class FeView { front, back, right, left, top, bottom, iso };
/// The view of a name: "front", "back", "right", "side", "left", "top",
/// "bottom", "iso"; nullopt for any other.
std::optional<FeView> fe_view_from_name(std::string_view name);

struct FeRenderOptions {
  FeView view = FeView::front;
  FeColouring colouring = FeColouring::material;
  std::size_t width = 1200;   ///< px
  std::size_t height = 1000;  ///< px
  std::string title;          ///< first line above the picture (the file, the level)
  std::string subtitle;       ///< second line (the counts); empty: nodes, elements and materials of the mesh
};

/// The picture. Throws InputError if the mesh has no solid element to draw,
/// or if `modulus` colouring is asked of a mesh without materials.
RgbImage render_fe_mesh(const FeMesh& mesh, const FeRenderOptions& options);

}  // namespace vakhum
