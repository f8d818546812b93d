// BONEMAT material mapping (guide chapter IV §2).
//
// Zannoni C, Mantovani R, Viceconti M (1998) Material properties assignment
//   to finite element models of bone structures: a new method. Med Eng Phys
//   20:735-740 (v1).
// Taddei F, Pancanti A, Viceconti M (2004) An improved method for the
//   automatic mapping of computed tomography numbers onto finite element
//   models. Med Eng Phys 26:61-69 (v2, the integration on the parametric
//   cell, the gap binning).
// Helgason B et al. (2008) A modified method for assigning material
//   properties to FE models of bones. Med Eng Phys 30:444-453 (v3).
#include "vakhum/fe/bonemat.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "vakhum/fe/element_geometry.h"
#include "vakhum/io/parallel.h"
#include "vakhum/imaging/volume_sampler.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

std::string bonemat_method_name(BonematMethod method) {
  switch (method) {
    case BonematMethod::v1_hu_average: return "v1";
    case BonematMethod::v2_hu_integration: return "v2";
    case BonematMethod::v3_modulus_integration: return "v3";
  }
  return "v2";
}

namespace {

// An element's corners and its map from the parametric cell.
struct ElementShape {
  bool hexa = true;
  Hexa8Corners hexa_corners{};
  Tetra4Corners tetra_corners{};

  Eigen::Vector3d point(const Eigen::Vector3d& rst) const {
    if (hexa) return hexa8_point(hexa_corners, rst);
    const auto& x = tetra_corners;
    return x[0] + rst.x() * (x[1] - x[0]) + rst.y() * (x[2] - x[0]) + rst.z() * (x[3] - x[0]);
  }
  Eigen::Matrix3d jacobian(const Eigen::Vector3d& rst) const {
    if (hexa) return hexa8_jacobian(hexa_corners, rst);
    const auto& x = tetra_corners;
    Eigen::Matrix3d j;
    j << x[1] - x[0], x[2] - x[0], x[3] - x[0];
    return j;
  }
  // Is the parametric point in the cell (boundary included, to `tolerance`)?
  bool in_cell(const Eigen::Vector3d& rst, double tolerance) const {
    if (rst.minCoeff() < -tolerance) return false;
    return hexa ? rst.maxCoeff() <= 1 + tolerance : rst.sum() <= 1 + tolerance;
  }
  std::size_t corner_count() const { return hexa ? 8 : 4; }
  const Eigen::Vector3d& corner(std::size_t k) const { return hexa ? hexa_corners[k] : tetra_corners[k]; }
};

ElementShape element_shape(const FeMesh& mesh, const FeElement& element) {
  ElementShape shape;
  if (element.type == ElementType::hexa8) {
    for (std::size_t k = 0; k < 8; ++k) shape.hexa_corners[k] = mesh.nodes[element.nodes[k]];
  } else if (element.type == ElementType::tetra4) {
    shape.hexa = false;
    for (std::size_t k = 0; k < 4; ++k) shape.tetra_corners[k] = mesh.nodes[element.nodes[k]];
  } else {
    throw InputError("element " + std::to_string(element.id) + ": " + std::string(element_type_name(element.type)) +
                     ": BONEMAT mapping handles hexa8 and tetra4 elements");
  }
  return shape;
}

// The midpoints of the n^3 sub-cells of [0,1]^3 (Taddei et al. 2004), for a
// tetrahedron those with r + s + t < 1: sum (2i+1)/2n over three indices is
// never exactly 1, so no midpoint lies on the face.
std::vector<Eigen::Vector3d> integration_points(std::size_t n, bool hexa) {
  std::vector<Eigen::Vector3d> points;
  const double step = 1.0 / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d rst((static_cast<double>(i) + 0.5) * step, (static_cast<double>(j) + 0.5) * step,
                                  (static_cast<double>(k) + 0.5) * step);
        if (hexa || rst.sum() < 1) points.push_back(rst);
      }
    }
  }
  return points;
}

// What the integration of one element gives.
struct ElementSamples {
  double hu = 0;       // sum HU |det J| / sum |det J|
  double modulus = 0;  // the same for E (v3 only)
  std::size_t outside = 0;
};

