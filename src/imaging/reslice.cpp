// Multiplanar reformatting (guide Figure 1) with trilinear interpolation
// across non-uniform slices, and thick-slab maximum/mean projection.
#include "vakhum/imaging/reslice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "vakhum/io/parallel.h"
#include "vakhum/imaging/volume_sampler.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

PlaneKind parse_plane_kind(const std::string& name) {
  if (name == "axial") return PlaneKind::axial;
  if (name == "frontal" || name == "coronal") return PlaneKind::frontal;
  if (name == "sagittal") return PlaneKind::sagittal;
  throw InputError("plane '" + name + "': expected axial, frontal, coronal or sagittal");
}

static int axis_of(PlaneKind kind) { return kind == PlaneKind::axial ? 2 : kind == PlaneKind::frontal ? 1 : 0; }

SlicePlane standard_plane(const Volume& volume, PlaneKind kind, double at) {
  const Eigen::Vector3d x = volume.direction.col(0), y = volume.direction.col(1), z = volume.direction.col(2);
  SlicePlane plane;
  plane.point = volume.direction.col(axis_of(kind)) * at;
  if (kind == PlaneKind::axial) {
    plane.u = x;
    plane.v = y;
  } else if (kind == PlaneKind::frontal) {
    plane.u = x;
    plane.v = -z;
  } else {
    plane.u = y;
    plane.v = -z;
  }
  return plane;
}

double centre_coordinate(const Volume& volume, PlaneKind kind) {
  const Eigen::Vector3d centre =
      0.5 * (voxel_position(volume, 0, 0, 0) +
             voxel_position(volume, static_cast<double>(volume.columns - 1), static_cast<double>(volume.rows - 1),
                            volume.slices - 1));
  return centre.dot(volume.direction.col(axis_of(kind)));
}

SlicePlane oblique_plane(const Volume& volume, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  if (!(normal.norm() > 1e-12) || !normal.allFinite()) throw InputError("plane normal is zero");
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d z = volume.direction.col(2);
  const Eigen::Vector3d up = std::abs(n.dot(z)) > 0.9 ? Eigen::Vector3d(volume.direction.col(1)) : Eigen::Vector3d(-z);
  SlicePlane plane;
  plane.point = point;
  plane.v = (up - n * up.dot(n)).normalized();
  plane.u = plane.v.cross(n);
  return plane;
}

SlicePlane plane_through(const Volume& volume, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (!(n.norm() > 1e-9 * std::max(1.0, (b - a).squaredNorm()))) throw InputError("the three points are collinear");
  return oblique_plane(volume, a, n);
}

SliceImage reslice(const Volume& volume, const SlicePlane& plane, const ResliceOptions& options) {
  const double pixel = options.pixel == 0 ? std::min(volume.column_spacing, volume.row_spacing) : options.pixel;
  if (!(pixel > 0) || !std::isfinite(pixel)) throw InputError("pixel size must be positive");
  if (!(options.slab >= 0) || !std::isfinite(options.slab)) throw InputError("slab thickness must be >= 0");
  const Eigen::Vector3d n = plane.normal();

  // 1. The rectangle of the plane that holds the volume's projection.
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min, d_min = u_min, d_max = -u_min;
  double v_min = u_min, v_max = -u_min;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p = voxel_position(volume, (corner & 1) ? static_cast<double>(volume.columns - 1) : 0.0,
                                             (corner & 2) ? static_cast<double>(volume.rows - 1) : 0.0,
                                             (corner & 4) ? volume.slices - 1 : 0) - plane.point;
    u_min = std::min(u_min, p.dot(plane.u));
    u_max = std::max(u_max, p.dot(plane.u));
    v_min = std::min(v_min, p.dot(plane.v));
    v_max = std::max(v_max, p.dot(plane.v));
    d_min = std::min(d_min, p.dot(n));
    d_max = std::max(d_max, p.dot(n));
  }
  const double half_slab = 0.5 * options.slab;
  if (d_min > half_slab + 1e-6 || d_max < -half_slab - 1e-6) {
    throw InputError("the slice plane does not cross the volume (it lies " +
                     std::to_string(d_min > 0 ? d_min : -d_max) + " mm outside)");
  }
  const double columns = std::floor((u_max - u_min) / pixel + 1e-9) + 1;
  const double rows = std::floor((v_max - v_min) / pixel + 1e-9) + 1;
  if (columns * rows > static_cast<double>(max_slice_pixels)) {
    throw InputError("a slice of " + std::to_string(static_cast<long long>(columns)) + " x " +
                     std::to_string(static_cast<long long>(rows)) + " pixels is too large: use a larger pixel size");
  }
  SliceImage image;
  image.width = static_cast<std::size_t>(columns);
  image.height = static_cast<std::size_t>(rows);
  image.pixel = pixel;
  image.u = plane.u;
  image.v = plane.v;
  image.origin = plane.point + plane.u * u_min + plane.v * v_min;
  image.hu.resize(image.width * image.height);

  // 2. Sample: continuous indices are affine in (column, row), so each row is a
  // start and a step; slab layers are offsets along the normal.
  const VolumeSampler sampler(volume);
  const std::size_t layers = options.slab > 0 ? static_cast<std::size_t>(std::floor(options.slab / pixel)) + 1 : 1;
  const Eigen::Vector3d start = sampler.continuous_index(image.origin);
  const Eigen::Vector3d du = sampler.continuous_index(image.origin + plane.u * pixel) - start;
  const Eigen::Vector3d dv = sampler.continuous_index(image.origin + plane.v * pixel) - start;
  const Eigen::Vector3d dn = sampler.continuous_index(image.origin + n) - start;
  const bool mean = options.slab_mode == SlabMode::mean;
  parallel_for(image.height, 0, [&](std::size_t row, std::size_t) {
    float* out = image.hu.data() + row * image.width;
    std::vector<std::uint32_t> inside(mean && layers > 1 ? image.width : 0, 0);  // samples summed, for the mean
    std::vector<float> layer_values(layers > 1 ? image.width : 0);
    for (std::size_t layer = 0; layer < layers; ++layer) {
      const double t = (static_cast<double>(layer) - 0.5 * static_cast<double>(layers - 1)) * pixel;
      const Eigen::Vector3d row_start = start + dv * static_cast<double>(row) + dn * t;
      float* values = layer == 0 ? out : layer_values.data();
      sampler.sample_line(row_start, du, image.width, values);
      for (std::size_t column = 0; column < image.width; ++column) {
        const float value = values[column];
        if (layer != 0 && !std::isnan(value)) {
          out[column] = std::isnan(out[column]) ? value : mean ? out[column] + value : std::max(out[column], value);
        }
        if (!inside.empty() && !std::isnan(value)) ++inside[column];
      }
    }
    for (std::size_t column = 0; column < image.width; ++column) {
      if (std::isnan(out[column])) {
        out[column] = outside_hu;
      } else if (!inside.empty()) {
        out[column] /= static_cast<float>(inside[column]);
      }
    }
  });
  return image;
}

}  // namespace vakhum
