// The synthetic CT (synthetic/synthetic_ct.h).
#include "vakhum/synthetic/synthetic_ct.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "vakhum/geometry/axis_rotation.h"
#include "vakhum/io/parallel.h"
#include "vakhum/synthetic/anatomy.h"
#include "vakhum/synthetic/signed_distance.h"

namespace vakhum::synthetic {
namespace {

using V = Eigen::Vector3d;

constexpr double air_hu = -1000, fat_hu = -100, muscle_hu = 40, aluminium_hu = 2500, pin_hu = 1400;
constexpr double fat_depth = 8.0;     // mm of subcutaneous fat under the skin
constexpr double pin_radius = 0.6;    // mm
constexpr double pin_depth = 5.0;     // mm of pin inside the bone

struct BoneRef {
  Bone bone;
  Side side;
};

std::vector<BoneRef> every_bone() {
  std::vector<BoneRef> all;
  for (Side side : {Side::right, Side::left}) {
    for (Bone bone : all_bones) all.push_back({bone, side});
  }
  return all;
}

double pin_distance(const FiducialBall& f, const V& p) {
  const V into_bone = f.pin_base + pin_depth * (f.pin_base - f.centre).normalized();
  return round_cone_distance(p, into_bone, f.centre, pin_radius, pin_radius);
}

/// What a region of space may hold: the candidates found for a tile.
struct Candidates {
  std::vector<int> bones;      // indices into every_bone()
  std::vector<int> fiducials;  // indices into fiducials()
  bool body = true;            // false: the tile is all air
  bool deep = false;           // true: all of it is muscle or bone (far under the fat)
};

/// HU at p from the candidates, and the distance from p to the nearest
/// interface among them (a lower bound, mm).
struct Sample {
  double hu;
  double interface_distance;
};

Sample sample(const V& p, const Candidates& c, const std::vector<BoneRef>& bones) {
  const std::vector<FiducialBall>& balls = fiducials();
  double nearest = 1e9;
  for (int i : c.fiducials) {
    const double ball = sphere_distance(p, balls[i].centre, balls[i].radius);
    const double pin = pin_distance(balls[i], p);
    nearest = std::min({nearest, std::abs(ball), std::abs(pin)});
    if (ball < 0) return {aluminium_hu, nearest};
    if (pin < 0) return {pin_hu, nearest};
  }
  for (int i : c.bones) {
    const double d = bone_distance(bones[i].bone, bones[i].side, p);
    nearest = std::min(nearest, std::abs(d));
    if (d >= 0) continue;
    const BoneTissue tissue = bone_tissue(bones[i].bone, bones[i].side, p);
    nearest = std::min(nearest, std::abs(d + tissue.cortical_thickness));
    const double e = tissue.epiphysis;
    if (d > -tissue.cortical_thickness) return {1900.0 - 600.0 * e, nearest};
    const double trabecular = 150.0 + 450.0 * e * e;
    const double marrow = 25.0 + 25.0 * e;
    const double t = std::clamp((e - 0.05) / 0.30, 0.0, 1.0);
    return {marrow + (trabecular - marrow) * t * t * (3 - 2 * t), nearest};
  }
  if (!c.body) return {air_hu, nearest};
  if (c.deep) return {muscle_hu, nearest};
  const double skin = body_distance(p);
  nearest = std::min({nearest, std::abs(skin), std::abs(skin + fat_depth)});
  if (skin >= 0) return {air_hu, nearest};
  return {skin > -fat_depth ? fat_hu : muscle_hu, nearest};
}

// Deterministic noise: a counter-based generator (splitmix64 of the seed and
// the voxel's index) and the Box-Muller transform, so that the result does
// not depend on the thread that computes a voxel.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double gaussian(std::uint64_t seed, std::uint64_t index) {
  const std::uint64_t a = splitmix64(seed ^ splitmix64(2 * index));
  const std::uint64_t b = splitmix64(seed ^ splitmix64(2 * index + 1));
  const double u1 = (static_cast<double>(a >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(b >> 11) * 0x1.0p-53;          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

CtDatasetPlan make_plan(int number, const RigidTransform& standing_to_ct, const SyntheticCtOptions& options,
                        const std::vector<std::tuple<std::string, double, double, double>>& sequences) {
  CtDatasetPlan plan;
  plan.number = number;
  plan.name = number == 1 ? "up" : "low";
  plan.standing_to_ct = standing_to_ct;
  plan.columns = options.full_size ? 512 : 256;
  plan.pixel_spacing = options.full_size ? 0.8 : 1.6;
  // The field of view centred on the legs, as the radiographer would.
  const V centre = standing_to_ct(V(10, 500, 0));
  plan.centre = Eigen::Vector2d(std::round(centre.x() * 10) / 10, std::round(centre.y() * 10) / 10);
  // The table moves by exactly one thickness from slice to slice: the first
  // slice at the CT z of the first sequence's top height, then each
  // sequence from one of its own steps below the last one, as many slices
  // as its heights span. The volume stacks slices by increasing z (foot to
  // head), so the last sequence of Table 1 comes first.
  double z = std::round(standing_to_ct(V(0, std::get<1>(sequences.front()), 0)).z() * 10) / 10;
  std::vector<double> descending;
  int n = 1;
  for (const auto& [description, top, bottom, thickness] : sequences) {
    CtSequence sequence{n++, description, thickness, 0,
                        static_cast<std::size_t>(std::floor((top - bottom) / thickness + 1e-9)) + 1};
    if (!descending.empty()) z -= thickness;
    for (std::size_t k = 0; k < sequence.slice_count; ++k, z -= thickness) descending.push_back(z);
    z += thickness;
    plan.sequences.push_back(sequence);
  }
  plan.slice_z.assign(descending.rbegin(), descending.rend());
  std::size_t first = plan.slice_z.size();
  for (CtSequence& s : plan.sequences) {
    first -= s.slice_count;
    s.first_slice = first;
  }
  return plan;
}

}  // namespace

RigidTransform low_to_up() {
  RigidTransform c;
  c.rotation = rotation_about_z(2.5 * M_PI / 180) * rotation_about_y(-1.5 * M_PI / 180) *
               rotation_about_x(3.0 * M_PI / 180);
  c.translation = V(18, -26, 45);
  return c;
}

RigidTransform standing_to_up_ct() {
  RigidTransform t;
  t.rotation << 0, 0, -1,  //  x_LPS = -z (toward the left)
      -1, 0, 0,            //  y_LPS = -x (posterior)
      0, 1, 0;             //  z_LPS = +y (toward the head)
  t.translation = V(0, 10, -1150);
  return t;
}

std::vector<CtDatasetPlan> plan_ct_datasets(const SyntheticCtOptions& options) {
  const RigidTransform up = standing_to_up_ct();
  const RigidTransform low = compose(inverse(low_to_up()), up);
  return {make_plan(1, up, options,
                    {{"Iliac bone, hip joint (1 mm)", 1035, 800, 1.0},
                     {"Femoral diaphysis (3 mm)", 797, 563, 3.0},
                     {"Knee joint, upper part of shank (1 mm)", 560, 380, 1.0}}),
          make_plan(2, low, options,
                    {{"Knee joint, upper part of shank (1 mm)", 590, 380, 1.0},
                     {"Tibial diaphysis (3 mm)", 377, 143, 3.0},
                     {"Ankle joint and foot (1 mm)", 140, -20, 1.0}})};
}

double tissue_hu(const Eigen::Vector3d& standing_point) {
  static const std::vector<BoneRef> bones = every_bone();
  Candidates all;
  for (std::size_t i = 0; i < bones.size(); ++i) all.bones.push_back(static_cast<int>(i));
  for (std::size_t i = 0; i < fiducials().size(); ++i) all.fiducials.push_back(static_cast<int>(i));
  return sample(standing_point, all, bones).hu;
}

Volume synthetic_ct(const CtDatasetPlan& plan, const SyntheticCtOptions& options,
                    const std::function<void(std::size_t, std::size_t)>& progress) {
  Volume volume;
  volume.columns = volume.rows = plan.columns;
  volume.slices = plan.slice_z.size();
  volume.column_spacing = volume.row_spacing = plan.pixel_spacing;
  const double half_width = 0.5 * static_cast<double>(plan.columns - 1) * plan.pixel_spacing;
  volume.origin = V(plan.centre.x() - half_width, plan.centre.y() - half_width, plan.slice_z.front());
  for (double z : plan.slice_z) volume.slice_offsets.push_back(z - plan.slice_z.front());
  volume.voxels.resize(volume.columns * volume.rows * volume.slices);

  std::vector<double> thickness(volume.slices, 1.0);
  for (const CtSequence& s : plan.sequences) {
    std::fill_n(thickness.begin() + static_cast<std::ptrdiff_t>(s.first_slice), s.slice_count, s.thickness);
  }
  const RigidTransform ct_to_standing = inverse(plan.standing_to_ct);
  const std::vector<BoneRef> bones = every_bone();
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const BoneRef& b : bones) boxes.push_back(bone_box(b.bone, b.side));
  const std::vector<FiducialBall>& balls = fiducials();
  const std::uint64_t seed = splitmix64(options.seed) ^ static_cast<std::uint64_t>(plan.number);
  constexpr std::size_t tile = 8;
  const double h = plan.pixel_spacing;

  parallel_for(volume.slices, 0, [&](std::size_t k, std::size_t) {
    const double t = thickness[k];
    // Supersampling of a voxel near an interface: n x n in plane, m across the slice.
    const int n = 2, m = std::max(2, static_cast<int>(std::ceil(t / 0.75)));
    const double voxel_half_diagonal = std::sqrt(0.5 * h * h + 0.25 * t * t);
    const double tile_half_diagonal = std::sqrt(2.0 * std::pow(0.5 * tile * h, 2) + 0.25 * t * t);
    // Margins for the shapes whose value is only close to a distance: wide
    // for a tile (the ellipsoid bound is loose far from its surface), narrow
    // for a voxel (near a surface every value is close to the distance).
    constexpr double margin = 3.0, voxel_margin = 0.5;
    const auto standing = [&](double column, double row, double dz) {
      const V ct = volume.origin + V(column * h, row * h, volume.slice_offsets[k] + dz);
      return ct_to_standing(ct);
    };
    for (std::size_t tr = 0; tr < volume.rows; tr += tile) {
      for (std::size_t tc = 0; tc < volume.columns; tc += tile) {
        // 1. What the tile may hold, from its centre.
        const V centre = standing(static_cast<double>(tc) + 0.5 * (tile - 1),
                                  static_cast<double>(tr) + 0.5 * (tile - 1), 0.0);
        const double reach = tile_half_diagonal + margin;
        Candidates c;
        const double skin = body_distance(centre);
        c.body = skin < reach;
        c.deep = skin < -(reach + fat_depth);
        for (std::size_t i = 0; i < bones.size(); ++i) {
          if (boxes[i].exteriorDistance(centre) > reach) continue;
          if (bone_distance(bones[i].bone, bones[i].side, centre) < reach) c.bones.push_back(static_cast<int>(i));
        }
        for (std::size_t i = 0; i < balls.size(); ++i) {
          if (std::min(sphere_distance(centre, balls[i].centre, balls[i].radius), pin_distance(balls[i], centre)) <
              reach) {
            c.fiducials.push_back(static_cast<int>(i));
          }
        }
        // 2. Each voxel: one sample, or the average over its box near an interface.
        for (std::size_t r = tr; r < std::min(tr + tile, volume.rows); ++r) {
          for (std::size_t col = tc; col < std::min(tc + tile, volume.columns); ++col) {
            double hu;
            if (!c.body && c.bones.empty() && c.fiducials.empty()) {
              hu = air_hu;
            } else {
              const double x = static_cast<double>(col), y = static_cast<double>(r);
              const Sample s = sample(standing(x, y, 0.0), c, bones);
              hu = s.hu;
              if (s.interface_distance < voxel_half_diagonal + voxel_margin) {
                double sum = 0;
                for (int a = 0; a < n; ++a) {
                  for (int b = 0; b < n; ++b) {
                    for (int e = 0; e < m; ++e) {
                      const double u = (a + 0.5) / n - 0.5, v = (b + 0.5) / n - 0.5, w = (e + 0.5) / m - 0.5;
                      sum += sample(standing(x + u, y + v, w * t), c, bones).hu;
                    }
                  }
                }
                hu = sum / (n * n * m);
              }
            }
            const std::size_t index = voxel_index(volume, col, r, k);
            if (options.noise_hu > 0) hu += options.noise_hu * gaussian(seed, index);
            volume.voxels[index] = static_cast<std::int16_t>(std::clamp(std::lround(hu), -3024L, 3071L));
          }
        }
      }
    }
  }, progress);
  return volume;
}

void erase_fiducials(Volume& ct, const CtDatasetPlan& plan) {
  const RigidTransform ct_to_standing = inverse(plan.standing_to_ct);
  constexpr double reach = 2.0;
  for (const FiducialBall& f : fiducials()) {
    // The voxels of the box around the ball and the pin, in CT index space.
    Eigen::AlignedBox3d box;
    for (const V& p : {f.centre, f.pin_base}) {
      box.extend(plan.standing_to_ct(p) - V::Constant(f.radius + reach));
      box.extend(plan.standing_to_ct(p) + V::Constant(f.radius + reach));
    }
    const auto first = [&](double lo, double origin, double step) {
      return static_cast<std::ptrdiff_t>(std::floor((lo - origin) / step));
    };
    const std::ptrdiff_t c0 = first(box.min().x(), ct.origin.x(), ct.column_spacing);
    const std::ptrdiff_t c1 = first(box.max().x(), ct.origin.x(), ct.column_spacing) + 1;
    const std::ptrdiff_t r0 = first(box.min().y(), ct.origin.y(), ct.row_spacing);
    const std::ptrdiff_t r1 = first(box.max().y(), ct.origin.y(), ct.row_spacing) + 1;
    for (std::size_t k = 0; k < ct.slices; ++k) {
      const double z = ct.origin.z() + ct.slice_offsets[k];
      if (z < box.min().z() || z > box.max().z()) continue;
      for (std::ptrdiff_t r = std::max<std::ptrdiff_t>(r0, 0); r <= std::min<std::ptrdiff_t>(r1, ct.rows - 1); ++r) {
        for (std::ptrdiff_t c = std::max<std::ptrdiff_t>(c0, 0); c <= std::min<std::ptrdiff_t>(c1, ct.columns - 1);
             ++c) {
          const V standing = ct_to_standing(V(ct.origin.x() + static_cast<double>(c) * ct.column_spacing,
                                              ct.origin.y() + static_cast<double>(r) * ct.row_spacing, z));
          const bool near = sphere_distance(standing, f.centre, f.radius) < reach ||
                            pin_distance(f, standing) < reach;
          if (near && bone_distance(f.bone, f.side, standing) > 0.5) {
            ct.voxels[voxel_index(ct, static_cast<std::size_t>(c), static_cast<std::size_t>(r), k)] =
                static_cast<std::int16_t>(muscle_hu);
          }
        }
      }
    }
  }
}

}  // namespace vakhum::synthetic
