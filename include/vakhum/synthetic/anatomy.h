#pragma once
// The synthetic subject's anatomy (issue 9): both legs and the pelvis of an
// adult standing upright, as smooth signed-distance shapes, with every
// landmark of the guide's Table 6 (and Table 4's IS2, IPY) defined on them,
// so that the anatomical frames of §7.3 are known exactly.
//
// Frame: the standing global frame of the kinematics (ERRATA, "Reference
// frames"): y up, x anterior, z to the right, mm; the ground is y =
// ground_height, the hip centres at z = +-85. The left side is the mirror
// image of the right (z -> -z). Dimensions: femur 430 mm (head top to
// condyles), head radius 23 mm, tibia 390 mm (plateau to malleolus),
// inter-ASIS 244 mm, foot 236 mm from the heel to the metatarsal heads.
//
// Joint spaces are 4-7 mm, as cartilage leaves them on CT, so that each bone
// is its own connected component above a bone threshold. What each landmark
// acronym means is GUESSED from the VAKHUM landmark report's usual names
// (docs/synthetic-subject.md lists them).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/kinematics/jcs_angles.h"

namespace vakhum::synthetic {

// Side is kinematics/jcs_angles.h's: right, left.

/// "R" / "L": the landmark prefix.
char side_letter(Side side);

/// The bones of the subject, each on both sides.
enum class Bone { hemipelvis, femur, patella, tibia, fibula, talus, calcaneus, forefoot };
inline constexpr std::array<Bone, 8> all_bones = {Bone::hemipelvis, Bone::femur,  Bone::patella,   Bone::tibia,
                                                  Bone::fibula,     Bone::talus,  Bone::calcaneus, Bone::forefoot};

/// The file-name word of a bone, one that skeleton/bone_names.h recognises:
/// iliac, femur, patella, tibia, fibula, talus, calcaneus, forefoot.
std::string_view bone_word(Bone bone);

/// The name of a bone's models and meshes in the files: "femur_r", "iliac_l".
std::string bone_model_name(Bone bone, Side side);

/// A bone model's bone and side from its name (bone_model_name's inverse);
/// nullopt for any other name.
struct BoneModelId {
  Bone bone;
  Side side;
};
std::optional<BoneModelId> bone_model_of(std::string_view name);

/// Signed distance to a bone's outer surface, mm, negative inside; `p` in
/// the standing global frame.
double bone_distance(Bone bone, Side side, const Eigen::Vector3d& p);

/// A point well inside a bone (in its trabecular or marrow space): the seed
/// that picks the bone's surface among an isosurface's components.
Eigen::Vector3d interior_point(Bone bone, Side side);

/// A box that holds the bone (its surface and inside), with 2 mm to spare.
Eigen::AlignedBox3d bone_box(Bone bone, Side side);

/// What lies under a bone's surface at a point (for the CT's HU):
struct BoneTissue {
  double cortical_thickness = 1.5;  ///< mm: thick along the diaphyses, thin at the ends
  double epiphysis = 1.0;           ///< 0 in the middle of a diaphysis, 1 in the epiphyses and short bones
};
BoneTissue bone_tissue(Bone bone, Side side, const Eigen::Vector3d& p);

/// Signed distance to the skin, mm (pelvis, thighs, shanks and feet).
double body_distance(const Eigen::Vector3d& p);

/// The height of the ground in the standing posture, mm.
inline constexpr double ground_height = -10.0;

/// Every landmark of Table 6 on both sides (RAS ... RP4, LAS ... LP4), the
/// femoral heads' centres as RFH/LFH and the acetabula's as RAC/LAC (the
/// same points), and the midline IS2 and IPY of Table 4; standing global
/// frame, mm. `scale` scales the whole subject about the origin (the second
/// morphology of vakhum_pgd_register).
std::map<std::string, Eigen::Vector3d, std::less<>> standing_landmarks(double scale = 1.0);

/// Where a foot touches the ground in the standing posture: under the
/// calcaneus and under the metatarsal heads, on y = ground_height.
struct FootContacts {
  Eigen::Vector3d heel;
  Eigen::Vector3d toe;
};
FootContacts foot_contacts(Side side, double scale = 1.0);

/// An aluminium fiducial ball on a pin screwed into a bone (guide chapter
/// II, "Important note 2").
struct FiducialBall {
  std::string name;          ///< e.g. "RFE1": side, bone, number
  Bone bone = Bone::femur;
  Side side = Side::right;
  Eigen::Vector3d centre;    ///< standing global frame, mm
  double radius = 2.5;       ///< mm
  Eigen::Vector3d pin_base;  ///< where the pin enters the bone, mm
};

/// The balls: three on each distal femur and two on each proximal tibia (the
/// knee region both CT datasets cover), one on each iliac crest and one on
/// each calcaneus (seen by one dataset only).
const std::vector<FiducialBall>& fiducials();

}  // namespace vakhum::synthetic
