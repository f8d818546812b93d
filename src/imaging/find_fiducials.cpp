// Fiducial balls in a CT volume: threshold, 26-connected components, and a
// robust partial-volume sphere fit per component (see the header).
#include "vakhum/imaging/find_fiducials.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <tuple>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "vakhum/geometry/median.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// Sub-samples of a voxel box on the sphere's edge: at most this far apart, mm.
constexpr double subsample_step = 0.2;
// Re-weighting rounds (each a Levenberg-Marquardt fit with the weights and
// backgrounds of the round before).
constexpr int fit_rounds = 6;
// A round that moves the centre and the radius less than this ends the fit, mm.
constexpr double settled_mm = 1e-3;
// Huber's constant, in robust standard deviations of the residuals, and the
// least standard deviation assumed (CT noise is some 10-20 HU).
constexpr double huber_k = 1.345;
constexpr double min_sigma_hu = 10.0;
// The prior on the ball's HU: a standard deviation, HU. Weak (it weighs as
// one voxel's noise at this distance from FiducialSearch::ball_hu), it
// only matters where a ball smaller than its voxels leaves H and r traded
// against each other (a tiny ball of huge HU fills a voxel alike).
constexpr double ball_hu_deviation = 300.0;
// The most voxels at or above the threshold: a few hundred balls of 5 mm.
constexpr std::size_t max_candidates = 500000;

bool equal_steps(double a, double b) { return std::abs(a - b) <= 1e-3 * std::max(a, b); }

// The volume's geometry in its own axes ("local" mm: column * column spacing,
// row * row spacing, slice offset), where every voxel is a box.
struct Grid {
  const Volume& volume;
  std::vector<double> thickness;  // per slice

  explicit Grid(const Volume& v) : volume(v), thickness(v.slices) {
    for (std::size_t k = 0; k < v.slices; ++k) thickness[k] = slice_thickness(v, k);
  }
  Eigen::Vector3d centre(std::size_t i, std::size_t j, std::size_t k) const {
    return {static_cast<double>(i) * volume.column_spacing, static_cast<double>(j) * volume.row_spacing,
            volume.slice_offsets[k]};
  }
  Eigen::Vector3d size(std::size_t k) const { return {volume.column_spacing, volume.row_spacing, thickness[k]}; }
  double hu(std::size_t i, std::size_t j, std::size_t k) const { return volume.voxels[voxel_index(volume, i, j, k)]; }
  // The slice whose centre is nearest `offset`.
  std::size_t nearest_slice(double offset) const {
    const auto& z = volume.slice_offsets;
    const auto above = std::lower_bound(z.begin(), z.end(), offset);
    if (above == z.begin()) return 0;
    if (above == z.end()) return z.size() - 1;
    const auto below = above - 1;
    return static_cast<std::size_t>((offset - *below <= *above - offset ? below : above) - z.begin());
  }
  static std::size_t nearest(double coordinate, double spacing, std::size_t count) {
    const double index = std::round(coordinate / spacing);
    return static_cast<std::size_t>(std::clamp(index, 0.0, static_cast<double>(count - 1)));
  }
  // The HU of the voxel nearest a local point (clamped to the volume).
  double hu_near(const Eigen::Vector3d& local) const {
    return hu(nearest(local.x(), volume.column_spacing, volume.columns),
              nearest(local.y(), volume.row_spacing, volume.rows), nearest_slice(local.z()));
  }
};

// One 26-connected component of the voxels at or above the threshold.
struct Component {
  std::size_t voxels = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();       // of local voxel centres
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();  // of (HU - min_hu + 1) * centre
  double weight = 0.0;
  double peak = -1e9;
  std::size_t lo[3] = {SIZE_MAX, SIZE_MAX, SIZE_MAX}, hi[3] = {0, 0, 0};

