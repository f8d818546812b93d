#pragma once
// isosurface: the surface where a CT volume crosses a threshold, by marching
// cubes (Lorensen & Cline 1987, "Marching cubes: a high resolution 3D
// surface construction algorithm", SIGGRAPH '87, Computer Graphics 21(4)),
// in the CT frame so that the bone model overlays the images (guide §3.2).
//
// Cells. The cubes join the centres of 2 x 2 x 2 neighbouring voxels, at
// their true positions: origin, direction, column and row spacing, and the
// slice_offsets, which may be uneven (a 1 mm sequence next to a 3 mm one,
// Table 1). A voxel is inside when its HU >= threshold. A crossing edge
// gets one vertex (welded: the cubes around the edge share it), placed by
// linear interpolation of the HU along the edge, as in the 1987 paper; it is
// kept at least 0.001 of the edge from either voxel centre, so that a voxel
// exactly at the threshold gives no coincident vertices.
//
// Closed. The volume is padded with one voxel of air (outside_hu) on every
// side, one spacing out (the neighbouring step, for slices), so a bone cut
// by the edge of the field of view is capped there.
//
// Consistent case table. The 1987 table triangulates an ambiguous face
// (inside corners on one diagonal, outside on the other) one way in a cube
// and the other way in its neighbour, which leaves holes (Dürst 1988,
// "Letters: additional reference to marching cubes", Computer Graphics
// 22(2)). Here every face is decided by one rule, the same for both cubes
// that share it: the inside corners are kept apart (Montani, Scateni &
// Scopigno 1994, "A modified look-up table for implicit disambiguation of
// marching cubes", The Visual Computer 10(6)). The 256 cases are derived
// from that rule when first needed, not typed in: the contour segments of
// the six faces are chained into closed loops, each loop is triangulated
// as a disc by a minimum-length triangulation that never draws a diagonal
// between two vertices of the same face (so no edge is used by more than
// two facets). The result is closed, 2-manifold and consistently oriented
// for any volume: every facet edge on a cube face is shared with exactly
// the neighbouring cube, every other one lies inside its cube.
//
// Orientation. Facets are counter-clockwise seen from the lower HU: the
// normals point out of the bone (positive enclosed volume, mesh_checks.h),
// on a mirrored grid (direction of determinant -1) too.
//
// Speed. One pass over the slices, in slabs of 16 cell layers run in
// parallel (io/parallel.h); per slice a row of inside flags with
// the first and last inside voxel of each row, so that rows far from the
// surface are skipped (the row trimming of Schroeder, Maynard & Geveci
// 2015, "Flying edges: a high-performance scalable isocontouring
// algorithm", IEEE LDAV). Vertices are numbered in one order whatever the
// thread count, so the output is the same bytes on every run.

#include <cstddef>
#include <functional>

#include "vakhum/imaging/volume.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct IsosurfaceOptions {
  std::size_t threads = 0;  ///< parallel_for threads; 0: all cores
  /// Called now and then with (slabs done, slabs in all), from one thread at a time.
  std::function<void(std::size_t, std::size_t)> progress = {};
};

/// The isosurface of `volume` at `threshold` HU, in the CT frame (mm).
/// Throws InputError (io/parse_error.h) if the threshold is not above the
/// air padding (outside_hu) or the volume is inconsistent (check_volume).
/// A volume with no voxel inside gives an empty mesh.
TriMesh isosurface(const Volume& volume, double threshold, const IsosurfaceOptions& options = {});

}  // namespace vakhum
