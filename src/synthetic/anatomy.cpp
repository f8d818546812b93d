// The synthetic subject's bones, skin, landmarks and fiducials
// (synthetic/anatomy.h). Every number is a position in the standing global
// frame of the RIGHT side (x anterior, y up, z right, mm); the left side
// evaluates the mirrored point. docs/synthetic-subject.md draws the plan.
#include "vakhum/synthetic/anatomy.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "vakhum/synthetic/signed_distance.h"

namespace vakhum::synthetic {
namespace {

using V = Eigen::Vector3d;

V mirrored(const V& p) { return {p.x(), p.y(), -p.z()}; }
V on_side(const V& right, Side side) { return side == Side::right ? right : mirrored(right); }

// ---- joint centres -------------------------------------------------------
const V hip_centre{0, 885, 85};  // femoral head = acetabulum centre
constexpr double head_radius = 23.0;
constexpr double socket_radius = 27.5;  // a 4.5 mm hip joint space

// ---- femur ---------------------------------------------------------------
const V neck_base{-6, 855, 122};
const V trochanter_centre{-12, 872, 140}, trochanter_radii{22, 28, 16};
const V lesser_trochanter_centre{-18, 830, 108}, lesser_trochanter_radii{10, 14, 9};
const V shaft_top{-4, 850, 124}, shaft_middle{6, 680, 108}, shaft_bottom{0, 560, 96};
const V metaphysis_bottom{-4, 515, 92};
const V lateral_condyle_centre{-10, 502, 114}, lateral_condyle_radii{30, 24, 15};
const V medial_condyle_centre{-10, 502, 70}, medial_condyle_radii{32, 26, 16};
const V trochlea_centre{12, 512, 92}, trochlea_radii{16, 30, 30};
const V lateral_epicondyle_centre{-6, 506, 127}, medial_epicondyle_centre{-6, 508, 57};
constexpr double epicondyle_radius = 8.0;
const V adductor_tubercle_centre{-10, 535, 64};

double femur(const V& p) {
  double d = sphere_distance(p, hip_centre, head_radius);
  d = smooth_union(d, round_cone_distance(p, hip_centre + 0.4 * (neck_base - hip_centre), neck_base, 14, 16.5), 6);
  d = smooth_union(d, ellipsoid_distance(p, trochanter_centre, trochanter_radii), 10);
  d = smooth_union(d, ellipsoid_distance(p, lesser_trochanter_centre, lesser_trochanter_radii), 6);
  d = smooth_union(d, round_cone_distance(p, shaft_top, shaft_middle, 15, 13.5), 12);
  d = smooth_union(d, round_cone_distance(p, shaft_middle, shaft_bottom, 13.5, 14.5), 4);
  d = smooth_union(d, round_cone_distance(p, shaft_bottom, metaphysis_bottom, 14.5, 28), 8);
  d = smooth_union(d, ellipsoid_distance(p, lateral_condyle_centre, lateral_condyle_radii), 8);
  d = smooth_union(d, ellipsoid_distance(p, medial_condyle_centre, medial_condyle_radii), 8);
  d = smooth_union(d, ellipsoid_distance(p, trochlea_centre, trochlea_radii), 8);
  d = smooth_union(d, sphere_distance(p, lateral_epicondyle_centre, epicondyle_radius), 5);
  d = smooth_union(d, sphere_distance(p, medial_epicondyle_centre, epicondyle_radius), 5);
  d = smooth_union(d, sphere_distance(p, adductor_tubercle_centre, 5), 4);
  // The intercondylar notch behind, the trochlear groove in front.
  d = smooth_subtraction(d, round_cone_distance(p, {-48, 476, 92}, {-8, 486, 92}, 10, 9), 4);
  d = smooth_subtraction(d, round_cone_distance(p, {31, 545, 92}, {25, 488, 92}, 6, 6), 3);
  return d;
}

// ---- patella -------------------------------------------------------------
const V patella_centre{45, 520, 92}, patella_radii{11, 22, 21};

double patella(const V& p) {
  // A rounded triangle: the ellipsoid narrowed toward its inferior apex.
  double d = ellipsoid_distance(p, patella_centre, patella_radii);
  d = smooth_union(d, round_cone_distance(p, {44, 506, 92}, {44, 496, 92}, 9, 4), 6);
  return d;
}

// ---- tibia and fibula ----------------------------------------------------
const V plateau_centre{-6, 459, 92}, plateau_radii{28, 12, 38};
const V tuberosity_centre{22, 430, 94}, tuberosity_radii{9, 16, 11};
const V eminence_centre{-8, 470, 92};
const V medial_malleolus_tip{-2, 78, 70};
constexpr double medial_malleolus_radius = 7.0;
const V pilon_centre{-6, 98, 92}, pilon_radii{22, 12, 24};

double tibia(const V& p) {
  double d = ellipsoid_distance(p, plateau_centre, plateau_radii);
  d = smooth_union(d, sphere_distance(p, eminence_centre, 5), 5);
  d = smooth_union(d, round_cone_distance(p, {-6, 440, 92}, {-2, 390, 94}, 26, 16), 10);
  d = smooth_union(d, ellipsoid_distance(p, tuberosity_centre, tuberosity_radii), 8);
  d = smooth_union(d, round_cone_distance(p, {-2, 390, 94}, {-4, 150, 96}, 16, 11), 8);
  d = smooth_union(d, round_cone_distance(p, {10, 400, 94}, {4, 200, 95}, 5, 4), 8);  // the anterior crest
  d = smooth_union(d, round_cone_distance(p, {-4, 150, 96}, {-6, 104, 94}, 11, 19), 8);
  d = smooth_union(d, ellipsoid_distance(p, pilon_centre, pilon_radii), 6);
  d = smooth_union(d, round_cone_distance(p, {-4, 100, 74}, medial_malleolus_tip, 10, medial_malleolus_radius), 5);
  return d;
}

const V fibular_head_centre{-30, 425, 136}, fibular_head_radii{11, 12, 10};
const V lateral_malleolus_centre{-12, 86, 128}, lateral_malleolus_radii{11, 20, 8};

double fibula(const V& p) {
  double d = ellipsoid_distance(p, fibular_head_centre, fibular_head_radii);
  d = smooth_union(d, round_cone_distance(p, {-30, 420, 136}, {-16, 115, 126}, 7, 6), 8);
  d = smooth_union(d, ellipsoid_distance(p, lateral_malleolus_centre, lateral_malleolus_radii), 8);
  return d;
}

// ---- foot ----------------------------------------------------------------
const V talus_centre{-8, 66, 97}, talus_radii{26, 14, 15};
const V talus_head{34, 54, 92};

double talus(const V& p) {
  double d = ellipsoid_distance(p, talus_centre, talus_radii);
  d = smooth_union(d, round_cone_distance(p, {10, 62, 95}, talus_head, 11, 13), 8);
  return d;
}

const V calcaneus_back{-48, 26, 104};
constexpr double calcaneus_back_radius = 20.0;
const V sustentaculum_centre{-5, 40, 84}, peroneal_tubercle_centre{-10, 25, 121};

double calcaneus(const V& p) {
  double d = round_cone_distance(p, calcaneus_back, {18, 30, 108}, calcaneus_back_radius, 13);
  d = smooth_union(d, ellipsoid_distance(p, {-15, 30, 104}, {38, 16, 17}), 10);
  d = smooth_union(d, sphere_distance(p, sustentaculum_centre, 6), 5);
  d = smooth_union(d, sphere_distance(p, peroneal_tubercle_centre, 4), 3);
  return d;
}

struct Metatarsal {
  V base;
  double base_radius;
  V head;
  double head_radius;
};
const std::array<Metatarsal, 5> metatarsals = {{{{98, 40, 72}, 11, {168, 18, 68}, 10},
                                                {{102, 42, 84}, 8, {176, 16, 84}, 7},
                                                {{100, 38, 96}, 8, {170, 14, 98}, 7},
                                                {{96, 33, 108}, 8, {160, 13, 110}, 6.5},
                                                {{80, 26, 124}, 9, {148, 12, 124}, 6.5}}};
const V navicular_tuberosity_centre{60, 45, 66}, fifth_tuberosity_centre{78, 24, 132};

double forefoot(const V& p) {
  double d = ellipsoid_distance(p, {61, 52, 86}, {9, 16, 20});       // navicular
  d = smooth_union(d, ellipsoid_distance(p, {84, 44, 92}, {16, 14, 26}), 6);  // cuneiforms
  d = smooth_union(d, ellipsoid_distance(p, {54, 30, 118}, {18, 12, 13}), 6);  // cuboid
  d = smooth_union(d, sphere_distance(p, navicular_tuberosity_centre, 6), 4);
  d = smooth_union(d, sphere_distance(p, fifth_tuberosity_centre, 6), 4);
  for (const Metatarsal& m : metatarsals) {
    d = smooth_union(d, round_cone_distance(p, m.base, m.head, m.base_radius, m.head_radius * 0.8), 10);
    d = smooth_union(d, sphere_distance(p, m.head, m.head_radius), 6);
  }
  return d;
}

// ---- hemi-pelvis ---------------------------------------------------------
const V asis{55, 960, 122}, iliac_crest{-15, 1014, 147}, psis{-110, 989, 42}, piis{-112, 952, 48};
// The iliac crest from the ASIS over the iliac tubercle to the PSIS.
const std::array<V, 6> crest = {asis, V(25, 993, 140), iliac_crest, V(-52, 1015, 133), V(-86, 1004, 95), psis};
const V supra_acetabular{-25, 915, 105}, aiis{45, 925, 110};
const V ischial_tuberosity_centre{-38, 815, 62};
constexpr double ischial_tuberosity_radius = 11.0;
const V symphysis_centre{45, 858, 14}, symphysis_radii{10, 18, 9};
const V pubic_tubercle_centre{46, 874, 24};
const V socket_opening = V(0.3, -0.5, 0.8).normalized();  // lateral, inferior, anterior

double hemipelvis(const V& p) {
  // The iliac blade: a fan of slabs from above the acetabulum to the
  // crest, curved as the crest is, the crest itself thickened; behind, the
  // auricular part down to the PIIS; in front, the AIIS.
  double d = plate_distance(p, supra_acetabular, crest[0], crest[1], 4.0);
  for (std::size_t i = 1; i + 1 < crest.size(); ++i) {
    d = smooth_union(d, plate_distance(p, supra_acetabular, crest[i], crest[i + 1], 4.0), 10);
  }
  d = smooth_union(d, plate_distance(p, psis, piis, supra_acetabular, 5), 12);
  d = smooth_union(d, plate_distance(p, asis, supra_acetabular, aiis, 5), 12);
  for (std::size_t i = 0; i + 1 < crest.size(); ++i) {
    d = smooth_union(d, round_cone_distance(p, crest[i], crest[i + 1], i == 0 ? 7 : 8, 8), 10);
  }
  d = smooth_union(d, round_cone_distance(p, psis, piis, 9, 9), 12);
  // The acetabular body, the pubis and the ischium.
  d = smooth_union(d, ellipsoid_distance(p, hip_centre + V(-6, 14, 6), {32, 36, 24}), 12);
  d = smooth_union(d, round_cone_distance(p, hip_centre + V(20, -10, -22), {46, 866, 12}, 13, 10), 10);
  d = smooth_union(d, ellipsoid_distance(p, symphysis_centre, symphysis_radii), 6);
  d = smooth_union(d, sphere_distance(p, pubic_tubercle_centre, 4), 4);
  d = smooth_union(d, round_cone_distance(p, {42, 845, 14}, {-25, 812, 52}, 8, 9), 8);
  d = smooth_union(d, round_cone_distance(p, hip_centre + V(-22, -25, -8), ischial_tuberosity_centre, 14,
                                           ischial_tuberosity_radius), 8);
  // The socket: the joint space around the head, open toward the neck.
  const V from_centre = p - hip_centre;
  const double opening = std::max(from_centre.norm() - 40.0, 2.0 - from_centre.dot(socket_opening));
  d = std::max(d, -(from_centre.norm() - socket_radius));
  d = smooth_subtraction(d, opening, 3);
  return d;
}

double right_bone(Bone bone, const V& p) {
  switch (bone) {
    case Bone::hemipelvis: return hemipelvis(p);
    case Bone::femur: return femur(p);
    case Bone::patella: return patella(p);
    case Bone::tibia: return tibia(p);
    case Bone::fibula: return fibula(p);
    case Bone::talus: return talus(p);
    case Bone::calcaneus: return calcaneus(p);
    case Bone::forefoot: return forefoot(p);
  }
  return 1e9;
}

// The regions the boxes are searched in (right side), mm.
Eigen::AlignedBox3d search_region(Bone bone) {
  switch (bone) {
    case Bone::hemipelvis: return {V(-140, 780, -5), V(90, 1040, 170)};
    case Bone::femur: return {V(-70, 460, 40), V(60, 920, 170)};
    case Bone::patella: return {V(25, 480, 60), V(70, 560, 125)};
    case Bone::tibia: return {V(-50, 60, 40), V(50, 490, 140)};
    case Bone::fibula: return {V(-50, 55, 105), V(10, 450, 155)};
    case Bone::talus: return {V(-45, 40, 70), V(60, 90, 120)};
    case Bone::calcaneus: return {V(-80, 0, 75), V(40, 55, 135)};
    case Bone::forefoot: return {V(35, -5, 45), V(195, 75, 145)};
  }
  return {};
}

}  // namespace

char side_letter(Side side) { return side == Side::right ? 'R' : 'L'; }

std::string_view bone_word(Bone bone) {
  switch (bone) {
    case Bone::hemipelvis: return "iliac";
    case Bone::femur: return "femur";
    case Bone::patella: return "patella";
    case Bone::tibia: return "tibia";
    case Bone::fibula: return "fibula";
    case Bone::talus: return "talus";
    case Bone::calcaneus: return "calcaneus";
    case Bone::forefoot: return "forefoot";
  }
  return "";
}

std::string bone_model_name(Bone bone, Side side) {
  return std::string(bone_word(bone)) + (side == Side::right ? "_r" : "_l");
}

std::optional<BoneModelId> bone_model_of(std::string_view name) {
  for (Bone bone : all_bones) {
    for (Side side : {Side::right, Side::left}) {
      if (name == bone_model_name(bone, side)) return BoneModelId{bone, side};
    }
  }
  return std::nullopt;
}

double bone_distance(Bone bone, Side side, const Eigen::Vector3d& p) {
  return right_bone(bone, side == Side::right ? p : mirrored(p));
}

Eigen::Vector3d interior_point(Bone bone, Side side) {
  const auto right = [&]() -> V {
    switch (bone) {
      case Bone::hemipelvis: return supra_acetabular;
      case Bone::femur: return hip_centre;
      case Bone::patella: return patella_centre;
      case Bone::tibia: return plateau_centre;
      case Bone::fibula: return fibular_head_centre;
      case Bone::talus: return talus_centre;
      case Bone::calcaneus: return {-15, 30, 104};
      case Bone::forefoot: return {84, 44, 92};
    }
    return V::Zero();
  }();
  return on_side(right, side);
}

Eigen::AlignedBox3d bone_box(Bone bone, Side side) {
  // Found once by sampling each right bone on a 2 mm grid over its search
  // region (a margin of 2 mm beyond the last inside sample covers the step).
  static std::once_flag once;
  static std::array<Eigen::AlignedBox3d, all_bones.size()> boxes;
  std::call_once(once, [] {
    for (std::size_t b = 0; b < all_bones.size(); ++b) {
      const Eigen::AlignedBox3d region = search_region(all_bones[b]);
      Eigen::AlignedBox3d box;
      constexpr double step = 2.0;
      for (double x = region.min().x(); x <= region.max().x(); x += step) {
        for (double y = region.min().y(); y <= region.max().y(); y += step) {
          for (double z = region.min().z(); z <= region.max().z(); z += step) {
            if (right_bone(all_bones[b], V(x, y, z)) < 0) box.extend(V(x, y, z));
          }
        }
      }
      boxes[b] = Eigen::AlignedBox3d(box.min() - V::Constant(4), box.max() + V::Constant(4));
    }
  });
  const Eigen::AlignedBox3d right = boxes[static_cast<std::size_t>(bone)];
  if (side == Side::right) return right;
  return {V(right.min().x(), right.min().y(), -right.max().z()), V(right.max().x(), right.max().y(), -right.min().z())};
}

BoneTissue bone_tissue(Bone bone, Side side, const Eigen::Vector3d& p_any) {
  const V p = side == Side::right ? p_any : mirrored(p_any);
  // Long bones: s runs 0 at the distal end to 1 at the proximal end; the
  // diaphysis (epiphysis 0) is its middle, the epiphyses fade in over 15 %.
  const auto long_bone = [&](double distal_y, double proximal_y, double thickness) {
    const double s = std::clamp((p.y() - distal_y) / (proximal_y - distal_y), 0.0, 1.0);
    const auto smoothstep = [](double edge0, double edge1, double x) {
      const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
      return t * t * (3 - 2 * t);
    };
    const double epiphysis = std::max(smoothstep(0.30, 0.12, s), smoothstep(0.72, 0.88, s));
    return BoneTissue{1.2 + (thickness - 1.2) * (1.0 - epiphysis), epiphysis};
  };
  switch (bone) {
    case Bone::femur: return long_bone(478, 908, 5.5);
    case Bone::tibia: return long_bone(72, 471, 5.0);
    case Bone::fibula: return long_bone(66, 437, 2.5);
    default: return BoneTissue{1.2, 1.0};
  }
}

double body_distance(const Eigen::Vector3d& p) {
  const V q(p.x(), p.y(), std::abs(p.z()));  // symmetric
  double d = ellipsoid_distance(q, {-25, 930, 0}, {135, 120, 185});
  d = smooth_union(d, round_cone_distance(q, {-5, 880, 100}, {-5, 520, 95}, 90, 55), 40);
  d = smooth_union(d, round_cone_distance(q, {-5, 520, 95}, {-10, 140, 98}, 55, 32), 30);
  d = smooth_union(d, round_cone_distance(q, {-10, 140, 98}, {-14, 60, 98}, 32, 34), 20);
  d = smooth_union(d, round_cone_distance(q, {-40, 30, 103}, {150, 22, 95}, 40, 26), 30);
  return d;
}

namespace {

/// Where the ray from `inside` along `direction` leaves the right bone: a
/// landmark palpated as the bone's extreme in that direction.
V on_surface(Bone bone, const V& inside, const V& direction) {
  const V u = direction.normalized();
  double low = 0.0, high = 0.5;
  while (right_bone(bone, inside + high * u) < 0.0 && high < 200.0) {
    low = high;
    high *= 2.0;
  }
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (low + high);
    (right_bone(bone, inside + middle * u) < 0.0 ? low : high) = middle;
  }
  return inside + 0.5 * (low + high) * u;
}

}  // namespace

