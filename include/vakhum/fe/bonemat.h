#pragma once
// BONEMAT: the material properties of a finite-element mesh from the CT it
// was built on (guide chapter IV §2). Each element gets a CT number, from it
// a density and a Young's modulus (fe/bone_density.h); the moduli are then
// grouped into materials (fe/material_binning.h).
//
// Methods (Zannoni et al. 1998, Med Eng Phys 20:735; Taddei et al. 2004,
// Med Eng Phys 26:61; Helgason et al. 2008, Med Eng Phys 30:444):
//   v1  HU averaged: the mean HU of the voxel centres inside the element
//       (the parametric cell, boundary included); an element holding no voxel
//       centre takes the plain mean of the 8 voxels around its centroid;
//   v2  HU integrated: sum HU(x_i) |det J_i| / sum |det J_i| over the
//       midpoints x_i of the n^3 sub-cells of the parametric cell (hexa8:
//       r, s, t = 1/2n, 3/2n, ...; tetra4: those with r + s + t < 1), HU
//       trilinear in the voxels; then rho and E once;
//   v3  E integrated: as v2, but each sample converts the 8 voxels around it
//       to E first and interpolates E trilinearly. The density is still
//       rho(integrated HU), as in BONEMAT.
//
// Outside the CT (beyond the centres of the outer voxels) a sample reads the
// HU of air, outside_hu (imaging/volume.h), in every method. BONEMAT adds a
// raw 0 there, neither HU nor E, and py_bonemat_abaqus refuses the mesh; air
// is what surrounds a scanned bone, and it makes an element that leaves the
// CT soft rather than stiff. The result counts the samples and elements
// outside so that the caller can warn.
//
// Node coordinates must be in the CT frame (mm): no pose is applied.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "vakhum/fe/bone_density.h"
#include "vakhum/fe/fe_mesh.h"
#include "vakhum/fe/material_binning.h"
#include "vakhum/imaging/volume.h"

namespace vakhum {

enum class BonematMethod { v1_hu_average, v2_hu_integration, v3_modulus_integration };

/// "v1", "v2", "v3".
std::string bonemat_method_name(BonematMethod method);

struct BonematOptions {
  BoneDensityRelations relations;                          ///< HU -> rho -> E
  BonematMethod method = BonematMethod::v2_hu_integration;  ///< BONEMAT's default
  std::size_t steps = 4;                                   ///< n, sub-cells per parametric axis (v2, v3)
  double gap = 1.0;                                        ///< MPa (BONEMAT 2006; 0: a material per distinct E)
  GroupDensity grouping = GroupDensity::mean;              ///< the density of a material
  std::size_t max_materials = 0;                           ///< at most this many materials; 0: no limit
  double min_modulus = 1e-6;                               ///< MPa, the least E of a material (py_bonemat's minVal)
  double poisson_ratio = 0.3;                              ///< nu of every material (hard-coded in BONEMAT)
  std::size_t threads = 0;                                 ///< 0: all cores
};

struct BonematResult {
  /// The input mesh, elements in their order, each with the material of its
  /// group; the materials are the groups, id 1 the stiffest, E at least
  /// min_modulus.
  FeMesh mesh;
  std::vector<double> hu;        ///< #elements: the element's HU (v1 mean, v2 and v3 integral)
  std::vector<double> density;   ///< #elements: rho(hu), g/cm^3
  std::vector<double> modulus;   ///< #elements: E before grouping, MPa
  MaterialBinning binning;       ///< the groups (E at least min_modulus): the frequency table
  std::size_t samples = 0;           ///< CT samples taken (v2, v3 integration points; v1 the same grid, counted)
  std::size_t samples_outside = 0;   ///< of which outside the CT
  std::size_t elements_outside = 0;  ///< elements with at least one sample outside

  double outside_fraction() const {
    return samples == 0 ? 0.0 : static_cast<double>(samples_outside) / static_cast<double>(samples);
  }
};

/// Maps materials onto `mesh` (hexa8 and tetra4 elements) from `ct`.
/// `progress` (done, total) follows the elements. Throws InputError naming
/// the element for another element type or a degenerate element, and for
/// options out of range (steps 0, gap < 0, min_modulus <= 0, nu outside
/// (-1, 0.5)).
BonematResult map_materials(const FeMesh& mesh, const Volume& ct, const BonematOptions& options,
                            const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace vakhum