// Stage 1 of v2 and v3: integrate HU (and E, for v3) over the element.
// `modulus_of_hu` is empty unless v3: E of every int16 HU, -32768 first.
ElementSamples integrate(const ElementShape& shape, const std::vector<Eigen::Vector3d>& points,
                         const VolumeSampler& sampler, const Volume& ct, const std::vector<double>& modulus_of_hu,
                         std::size_t& slice_hint, std::int64_t element_id) {
  const bool with_modulus = !modulus_of_hu.empty();
  const double air_modulus = with_modulus ? modulus_of_hu[static_cast<std::size_t>(outside_hu + 32768)] : 0.0;
  double weight_sum = 0, hu_sum = 0, modulus_sum = 0;
  ElementSamples result;
  TrilinearCell cell;
  for (const auto& rst : points) {
    const double weight = std::abs(shape.jacobian(rst).determinant());
    const Eigen::Vector3d index = sampler.continuous_index(shape.point(rst));
    double hu = outside_hu, modulus = air_modulus;
    if (sampler.cell_at_index(index.x(), index.y(), index.z(), slice_hint, cell)) {
      hu = 0;
      modulus = 0;
      for (std::size_t c = 0; c < 8; ++c) {
        const std::int16_t voxel = ct.voxels[cell.voxels[c]];
        hu += cell.weights[c] * voxel;
        if (with_modulus) modulus += cell.weights[c] * modulus_of_hu[static_cast<std::size_t>(voxel + 32768)];
      }
    } else {
      ++result.outside;
    }
    weight_sum += weight;
    hu_sum += hu * weight;
    modulus_sum += modulus * weight;
  }
  if (!(weight_sum > 0)) throw InputError("element " + std::to_string(element_id) + ": zero volume");
  result.hu = hu_sum / weight_sum;
  result.modulus = modulus_sum / weight_sum;
  return result;
}

// The parametric coordinates of `p` by Newton's method on x(r,s,t) = p
// (exact in one step for an affine element); nullopt when it does not converge.
std::optional<Eigen::Vector3d> parametric(const ElementShape& shape, const Eigen::Vector3d& p, double size) {
  Eigen::Vector3d rst(0.25, 0.25, 0.25);
  if (shape.hexa) rst.setConstant(0.5);
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Eigen::Vector3d residual = shape.point(rst) - p;
    if (residual.norm() <= 1e-10 * size) return rst;
    rst -= shape.jacobian(rst).partialPivLu().solve(residual);
    if (!rst.allFinite() || rst.cwiseAbs().maxCoeff() > 10) return std::nullopt;  // far outside
  }
  return std::nullopt;
}

// v1: the mean HU of the voxel centres inside the element; without any, the
// plain mean of the 8 voxels around its centroid (py_bonemat_abaqus's rule
// for a tetrahedron inside one voxel cell), air outside the CT.
double voxel_average(const ElementShape& shape, const VolumeSampler& sampler, const Volume& ct,
                     std::size_t& slice_hint) {
  // The element's box in (column, row, offset) index space.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < shape.corner_count(); ++k) {
    const Eigen::Vector3d index = sampler.continuous_index(shape.corner(k));
    low = low.cwiseMin(index);
    high = high.cwiseMax(index);
    centroid += shape.corner(k);
  }
  centroid /= static_cast<double>(shape.corner_count());
  double size = 0;
  for (std::size_t k = 0; k < shape.corner_count(); ++k) size = std::max(size, (shape.corner(k) - centroid).norm());

  const auto first = [](double value) { return static_cast<std::size_t>(std::max(0.0, std::ceil(value - 1e-9))); };
  const auto last = [](double value, std::size_t count) {
    return std::min(static_cast<double>(count) - 1, std::floor(value + 1e-9));
  };
  const auto& offsets = ct.slice_offsets;
  const auto slice_begin = static_cast<std::size_t>(
      std::lower_bound(offsets.begin(), offsets.end(), low.z() - 1e-9) - offsets.begin());
  const auto slice_end = static_cast<std::size_t>(
      std::upper_bound(offsets.begin(), offsets.end(), high.z() + 1e-9) - offsets.begin());
  const double last_column = last(high.x(), ct.columns), last_row = last(high.y(), ct.rows);
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t slice = slice_begin; slice < slice_end; ++slice) {
    for (std::size_t row = first(low.y()); static_cast<double>(row) <= last_row; ++row) {
      for (std::size_t column = first(low.x()); static_cast<double>(column) <= last_column; ++column) {
        const Eigen::Vector3d p =
            voxel_position(ct, static_cast<double>(column), static_cast<double>(row), slice);
        const auto rst = parametric(shape, p, size);
        if (rst && shape.in_cell(*rst, 1e-9)) {
          sum += ct.voxels[voxel_index(ct, column, row, slice)];
          ++count;
        }
      }
    }
  }
  if (count > 0) return sum / static_cast<double>(count);

  const Eigen::Vector3d index = sampler.continuous_index(centroid);
  TrilinearCell cell;
  if (!sampler.cell_at_index(index.x(), index.y(), index.z(), slice_hint, cell)) return outside_hu;
  for (const std::size_t voxel : cell.voxels) sum += ct.voxels[voxel];
  return sum / 8.0;
}

