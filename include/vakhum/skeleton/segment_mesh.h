#pragma once
// The "seg" geometry of the simulations: an anatomical segment of §6.1
// drawn from its landmarks, as the guide's Figure 7 draws the right thigh.

#include "vakhum/kinematics/anatomical_segment.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

/// Default radius of the ball drawn round each landmark, mm.
inline constexpr double segment_landmark_radius = 6.0;

/// A closed mesh for a segment: the convex hull of small octahedra (radius
/// `landmark_radius`, mm) centred on its landmarks, so that two or three
/// landmarks still make a solid and each landmark shows as a corner.
/// Vertices in the landmarks' frame and unit (mm). InputError naming
/// `segment` if the set is empty.
/// @param[in] landmarks  the segment's landmarks (e.g. reference_posture, Eq. 1)
TriMesh segment_mesh(const LandmarkSet& landmarks, std::string_view segment,
                     double landmark_radius = segment_landmark_radius);

}  // namespace vakhum
