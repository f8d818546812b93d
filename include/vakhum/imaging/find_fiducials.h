#pragma once
// The aluminium fiducial balls of a CT dataset, with sub-voxel centres in
// the CT frame (guide chapter II, "Important note 2": "all datasets show
// the fiducial landmarks (i.e. aluminium balls) ... either directly
// inserted into the bones or mounted on aluminium pins that were screwed
// into the bones"). Balls seen by both datasets of a subject give the
// alignment C_low->up (chapter V, §5.2; skeleton/fiducial_alignment.h).
//
// Detection: the voxels at or above `min_hu` (aluminium, about 2500 HU, is
// denser than any bone: cortical bone is 1200-1900 HU), grouped into
// 26-connected components.
//
// Centre: a least-squares fit of a partial-volume model to the voxels
// around each component,
//   HU_i = B_i + (H - B_i) F_i(c, r)
// with F_i the fraction of voxel i's box inside the sphere (c, r), H the
// ball's HU and B_i what fills the rest of the voxel: the mean over points
// of the voxel outside the ball of the voxel met just beyond the ball on
// the ray from c through each point. So a ball against bone, in bone or on
// a pin is measured against what is really beside it, not against one
// background value; where that background varies across the voxel, the
// voxel weighs less. The fit is Levenberg-Marquardt (Eigen's) inside
// iteratively reweighted least squares with Huber weights (Huber 1964,
// "Robust estimation of a location parameter"), so the voxels of the pin
// or of a bone edge that the model does not describe weigh less; H has a
// weak prior (ball_hu), and several starting radii are tried. Each voxel's
// box follows the volume's own geometry: column and row spacing, and along
// the normal the true slice positions, 1 mm and 3 mm sequences mixed
// (Table 1); a slice is as thick as the step to its neighbour in its own
// sequence (slice_thickness). Details and measured accuracy: docs/fiducials.md.

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// One ball found in a CT volume.
struct Fiducial {
  std::size_t number = 0;                            ///< from 1: the order found, or the table's n
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< CT frame, mm
  double radius = 0.0;                               ///< fitted radius, mm
  double peak_hu = 0.0;                              ///< the largest voxel value of the ball, HU
  std::size_t voxels = 0;                            ///< voxels at or above min_hu in its component
};

struct FiducialSearch {
  double min_hu = 2000.0;   ///< detection threshold, HU: above cortical bone, below aluminium
  double ball_hu = 2500.0;  ///< the balls' HU (aluminium): a weak prior of the fit
  double min_radius = 1.0;  ///< a fitted radius outside [min_radius, max_radius] mm is not a ball
  double max_radius = 5.0;
  std::size_t threads = 0;  ///< for the scan and the fits (io/parallel.h; 0: all cores)
};

/// A component at or above min_hu that is not taken as a ball, and why.
struct RejectedComponent {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< CT frame, mm, of its voxels
  std::size_t voxels = 0;
  std::string reason;
};

struct FiducialScan {
  std::vector<Fiducial> fiducials;  ///< ordered by slice offset, then row, then column of the centre
  std::vector<RejectedComponent> rejected;
};

/// Finds the balls of `volume` (check_volume's geometry), each fit on its
/// own thread. `progress` (done, total) follows the fits, one per
/// component (the threshold scan takes a few hundredths of a second).
/// Throws InputError when more than 500 000 voxels reach min_hu (a
/// threshold that takes in bone).
FiducialScan find_fiducials(const Volume& volume, const FiducialSearch& search = {},
                            const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The thickness of slice k along the normal, mm, as the stacking leaves it:
/// the step to the neighbour of the same sequence. Where the steps on
/// either side differ (the slice next to a change of sequence), the one
/// that the neighbour beyond repeats; a single slice is 1 mm thick.
double slice_thickness(const Volume& volume, std::size_t slice);

}  // namespace vakhum
