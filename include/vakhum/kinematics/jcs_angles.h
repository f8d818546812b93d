#pragma once
// The joint coordinate system (JCS) of Grood & Suntay, rotation order z-x-y
// (ERRATA "Reference frames"; VAKHUM D3.2 Annex I), and the clinical names
// and signs of its three angles. The convention vakhum uses throughout
// (docs/joint-angles.md):
//
//   R_rel = R_proximal^T R_distal = Rz(a) Rx(b) Ry(c)
//     a about the proximal anatomical frame's z (the flexion axis),
//     b about the floating axis x',
//     c about the distal anatomical frame's y (its long axis);
//   scipy: Rotation.from_matrix(R_rel).as_euler('ZXY') == [a, b, c].
//
// Clinical angles, positive names:
//   flexion    hip +a (flexion), knee -a (flexion), ankle +a (dorsiflexion)
//   adduction  right +b, left -b   (adduction / varus / inversion)
//   rotation   right +c, left -c   (internal rotation)
// The anatomical frames are not mirrored on the left (x anterior, y up,
// z right on both sides), so the left side's b and c change sign.
//
// E. S. Grood, W. J. Suntay, "A joint coordinate system for the clinical
// description of three-dimensional motions: application to the knee",
// J. Biomech. Eng. 105 (1983) 136-144.

#include <Eigen/Core>
#include <string_view>

namespace vakhum {

enum class Side { right, left };
enum class Joint { hip, knee, ankle };

/// "right" / "left"; "hip" / "knee" / "ankle".
std::string_view side_name(Side side);
std::string_view joint_name(Joint joint);

/// The three JCS angles of a relative rotation, radians: R = Rz(a) Rx(b) Ry(c).
struct JcsRotation {
  double a = 0.0;  ///< about the proximal z, in (-pi, pi]
  double b = 0.0;  ///< about the floating axis, in [-pi/2, pi/2]
  double c = 0.0;  ///< about the distal y, in (-pi, pi]
};

/// The floating axis is undefined when |cos b| falls below this (b within
/// about 0.0006 deg of +-90 deg: the proximal z and the distal y parallel).
inline constexpr double jcs_gimbal_cosine = 1e-5;

/// Decomposes a proper rotation matrix. Throws InputError ("gimbal lock ...")
/// when cos b < jcs_gimbal_cosine: there a and c are not separable.
JcsRotation jcs_decompose(const Eigen::Matrix3d& relative_rotation);

/// Clinical angles, degrees.
struct ClinicalAngles {
  double flexion = 0.0;    ///< flexion + (ankle: dorsiflexion +)
  double adduction = 0.0;  ///< adduction + (knee varus +, ankle inversion +)
  double rotation = 0.0;   ///< internal rotation +
};

/// The JCS angles of `joint` on `side` under the sign table above.
ClinicalAngles clinical_angles(Joint joint, Side side, const JcsRotation& jcs);

}  // namespace vakhum