std::map<std::string, Eigen::Vector3d, std::less<>> standing_landmarks(double scale) {
  // Right-side positions, each where a ray from inside a bone leaves it; the
  // left ones are their mirror images.
  struct Palpation {
    const char* acronym;
    Bone bone;
    V inside;
    V direction;
  };
  const V x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const std::vector<Palpation> palpations = {
      // pelvis (Table 6 body 1)
      {"AS", Bone::hemipelvis, asis, x},
      {"PS", Bone::hemipelvis, psis, -x},
      {"IT", Bone::hemipelvis, ischial_tuberosity_centre, -y},
      {"PY", Bone::hemipelvis, symphysis_centre, -z},
      {"PP", Bone::hemipelvis, pubic_tubercle_centre, y},
      {"IC", Bone::hemipelvis, iliac_crest, y},
      {"PI", Bone::hemipelvis, piis, -x},
      // femur (body 2)
      {"GT", Bone::femur, trochanter_centre, z},
      {"AT", Bone::femur, adductor_tubercle_centre, -z},
      {"ME", Bone::femur, medial_epicondyle_centre, -z},
      {"LE", Bone::femur, lateral_epicondyle_centre, z},
      {"MP", Bone::femur, medial_condyle_centre, -x},
      {"LP", Bone::femur, lateral_condyle_centre, -x},
      {"MC", Bone::femur, medial_condyle_centre, -y},
      {"LC", Bone::femur, lateral_condyle_centre, -y},
      // tibia and fibula (body 3)
      {"TT", Bone::tibia, tuberosity_centre, x},
      {"MR", Bone::tibia, plateau_centre, -z},
      {"LR", Bone::tibia, plateau_centre, z},
      {"YT", Bone::tibia, eminence_centre, y},
      {"MM", Bone::tibia, medial_malleolus_tip, -z},
      {"HF", Bone::fibula, fibular_head_centre, z},
      {"LM", Bone::fibula, lateral_malleolus_centre, z},
      // foot (body 4)
      {"CA", Bone::calcaneus, calcaneus_back, -x},
      {"ST", Bone::calcaneus, sustentaculum_centre, -z},
      {"PT", Bone::calcaneus, peroneal_tubercle_centre, z},
      {"TN", Bone::forefoot, navicular_tuberosity_centre, -z},
      {"FM", Bone::forefoot, metatarsals[0].head, -z},
      {"SM", Bone::forefoot, metatarsals[1].head, y},
      {"VM", Bone::forefoot, metatarsals[4].head, z},
      {"VT", Bone::forefoot, fifth_tuberosity_centre, z},
      // patella (body 5): apex, medial and lateral borders, and P1-P4 on the
      // anterior face: P1 and P2 inferior, P1 to the subject's right (lateral
      // here, medial on the left: the §7.3 patella recipe is not mirrored),
      // P3 superior on the midline, P4 the most anterior point.
      {"PA", Bone::patella, patella_centre, -y},
      {"PM", Bone::patella, patella_centre, -z},
      {"PL", Bone::patella, patella_centre, z},
      {"P1", Bone::patella, patella_centre, {0.5, -0.6, 0.6}},
      {"P2", Bone::patella, patella_centre, {0.5, -0.6, -0.6}},
      {"P3", Bone::patella, patella_centre, {0.5, 0.85, 0}},
      {"P4", Bone::patella, patella_centre, x},
  };
  std::map<std::string, Eigen::Vector3d, std::less<>> landmarks;
  const auto add = [&](const std::string& acronym, const V& right) {
    landmarks["R" + acronym] = scale * right;
    landmarks["L" + acronym] = scale * mirrored(right);
  };
  for (const Palpation& p : palpations) add(p.acronym, on_surface(p.bone, p.inside, p.direction));
  add("AC", hip_centre);  // the acetabulum's and the femoral head's centre
  add("FH", hip_centre);
  // The patella's P1/P2 are named by the subject's right/left, not mirrored.
  std::swap(landmarks["LP1"], landmarks["LP2"]);
  landmarks["IS2"] = scale * V(-118, 962, 0);  // the second sacral spinous process (no sacrum is modelled)
  landmarks["IPY"] = scale * V(symphysis_centre.x(), symphysis_centre.y(), 0);
  return landmarks;
}

