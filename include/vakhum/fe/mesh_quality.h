#pragma once
// fe_quality: the figures by which a solid mesh of a bone is judged
// (issue 10 §1): element shape (Verdict's scaled Jacobian,
// element_quality.h), validity, volume, and, given the bone's surface, how
// closely the mesh's outer faces follow it.
//
// Boundary distance sampling. Each outer face (fe_boundary_faces.h) is
// sampled at the centres of an n x n grid of its parameter square (a quad,
// bilinear) or of the n^2 congruent sub-triangles' centroids (a triangle),
// n = 4, each sample weighted by the area it stands for (|dx/du x dx/dv|
// / n^2 on a quad); its corners are samples too, of weight 0 (they count
// for the maximum only). Distances are exact point-to-surface distances
// (AabbTree closest_point). With weights w_k and distances d_k:
//   hausdorff = max_k d_k  (one-sided: from the mesh boundary to the surface)
//   rms       = sqrt(sum w_k d_k^2 / sum w_k)
//   mean      = sum w_k d_k / sum w_k

#include <cstddef>
#include <optional>

#include "vakhum/fe/fe_mesh.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct FeQuality {
  std::size_t elements = 0;        ///< all elements
  std::size_t hexa8_elements = 0;  ///< the elements the scaled Jacobian is taken over
  std::size_t tetra4_elements = 0;
  std::size_t other_elements = 0;  ///< of types left out of volume and faces
  /// Scaled Jacobian of the hexa8 elements (1 is a cuboid): the smallest,
  /// the 1st percentile (the value 1 % of the elements are below, nearest
  /// rank), the mean. 0 when there is no hexa8.
  double scaled_jacobian_min = 0;
  double scaled_jacobian_p1 = 0;
  double scaled_jacobian_mean = 0;
  /// Elements with det J <= 0 at a corner (hexa8) or a volume <= 0 (tetra4).
  std::size_t inverted_elements = 0;
  double volume = 0;  ///< mm^3, the sum of hexa8_volume and tetra4_volume
  std::size_t boundary_faces = 0;

  /// With a surface only.
  struct SurfaceFit {
    double surface_volume = 0;  ///< mm^3, signed (divergence theorem), positive for outward facets
    double volume_ratio = 0;    ///< volume / surface_volume
    double hausdorff = 0;       ///< mm, from the mesh boundary to the surface (see top of file)
    double rms = 0;             ///< mm
    double mean = 0;            ///< mm
    std::size_t samples = 0;
  };
  std::optional<SurfaceFit> surface;
};

/// The quality of `mesh`, and its fit to `surface` when one is given.
/// Throws InputError (check_fe_mesh) for a mesh whose indices are not valid,
/// and InputError (check_tri_mesh) for a bad surface.
FeQuality fe_quality(const FeMesh& mesh, const TriMesh* surface = nullptr);

}  // namespace vakhum
