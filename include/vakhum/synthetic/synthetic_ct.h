#pragma once
// The synthetic subject's CT (guide chapter II, Table 1; issue 9): two
// datasets of three sequences each, 1 mm at the joints and 3 mm along the
// diaphyses, the low dataset acquired in its own CT frame.
//
// Tissues (HU, noise-free): air -1000, subcutaneous fat -100 (the outer 8 mm
// under the skin), muscle 40, marrow 25-50 in the diaphyses, trabecular bone
// 150-600 rising toward the epiphyses, cortical bone 1900 along the
// diaphyses down to 1300 at the ends (thickness 5.5 mm at mid-femur, 1.2 mm
// at the ends), fiducial balls of aluminium 2500 on pins of 1400. Each voxel
// near an interface averages samples over its own box (in-plane spacing x
// slice thickness): partial volume; then seeded Gaussian noise is added.
//
// CT frames are DICOM patient coordinates (LPS) of a subject lying supine:
// x toward the patient's left (-z of the standing frame), y posterior (-x),
// z toward the head (+y).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/imaging/volume.h"

namespace vakhum::synthetic {

/// One sequence of Table 1: evenly spaced slices of one thickness.
struct CtSequence {
  int number = 1;            ///< sequence1 ...
  std::string description;   ///< "Iliac bone, hip joint (1 mm)"
  double thickness = 1.0;    ///< slice thickness = spacing, mm
  std::size_t first_slice = 0;  ///< index of its first slice in the dataset's Volume
  std::size_t slice_count = 0;
};

/// One dataset of Table 1, planned: geometry, sequences and frame.
struct CtDatasetPlan {
  int number = 1;                    ///< dataset1 (up) or dataset2 (low)
  std::string name;                  ///< "up" or "low"
  RigidTransform standing_to_ct;     ///< standing global frame -> this dataset's CT frame
  std::size_t columns = 256;         ///< = rows
  double pixel_spacing = 1.6;        ///< mm
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< CT x, y of the image centre, mm
  std::vector<double> slice_z;       ///< CT z of every slice, increasing, mm
  std::vector<CtSequence> sequences; ///< in Table 1 order (sequence1 = the top one)
};

struct SyntheticCtOptions {
  bool full_size = false;       ///< 512^2 at 0.8 mm instead of 256^2 at 1.6 mm
  double noise_hu = 15.0;       ///< sigma of the Gaussian noise; 0 for none
  std::uint64_t seed = 2002;    ///< noise seed
};

/// The rigid C_low->up of the two datasets (the guide's Figure 2): maps the
/// low dataset's CT frame into the up one's. A rotation of 3.0, -1.5 and 2.5
/// degrees about x, y, z and a translation of (18, -26, 45) mm.
RigidTransform low_to_up();

/// The standing frame -> dataset1's CT frame.
RigidTransform standing_to_up_ct();

/// Both datasets (dataset1 up, dataset2 low), each within 1000 mm.
std::vector<CtDatasetPlan> plan_ct_datasets(const SyntheticCtOptions& options);

/// HU of the subject at a point of the standing frame: the tissue model
/// above, without partial volume or noise.
double tissue_hu(const Eigen::Vector3d& standing_point);

/// The dataset as one Volume in its CT frame (slices at their true z; the
/// FrameOfReferenceUID left empty for the writer to set). `progress`, if
/// given, gets (slices done, slices).
Volume synthetic_ct(const CtDatasetPlan& plan, const SyntheticCtOptions& options,
                    const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The segmentation's first step for the bone models (guide chapter II,
/// "Important note 2": the fiducials "do not appear on the 3D models"):
/// every voxel within 2 mm of a ball or of a pin's part outside the bones
/// becomes muscle, so that a bone threshold finds the bones alone. `ct` is
/// synthetic_ct(plan)'s: axes along the CT frame's (direction identity).
void erase_fiducials(Volume& ct, const CtDatasetPlan& plan);

}  // namespace vakhum::synthetic