  void add(const Eigen::Vector3d& centre, double hu, double min_hu, const std::size_t index[3]) {
    ++voxels;
    sum += centre;
    weighted += (hu - min_hu + 1.0) * centre;
    weight += hu - min_hu + 1.0;
    peak = std::max(peak, hu);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], index[a]);
      hi[a] = std::max(hi[a], index[a]);
    }
  }
  void merge(const Component& other) {
    voxels += other.voxels;
    sum += other.sum;
    weighted += other.weighted;
    weight += other.weight;
    peak = std::max(peak, other.peak);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], other.lo[a]);
      hi[a] = std::max(hi[a], other.hi[a]);
    }
  }
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The components of the voxels at or above min_hu: a parallel scan of the
// slices, then one sequential labelling pass over the (few) voxels found,
// with the labels of the previous and the current slice in two planes.
std::vector<Component> threshold_components(const Grid& grid, const FiducialSearch& search) {
  const Volume& v = grid.volume;
  const std::size_t plane = v.columns * v.rows;
  std::vector<std::vector<std::uint32_t>> found(v.slices);  // in-plane indices, ascending
  parallel_for(v.slices, search.threads, [&](std::size_t k, std::size_t) {
    const std::int16_t* slice = v.voxels.data() + k * plane;
    for (std::size_t p = 0; p < plane; ++p) {
      if (slice[p] >= search.min_hu) found[k].push_back(static_cast<std::uint32_t>(p));
    }
  });
  std::size_t total = 0;
  for (const auto& slice : found) total += slice.size();
  if (total > max_candidates) {
    throw InputError(std::to_string(total) + " voxels at or above " + format_rounded(search.min_hu, 1) +
                     " HU: far more than fiducial balls hold (bone, an implant?); the threshold is too low");
  }

  std::vector<std::size_t> parent;
  std::vector<Component> stats;
  std::vector<std::int64_t> previous(plane, -1), current(plane, -1);
  for (std::size_t k = 0; k < v.slices; ++k) {
    for (const std::uint32_t p : found[k]) {
      const std::size_t i = p % v.columns, j = p / v.columns;
      const std::size_t label = parent.size();
      parent.push_back(label);
      stats.emplace_back();
      const std::size_t index[3] = {i, j, k};
      stats.back().add(grid.centre(i, j, k), v.voxels[k * plane + p], search.min_hu, index);
      current[p] = static_cast<std::int64_t>(label);
      const auto join = [&](const std::vector<std::int64_t>& labels, std::size_t q) {
        if (labels[q] < 0) return;
        const std::size_t a = find_root(parent, static_cast<std::size_t>(labels[q])), b = find_root(parent, label);
        if (a != b) parent[b] = a;
      };
      for (std::size_t dj = 0; dj < 3; ++dj) {
        if (j + dj < 1 || j + dj - 1 >= v.rows) continue;
        for (std::size_t di = 0; di < 3; ++di) {
          if (i + di < 1 || i + di - 1 >= v.columns) continue;
          const std::size_t q = (j + dj - 1) * v.columns + (i + di - 1);
          join(previous, q);
          if (q < p) join(current, q);  // the part of this slice already labelled
        }
      }
    }
    if (k > 0) {
      for (const std::uint32_t p : found[k - 1]) previous[p] = -1;
    }
    std::swap(previous, current);
  }
  std::vector<Component> components;
  std::vector<std::size_t> slot(parent.size(), SIZE_MAX);
  for (std::size_t label = 0; label < parent.size(); ++label) {
    const std::size_t root = find_root(parent, label);
    if (slot[root] == SIZE_MAX) {
      slot[root] = components.size();
      components.emplace_back();
    }
    components[slot[root]].merge(stats[label]);
  }
  return components;
}

// The voxels of one fit: those whose centre is within reach of the sphere.
struct FitVoxel {
  Eigen::Vector3d centre, size;
  double hu = 0.0;
  double background = 0.0;         // mean HU of what fills the voxel beside the ball
  double background_spread = 0.0;  // its standard deviation over the voxel
  double weight = 1.0;
};

