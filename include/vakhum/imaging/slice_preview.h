#pragma once
// The website's CT slice preview (guide chapter II, Figure 1: a slice of the
// stacked sequences with "a 3D femoral bone model together with the
// original image data source"): one standard plane of the Volume resliced
// (imaging/reslice.h, trilinear across the true slice positions), windowed
// (imaging/window_level.h) and encoded as PNG in memory
// (imaging/png_writer.h), with the sections of the overlay meshes drawn in
// their overlay colours (imaging/slice_overlay.h; the meshes are in the CT
// frame, §3.2). The same pixels as `vakhum ct slice --plane KIND --at MM
// --window W --overlay ...` writes.
//
// The sliders' ranges come from slice_range: the coordinate `at` of a
// standard plane runs along the volume axis it is normal to (Z for axial, Y
// for frontal, X for sagittal; reslice.h's standard_plane), from the first
// voxel centre to the last.

#include <optional>
#include <string>
#include <vector>

#include "vakhum/imaging/reslice.h"
#include "vakhum/imaging/volume.h"
#include "vakhum/imaging/window_level.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct SlicePreviewOptions {
  PlaneKind plane = PlaneKind::axial;
  std::optional<double> at;  ///< mm along the plane's axis; none: the volume's centre (centre_coordinate)
  Window window = parse_window("bone");
  double pixel = 0.0;  ///< mm; 0: the finer in-plane spacing (reslice's default)
};

/// A mesh whose section is drawn, by name (the contour's label).
struct SliceOverlayMesh {
  std::string name;
  const TriMesh* mesh = nullptr;
};

/// The PNG bytes: 8-bit grey without overlays, RGB with them (the index-th
/// overlay in overlay_colour(index)). Throws InputError when the plane
/// misses the volume (reslice).
std::string slice_preview_png(const Volume& volume, const SlicePreviewOptions& options,
                              const std::vector<SliceOverlayMesh>& overlays = {});

/// Where a standard plane can be: `at` from min to max (mm, CT frame), the
/// voxel step along that axis (the smallest slice step for axial: the 1 mm
/// sequences of unevenly stacked datasets, Table 1), and the centre.
struct SliceRange {
  double min = 0, max = 0, step = 1, centre = 0;
};
SliceRange slice_range(const Volume& volume, PlaneKind kind);

}  // namespace vakhum