FootContacts foot_contacts(Side side, double scale) {
  return {scale * on_side({-45, ground_height, 104}, side), scale * on_side({165, ground_height, 86}, side)};
}

const std::vector<FiducialBall>& fiducials() {
  static const std::vector<FiducialBall> balls = [] {
    // Right-side balls: a name, the bone, a point inside it and the pin's
    // direction; the pin enters where that ray leaves the bone, and the
    // ball sits 14 mm out along it.
    struct Ball {
      const char* name;
      Bone bone;
      V inside;
      V direction;
    };
    const std::array<Ball, 7> right = {{
        {"FE1", Bone::femur, {-6, 530, 100}, {0, 0.2, 1}},           // lateral distal femur
        {"FE2", Bone::femur, {-8, 532, 80}, {0, 0.3, -1}},           // medial distal femur
        {"FE3", Bone::femur, {0, 560, 96}, {1, 0.4, 0.2}},           // anterior distal femur
        {"TI1", Bone::tibia, {-2, 420, 94}, {0.4, -0.2, 1}},         // lateral proximal tibia
        {"TI2", Bone::tibia, {-2, 425, 94}, {0.3, -0.3, -1}},        // medial proximal tibia
        {"IL1", Bone::hemipelvis, iliac_crest, {0.2, 0.6, 1}},      // iliac crest (dataset1 only)
        {"CA1", Bone::calcaneus, {-40, 26, 104}, {-0.3, 0, 1}},      // lateral calcaneus (dataset2 only)
    }};
    std::vector<FiducialBall> all;
    for (Side side : {Side::right, Side::left}) {
      for (const Ball& ball : right) {
        const V base = on_surface(ball.bone, ball.inside, ball.direction);
        FiducialBall f;
        f.name = std::string(1, side_letter(side)) + ball.name;
        f.bone = ball.bone;
        f.side = side;
        f.pin_base = on_side(base, side);
        f.centre = on_side(base + 14.0 * ball.direction.normalized(), side);
        f.radius = 2.5;
        all.push_back(f);
      }
    }
    return all;
  }();
  return balls;
}

}  // namespace vakhum::synthetic