// Fraction of a voxel box inside the sphere (c, r), and its derivatives
// by c and r: sub-samples, each with a linear ramp across its own width
// along the radius, so that the fraction is continuous in c and r.
double inside_fraction(const FitVoxel& voxel, const Eigen::Vector3d& c, double r, Eigen::Vector3d& d_centre,
                       double& d_radius) {
  d_centre.setZero();
  d_radius = 0.0;
  const Eigen::Vector3d half = voxel.size / 2;
  const Eigen::Vector3d nearest = (c - voxel.centre).cwiseMax(-half).cwiseMin(half) + voxel.centre;
  const Eigen::Vector3d far = (c - voxel.centre).cwiseAbs() + half;
  int n[3];
  Eigen::Vector3d step;
  for (int a = 0; a < 3; ++a) {
    n[a] = std::max(2, static_cast<int>(std::ceil(voxel.size[a] / subsample_step)));
    step[a] = voxel.size[a] / n[a];
  }
  const double ramp = step.norm();  // the widest a sub-sample can be along any direction
  if (far.norm() <= r - ramp) return 1.0;
  if ((nearest - c).norm() >= r + ramp) return 0.0;
  double sum = 0.0;
  const Eigen::Vector3d first = voxel.centre - half + step / 2;
  for (int a = 0; a < n[0]; ++a) {
    for (int b = 0; b < n[1]; ++b) {
      for (int e = 0; e < n[2]; ++e) {
        const Eigen::Vector3d p = first + Eigen::Vector3d(a * step.x(), b * step.y(), e * step.z());
        const Eigen::Vector3d offset = p - c;
        const double d = offset.norm();
        if (d < 1e-12) {
          sum += 1.0;
          continue;
        }
        const Eigen::Vector3d u = offset / d;
        const double width = u.cwiseAbs().dot(step);
        const double s = 0.5 + (r - d) / width;
        if (s >= 1.0) {
          sum += 1.0;
        } else if (s > 0.0) {
          sum += s;
          d_radius += 1.0 / width;
          d_centre += u / width;
        }
      }
    }
  }
  const double count = static_cast<double>(n[0]) * n[1] * n[2];
  d_centre /= count;
  d_radius /= count;
  return sum / count;
}

// sqrt(w_i) (model_i - HU_i) for x = (c - c0, r, H), and the prior on H.
struct BallModel : Eigen::DenseFunctor<double> {
  const std::vector<FitVoxel>& voxels;
  Eigen::Vector3d c0;
  double prior_hu, prior_scale;  // (H - prior_hu) * prior_scale
  BallModel(const std::vector<FitVoxel>& v, const Eigen::Vector3d& origin, double ball_hu, double sigma)
      : DenseFunctor<double>(5, static_cast<int>(v.size()) + 1),
        voxels(v),
        c0(origin),
        prior_hu(ball_hu),
        prior_scale(sigma / ball_hu_deviation) {}

  int operator()(const InputType& x, ValueType& f) const {
    JacobianType none;
    evaluate(x, f, none, false);
    return 0;
  }
  int df(const InputType& x, JacobianType& jacobian) const {
    ValueType f(values());
    evaluate(x, f, jacobian, true);
    return 0;
  }
  void evaluate(const InputType& x, ValueType& f, JacobianType& jacobian, bool with_jacobian) const {
    const Eigen::Vector3d c = c0 + x.head<3>();
    const double r = x[3], h = x[4];
    if (with_jacobian) jacobian.resize(values(), 5);
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      const FitVoxel& v = voxels[i];
      Eigen::Vector3d d_centre;
      double d_radius = 0.0;
      const double fraction = inside_fraction(v, c, r, d_centre, d_radius);
      const double w = std::sqrt(v.weight);
      const auto row = static_cast<Eigen::Index>(i);
      f[row] = w * (v.background + (h - v.background) * fraction - v.hu);
      if (with_jacobian) {
        jacobian.block<1, 3>(row, 0) = w * (h - v.background) * d_centre.transpose();
        jacobian(row, 3) = w * (h - v.background) * d_radius;
        jacobian(row, 4) = w * fraction;
      }
    }
    const auto last = static_cast<Eigen::Index>(voxels.size());
    f[last] = (h - prior_hu) * prior_scale;
    if (with_jacobian) {
      jacobian.row(last).setZero();
      jacobian(last, 4) = prior_scale;
    }
  }
};

