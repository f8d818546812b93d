#pragma once
// Slices of a Volume in any plane: axial, frontal (coronal), sagittal or
// oblique, interpolated trilinearly across the non-uniform slice positions
// (guide Figure 1: "the frontal slice has been interpolated from the stack of
// horizontal slices"), optionally as a thick slab (maximum or mean).
//
// Image axes: u runs along the image columns (left to right), v along the
// rows (top to bottom), the plane normal is u x v. For the standard planes,
// with the volume axes X (row direction), Y (column direction), Z (normal):
//   axial    u = X, v = Y   (seen from the feet, as a CT slice is displayed)
//   frontal  u = X, v = -Z  (head up, the patient's right on the left)
//   sagittal u = Y, v = -Z  (head up, anterior on the left)

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "vakhum/imaging/volume.h"

namespace vakhum {

struct SlicePlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< a point of the plane, CT frame, mm
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();      ///< unit, along the image columns
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();      ///< unit, along the image rows, orthogonal to u
  Eigen::Vector3d normal() const { return u.cross(v); }
};

enum class PlaneKind { axial, frontal, sagittal };

/// "axial", "frontal" (or "coronal"), "sagittal"; InputError (io/parse_error.h) otherwise.
PlaneKind parse_plane_kind(const std::string& name);

/// The standard plane at coordinate `at` (mm, CT frame) along the volume axis it
/// is normal to: Z for axial, Y for frontal, X for sagittal.
SlicePlane standard_plane(const Volume& volume, PlaneKind kind, double at);

/// The coordinate along that axis of the volume's centre (the default `at`).
double centre_coordinate(const Volume& volume, PlaneKind kind);

/// The plane through `point` normal to `normal`. v is the projection of -Z (head
/// up) onto the plane, or of Y where the plane is nearly axial; u = v x normal.
/// Throws InputError (io/parse_error.h) for a zero normal.
SlicePlane oblique_plane(const Volume& volume, const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

/// The plane through three points, normal (b - a) x (c - a); InputError (io/parse_error.h) if collinear.
SlicePlane plane_through(const Volume& volume, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c);

enum class SlabMode { mip, mean };

struct ResliceOptions {
  double pixel = 0.0;  ///< output pixel size, mm; 0: the finer in-plane spacing of the volume
  double slab = 0.0;   ///< slab thickness along the normal, mm; 0: a thin slice
  SlabMode slab_mode = SlabMode::mip;
};

/// A resliced image in HU, with its place in the CT frame.
struct SliceImage {
  std::size_t width = 0;   ///< columns
  std::size_t height = 0;  ///< rows
  double pixel = 1.0;      ///< mm
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< CT-frame centre of pixel (0, 0)
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  std::vector<float> hu;  ///< width * height, row-major; outside_hu outside the volume

  /// CT-frame centre of pixel (column, row).
  Eigen::Vector3d position(double column, double row) const { return origin + u * (column * pixel) + v * (row * pixel); }
};

/// The largest image reslice() makes, in pixels (a guard against a tiny --pixel).
inline constexpr std::size_t max_slice_pixels = std::size_t{1} << 26;

/// Samples `volume` on `plane` over the rectangle that holds the volume's
/// projection onto the plane, every `options.pixel` mm. Throws InputError if
/// the plane misses the volume or the image would exceed max_slice_pixels,
/// InputError (io/parse_error.h) for a non-positive pixel or negative slab.
SliceImage reslice(const Volume& volume, const SlicePlane& plane, const ResliceOptions& options = {});

}  // namespace vakhum