void check_options(const BonematOptions& options) {
  check_bone_density_relations(options.relations, "BONEMAT parameters");
  if (options.steps < 1) throw InputError("BONEMAT parameters: expected integration steps >= 1, found 0");
  if (!(options.gap >= 0) || !std::isfinite(options.gap)) {
    throw InputError("BONEMAT parameters: expected a gap >= 0 MPa, found " + std::to_string(options.gap));
  }
  if (!(options.min_modulus > 0)) {
    throw InputError("BONEMAT parameters: expected a minimum modulus > 0 MPa, found " +
                     std::to_string(options.min_modulus));
  }
  if (!(options.poisson_ratio > -1 && options.poisson_ratio < 0.5)) {
    throw InputError("BONEMAT parameters: expected a Poisson's ratio in (-1, 0.5), found " +
                     std::to_string(options.poisson_ratio));
  }
}

}  // namespace

BonematResult map_materials(const FeMesh& mesh, const Volume& ct, const BonematOptions& options,
                            const std::function<void(std::size_t, std::size_t)>& progress) {
  check_options(options);
  check_fe_mesh(mesh, "BONEMAT mesh");
  check_volume(ct, "BONEMAT CT");
  const std::size_t count = mesh.elements.size();
  // 1. Each element's shape, checked before any work.
  std::vector<ElementShape> shapes;
  shapes.reserve(count);
  for (const auto& element : mesh.elements) {
    shapes.push_back(element_shape(mesh, element));
    if (!shapes.back().hexa && options.steps < 2) {
      throw InputError("element " + std::to_string(element.id) +
                       ": with 1 integration step no sub-cell midpoint lies inside a tetrahedron; use 2 or more");
    }
  }
  const auto hexa_points = integration_points(options.steps, true);
  const auto tetra_points = integration_points(options.steps, false);

  // 2. v3 converts voxels to E: once per int16 value, not per sample.
  std::vector<double> modulus_of_hu;
  if (options.method == BonematMethod::v3_modulus_integration) {
    modulus_of_hu.resize(65536);
    for (std::size_t v = 0; v < modulus_of_hu.size(); ++v) {
      modulus_of_hu[v] = modulus_from_hu(options.relations, static_cast<double>(v) - 32768);
    }
  }

  // 3. The HU, density and E of every element, in parallel; each thread
  // keeps its slice hint, so the samples of one element cost O(1) each.
  BonematResult result;
  result.hu.resize(count);
  result.density.resize(count);
  result.modulus.resize(count);
  std::vector<std::size_t> outside(count, 0);
  const VolumeSampler sampler(ct);
  const std::size_t threads = options.threads == 0 ? default_thread_count() : options.threads;
  std::vector<std::size_t> hints(threads, 0);
  parallel_for(
      count, threads,
      [&](std::size_t e, std::size_t thread) {
        const ElementShape& shape = shapes[e];
        const auto& points = shape.hexa ? hexa_points : tetra_points;
        const ElementSamples samples =
            integrate(shape, points, sampler, ct, modulus_of_hu, hints[thread], mesh.elements[e].id);
        outside[e] = samples.outside;
        double hu = samples.hu;
        if (options.method == BonematMethod::v1_hu_average) hu = voxel_average(shape, sampler, ct, hints[thread]);
        result.hu[e] = hu;
        result.density[e] = density_from_hu(options.relations, hu);
        result.modulus[e] = options.method == BonematMethod::v3_modulus_integration
                                ? samples.modulus
                                : modulus_from_density(options.relations, result.density[e]);
      },
      progress);
  for (std::size_t e = 0; e < count; ++e) {
    result.samples += shapes[e].hexa ? hexa_points.size() : tetra_points.size();
    result.samples_outside += outside[e];
    if (outside[e] > 0) ++result.elements_outside;
  }

  // 4. Group into materials, the stiffest first.
  result.binning = bin_materials(result.modulus, result.density, options.gap, options.grouping, options.max_materials);
  result.mesh = mesh;
  result.mesh.materials.clear();
  for (std::size_t g = 0; g < result.binning.groups.size(); ++g) {
    MaterialGroup& group = result.binning.groups[g];
    group.modulus = std::max(group.modulus, options.min_modulus);  // air would be ~1e-12 MPa
    FeMaterial material;
    material.id = static_cast<std::int64_t>(g + 1);
    material.youngs_modulus = group.modulus;
    material.poisson_ratio = options.poisson_ratio;
    material.density = group.density;
    material.name = "bonemat_" + std::to_string(g + 1);
    result.mesh.materials.push_back(material);
  }
  for (std::size_t e = 0; e < count; ++e) {
    result.mesh.elements[e].material = static_cast<std::int64_t>(result.binning.group_of[e] + 1);
  }
  return result;
}

}  // namespace vakhum