// The voxels within reach of a sphere of radius `reach` about `region`,
// each with the background around sphere (c, r), read outward along rays from c.
std::vector<FitVoxel> fit_voxels(const Grid& grid, const Eigen::Vector3d& c, double r, const Eigen::Vector3d& region,
                                 double reach) {
  const Volume& v = grid.volume;
  const double reach_xy = reach + 1.5 * std::max(v.column_spacing, v.row_spacing);
  std::vector<FitVoxel> voxels;
  const auto range = [](double centre, double extent, double spacing, std::size_t count, std::size_t& lo,
                        std::size_t& hi) {
    lo = static_cast<std::size_t>(
        std::clamp(std::ceil((centre - extent) / spacing), 0.0, static_cast<double>(count - 1)));
    hi = static_cast<std::size_t>(
        std::clamp(std::floor((centre + extent) / spacing), 0.0, static_cast<double>(count - 1)));
  };
  std::size_t i0, i1, j0, j1;
  range(region.x(), reach_xy, v.column_spacing, v.columns, i0, i1);
  range(region.y(), reach_xy, v.row_spacing, v.rows, j0, j1);
  for (std::size_t k = 0; k < v.slices; ++k) {
    if (std::abs(v.slice_offsets[k] - region.z()) > reach + 1.5 * grid.thickness[k]) continue;
    for (std::size_t j = j0; j <= j1; ++j) {
      for (std::size_t i = i0; i <= i1; ++i) {
        FitVoxel voxel{grid.centre(i, j, k), grid.size(k), grid.hu(i, j, k)};
        // Within reach: the voxel's box comes within a voxel of the region's sphere.
        const Eigen::Vector3d from_region = voxel.centre - region;
        const double along = from_region.norm() > 1e-9 ? from_region.normalized().cwiseAbs().dot(voxel.size) : 0.0;
        if (from_region.norm() - 0.5 * along > reach + std::max(v.column_spacing, v.row_spacing)) continue;
        const Eigen::Vector3d offset = voxel.centre - c;
        const double d = offset.norm();
        const Eigen::Vector3d u = d > 1e-9 ? Eigen::Vector3d(offset / d) : Eigen::Vector3d::UnitZ();
        // The background at 3 x 3 x 3 points of the voxel outside the ball:
        // each read outward along its own ray, just beyond the ball.
        double sum = 0, sum2 = 0;
        int count = 0;
        for (int a = -1; a <= 1; ++a) {
          for (int b = -1; b <= 1; ++b) {
            for (int e = -1; e <= 1; ++e) {
              const Eigen::Vector3d p = voxel.centre + voxel.size.cwiseProduct(Eigen::Vector3d(a, b, e)) / 3.0;
              const Eigen::Vector3d ray = p - c;
              if (ray.norm() <= r) continue;
              const Eigen::Vector3d w = ray.normalized();
              const double hu = grid.hu_near(c + w * (r + w.cwiseAbs().dot(voxel.size)));
              sum += hu;
              sum2 += hu * hu;
              ++count;
            }
          }
        }
        if (count == 0) {  // wholly inside: what lies beyond it on its ray
          sum = grid.hu_near(c + u * (r + u.cwiseAbs().dot(voxel.size)));
          sum2 = sum * sum;
          count = 1;
        }
        voxel.background = sum / count;
        voxel.background_spread = std::sqrt(std::max(0.0, sum2 / count - voxel.background * voxel.background));
        voxels.push_back(voxel);
      }
    }
  }
  return voxels;
}

struct BallFit {
  Eigen::Vector3d centre;  // local
  double radius = 0.0, hu = 0.0;
  bool converged = false;
  double cost = 0.0;  // robust misfit over the component's surroundings, for choosing among starts
};

