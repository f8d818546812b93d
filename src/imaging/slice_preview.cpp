// CT slice previews: reslice, window, contours, PNG (guide Figure 1).
#include "vakhum/imaging/slice_preview.h"

#include <algorithm>

#include "vakhum/imaging/png_writer.h"
#include "vakhum/imaging/slice_overlay.h"

namespace vakhum {

std::string slice_preview_png(const Volume& volume, const SlicePreviewOptions& options,
                              const std::vector<SliceOverlayMesh>& overlays) {
  const double at = options.at ? *options.at : centre_coordinate(volume, options.plane);
  const SliceImage image = reslice(volume, standard_plane(volume, options.plane, at), {options.pixel, 0.0, SlabMode::mip});
  const std::vector<std::uint8_t> grey = apply_window(image.hu, options.window);
  if (overlays.empty()) return png_grey8(image.width, image.height, grey);
  std::vector<SliceContour> contours;
  for (std::size_t i = 0; i < overlays.size(); ++i) {
    auto found = slice_contours(image, *overlays[i].mesh, overlays[i].name, overlay_colour(i));
    contours.insert(contours.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
  }
  return png_rgb8(image.width, image.height, draw_contours(image.width, image.height, grey, contours));
}

SliceRange slice_range(const Volume& volume, PlaneKind kind) {
  const int axis = kind == PlaneKind::axial ? 2 : kind == PlaneKind::frontal ? 1 : 0;
  const Eigen::Vector3d direction = volume.direction.col(axis);
  const double first = voxel_position(volume, 0, 0, 0).dot(direction);
  const double last = voxel_position(volume, static_cast<double>(volume.columns - 1), static_cast<double>(volume.rows - 1),
                                     volume.slices - 1)
                          .dot(direction);
  SliceRange range;
  range.min = std::min(first, last);
  range.max = std::max(first, last);
  range.centre = centre_coordinate(volume, kind);
  if (axis == 0) range.step = volume.column_spacing;
  if (axis == 1) range.step = volume.row_spacing;
  if (axis == 2) {
    range.step = volume.slices > 1 ? volume.slice_offsets.back() : 1.0;
    for (std::size_t k = 1; k < volume.slices; ++k) {
      range.step = std::min(range.step, volume.slice_offsets[k] - volume.slice_offsets[k - 1]);
    }
  }
  return range;
}

}  // namespace vakhum