// The model's residuals for sphere (c, r) of HU h, each with its standard
// deviation: the noise, and the part of the voxel filled by a background
// that varies across it (bone beside muscle) times that variation.
void residuals_of(const std::vector<FitVoxel>& voxels, const Eigen::Vector3d& c, double r, double h, double sigma,
                  std::vector<double>& residuals, std::vector<double>& deviations) {
  residuals.resize(voxels.size());
  deviations.resize(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    Eigen::Vector3d d_centre;
    double d_radius = 0.0;
    const double fraction = inside_fraction(voxels[i], c, r, d_centre, d_radius);
    residuals[i] = voxels[i].background + (h - voxels[i].background) * fraction - voxels[i].hu;
    deviations[i] = std::hypot(sigma, (1.0 - fraction) * voxels[i].background_spread);
  }
}

double huber_cost(const std::vector<double>& residuals, const std::vector<double>& deviations) {
  double cost = 0;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    const double z = std::abs(residuals[i]) / deviations[i];
    cost += z <= huber_k ? 0.5 * z * z : huber_k * (z - 0.5 * huber_k);
  }
  return cost;
}

// Iteratively reweighted Levenberg-Marquardt from one start.
BallFit fit_from(const Grid& grid, BallFit fit, const FiducialSearch& search) {
  std::vector<double> residuals, deviations;
  for (int round = 0; round < fit_rounds; ++round) {
    std::vector<FitVoxel> voxels = fit_voxels(grid, fit.centre, fit.radius, fit.centre, fit.radius);
    if (voxels.size() < 6) return fit;
    residuals_of(voxels, fit.centre, fit.radius, fit.hu, 1.0, residuals, deviations);
    std::vector<double> magnitudes(residuals.size());
    std::transform(residuals.begin(), residuals.end(), magnitudes.begin(), [](double e) { return std::abs(e); });
    const double sigma = std::max(min_sigma_hu, 1.4826 * median(magnitudes));
    residuals_of(voxels, fit.centre, fit.radius, fit.hu, sigma, residuals, deviations);
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      const double z = std::abs(residuals[i]) / deviations[i];
      voxels[i].weight = (z <= huber_k ? 1.0 : huber_k / z) * (sigma * sigma) / (deviations[i] * deviations[i]);
    }
    BallModel model(voxels, fit.centre, search.ball_hu, sigma);
    Eigen::LevenbergMarquardt<BallModel> lm(model);
    lm.setXtol(1e-10);
    lm.setFtol(1e-10);
    lm.setMaxfev(400);
    Eigen::VectorXd x(5);
    x << 0, 0, 0, fit.radius, fit.hu;
    const auto status = lm.minimize(x);
    if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters || !x.allFinite()) return fit;
    const double moved = std::max(x.head<3>().norm(), std::abs(x[3] - fit.radius));
    fit.centre += x.head<3>();
    fit.radius = x[3];
    fit.hu = x[4];
    if (!(fit.radius > 0.25 * search.min_radius && fit.radius < 2.0 * search.max_radius)) return fit;
    if (moved < settled_mm) break;  // the weights and backgrounds no longer change the fit
  }
  fit.converged = true;
  return fit;
}

// The best of fits started at a few radii: a ball much smaller than the
// voxels (2 mm in 3 mm slices) leaves the model flat in r at a small start.
BallFit fit_ball(const Grid& grid, const Component& component, const FiducialSearch& search) {
  BallFit start;
  start.centre = component.weighted / component.weight;
  start.hu = component.peak;
  const Volume& v = grid.volume;
  const double voxel_volume = v.column_spacing * v.row_spacing * grid.thickness[component.lo[2]];
  const double detected = std::cbrt(3.0 * static_cast<double>(component.voxels) * voxel_volume / (4.0 * std::numbers::pi));
  // Every fit is scored on the same voxels, those within max_radius of the first centre.
  const double reach = search.max_radius;
  BallFit best;
  for (const double radius : {detected, 0.5 * (search.min_radius + search.max_radius), search.max_radius,
                              std::max(search.min_radius, 0.75 * search.min_radius + 0.25 * search.max_radius)}) {
    start.radius = std::clamp(radius, search.min_radius, search.max_radius);
    BallFit fit = fit_from(grid, start, search);
    if (!fit.converged) continue;
    const std::vector<FitVoxel> voxels = fit_voxels(grid, fit.centre, fit.radius, start.centre, reach);
    std::vector<double> residuals, deviations;
    residuals_of(voxels, fit.centre, fit.radius, fit.hu, min_sigma_hu, residuals, deviations);
    const double prior = (fit.hu - search.ball_hu) / ball_hu_deviation;
    fit.cost = huber_cost(residuals, deviations) + 0.5 * prior * prior;
    if (!best.converged || fit.cost < best.cost) best = fit;
  }
  return best;
}

}  // namespace

double slice_thickness(const Volume& volume, std::size_t slice) {
  const auto& z = volume.slice_offsets;
  const std::size_t n = z.size();
  if (n < 2) return 1.0;
  if (slice == 0) return z[1] - z[0];
  if (slice + 1 == n) return z[n - 1] - z[n - 2];
  const double before = z[slice] - z[slice - 1], after = z[slice + 1] - z[slice];
  if (equal_steps(before, after)) return after;
  if (slice + 2 < n && equal_steps(after, z[slice + 2] - z[slice + 1])) return after;
  if (slice >= 2 && equal_steps(before, z[slice - 1] - z[slice - 2])) return before;
  return std::min(before, after);
}

FiducialScan find_fiducials(const Volume& volume, const FiducialSearch& search,
                            const std::function<void(std::size_t, std::size_t)>& progress) {
  const Grid grid(volume);
  const std::vector<Component> components = threshold_components(grid, search);
  const auto to_ct = [&](const Eigen::Vector3d& local) {
    return Eigen::Vector3d(volume.origin + volume.direction * local);
  };
  std::vector<Fiducial> fiducials(components.size());
  std::vector<std::string> reasons(components.size());
  parallel_for(
      components.size(), search.threads,
      [&](std::size_t index, std::size_t) {
        const Component& component = components[index];
        // A ball fits in a box of 2 max_radius plus a voxel each side.
        for (int a = 0; a < 3; ++a) {
          const double extent = a == 2 ? volume.slice_offsets[component.hi[2]] - volume.slice_offsets[component.lo[2]]
                                       : static_cast<double>(component.hi[a] - component.lo[a]) *
                                             (a == 0 ? volume.column_spacing : volume.row_spacing);
          if (extent > 2.0 * search.max_radius) {
            reasons[index] = "too large for a ball: " + format_rounded(extent, 1) + " mm across (a ball is at most " +
                             format_rounded(2.0 * search.max_radius, 1) + " mm)";
            return;
          }
        }
        const BallFit fit = fit_ball(grid, component, search);
        if (!fit.converged) {
          reasons[index] = "the sphere fit did not converge";
          return;
        }
        if (fit.radius < search.min_radius || fit.radius > search.max_radius) {
          reasons[index] = "fitted radius " + format_rounded(fit.radius, 2) + " mm, outside " +
                           format_rounded(search.min_radius, 2) + "-" + format_rounded(search.max_radius, 2) + " mm";
          return;
        }
        fiducials[index] = {0, to_ct(fit.centre), fit.radius, component.peak, component.voxels};
      },
      progress);
  FiducialScan scan;
  std::vector<std::pair<Eigen::Vector3d, Fiducial>> found;
  for (std::size_t index = 0; index < components.size(); ++index) {
    const Component& component = components[index];
    if (!reasons[index].empty()) {
      scan.rejected.push_back(
          {to_ct(component.sum / static_cast<double>(component.voxels)), component.voxels, reasons[index]});
      continue;
    }
    found.emplace_back(volume.direction.transpose() * (fiducials[index].centre - volume.origin), fiducials[index]);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::make_tuple(a.first.z(), a.first.y(), a.first.x()) <
           std::make_tuple(b.first.z(), b.first.y(), b.first.x());
  });
  for (auto& entry : found) {
    entry.second.number = scan.fiducials.size() + 1;
    scan.fiducials.push_back(entry.second);
  }
  return scan;
}

}  // namespace vakhum
