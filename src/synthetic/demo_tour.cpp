// `vakhum demo`'s tour of the guide's chapters on the synthetic subject
// (synthetic/demo_tour.h). Each chapter reads the repository as a user
// would and compares what it finds with DOC/truth.json.
#include "vakhum/synthetic/demo_tour.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vakhum/database/catalog.h"
#include "vakhum/database/index_repository.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/mesh_quality.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/find_fiducials.h"
#include "vakhum/imaging/png_writer.h"
#include "vakhum/imaging/reslice.h"
#include "vakhum/imaging/slice_overlay.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/imaging/window_level.h"
#include "vakhum/io/number_format.h"
#include "vakhum/kinematics/joint_angle_plot.h"
#include "vakhum/kinematics/joint_angles.h"
#include "vakhum/kinematics/joint_angles_csv.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/pose_table.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/simulation.h"
#include "vakhum/kinematics/smoothing.h"
#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/animation.h"
#include "vakhum/skeleton/bone_names.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/fiducial_alignment.h"
#include "vakhum/skeleton/gltf.h"
#include "vakhum/skeleton/hanim_vrml.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/skeleton/skeleton_vrml.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/model_resolution.h"
#include "vakhum/synthetic/anatomy.h"
#include "vakhum/synthetic/subject_tables.h"
#include "vakhum/synthetic/write_subject.h"

namespace vakhum::synthetic {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using V = Eigen::Vector3d;

std::string subj() { return "subj" + std::string(subject_name.substr(7)); }

std::string mm(double value, int decimals = 2) {
  std::string text;
  append_fixed(text, value, decimals);
  return text;
}

RigidTransform transform_of(const json& rows) {
  RigidTransform t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.rotation(r, c) = rows[r][c].get<double>();
    t.translation(r) = rows[r][3].get<double>();
  }
  return t;
}

V vector_of(const json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

fs::path model_path(const fs::path& root, Bone bone, Side side, const char* resolution) {
  const std::string name = bone_model_name(bone, side);
  return root / "DATA/vakhum_stl" / (subj() + "_" + name + "_" + resolution + ".zip") / (name + ".stl");
}

double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

struct Context {
  fs::path root, output;
  json truth;
  std::vector<CtDatasetPlan> plans;  // from truth: standing_to_ct and slices
  std::vector<Volume> volumes;       // read back from the DICOM zips, dataset1 first
  DemoTour tour;
  std::function<void(std::string_view, std::size_t, std::size_t)> progress;

  void line(const char* chapter, std::string text, bool within_goal = true) {
    tour.chapters.push_back({chapter, std::move(text), within_goal});
  }
  fs::path product(const std::string& name) {
    tour.files.push_back(output / name);
    return output / name;
  }
};

// ---- chapter I: the catalog ----------------------------------------------

void catalog_chapter(Context& c) {
  const IndexSummary index = index_repository(c.root, {});
  const std::vector<CheckProblem> problems = check_repository(c.root, {});
  const std::unique_ptr<const Catalog> catalog = open_catalog(default_catalog_path(c.root).string(), true);
  std::size_t complete = 0, entries = 0;
  std::string first_missing;
  for (const CatalogEntry& e : catalog->entries()) {
    ++entries;
    const NameFacts& f = e.facts;
    const std::string section = f.section.value_or("");
    bool ok = section == "doc" || f.subject == std::string(subject_name);
    if (section == "vakhum_dicom") ok &= f.dataset.has_value() && f.sequence.has_value();
    if (section == "vakhum_stl" || section == "vakhum_surf" || section == "vakhum_vrml") {
      ok &= f.bone.has_value() && f.side.has_value() && f.resolution.has_value();
    }
    if (section == "vakhum_fem") ok &= f.bone.has_value() && f.side.has_value() && f.level.has_value();
    if (section == "vakhum_pgd_invivo") ok &= f.task.has_value();
    if (section == "vakhum_pgd_register") {
      ok &= f.task.has_value() && f.registered_to == std::string(registered_subject_name) && f.smoothed.has_value();
    }
    if (section == "vakhum_simulation") ok &= f.simulation.has_value() && f.smoothed.has_value();
    if (section == "vakhum_landmarks") ok &= f.role.has_value();
    if (ok) {
      ++complete;
    } else if (first_missing.empty()) {
      first_missing = e.path;
    }
  }
  c.line("I", "catalogued " + std::to_string(entries) + " entries in " + std::to_string(index.sections.size()) +
                  " sections; every fact of the names recovered for " + std::to_string(complete) + "/" +
                  std::to_string(entries) + (first_missing.empty() ? "" : " (first miss: " + first_missing + ")") +
                  "; db check: " + std::to_string(problems.size()) + " problem(s)",
         complete == entries && problems.empty() && index.problems.empty());
}

// ---- chapter II: CT --------------------------------------------------------

void ct_chapter(Context& c) {
  const DicomScan scan = scan_dicom(c.root / "DATA/vakhum_dicom");
  std::vector<CtDataset> datasets = group_ct_datasets(scan.slices);
  // dataset1 is the one whose slices reach the iliac crest (its z range in truth.json).
  std::sort(datasets.begin(), datasets.end(),
            [](const CtDataset& a, const CtDataset& b) { return a.last_position > b.last_position; });
  double worst_z = 0;
  std::string counts;
  for (std::size_t d = 0; d < datasets.size() && d < c.plans.size(); ++d) {
    std::vector<std::string> problems;
    c.volumes.push_back(load_volume(datasets[d], problems));
    const Volume& v = c.volumes.back();
    const CtDatasetPlan& plan = c.plans[d];
    if (v.slices != plan.slice_z.size()) worst_z = 1e9;
    for (std::size_t k = 0; k < std::min(v.slices, plan.slice_z.size()); ++k) {
      worst_z = std::max(worst_z, std::abs(v.origin.z() + v.slice_offsets[k] - plan.slice_z[k]));
    }
    counts += (counts.empty() ? "" : ", ") + std::string("dataset") + std::to_string(d + 1) + " " +
              std::to_string(datasets[d].series.size()) + " sequences " + std::to_string(v.slices) + " slices";
  }
  // Figure 1: the frontal slice through the right femoral head, with the femur's contour.
  const V head_ct = c.plans[0].standing_to_ct(vector_of(c.truth["landmarks_standing"]["RFH"]));
  const Volume& up = c.volumes.at(0);
  const SliceImage image = reslice(up, standard_plane(up, PlaneKind::frontal, head_ct.y()), {});
  const TriMesh femur = read_mesh(model_path(c.root, Bone::femur, Side::right, "full"));
  const std::vector<SliceContour> contours = slice_contours(image, femur, "femur_r.stl", overlay_colour(0));
  const RigidTransform ct_to_standing = inverse(c.plans[0].standing_to_ct);
  double worst = 0;
  std::size_t points = 0;
  for (const SliceContour& contour : contours) {
    for (const V& p : contour.contour.points) {
      worst = std::max(worst, std::abs(bone_distance(Bone::femur, Side::right, ct_to_standing(p))));
      ++points;
    }
  }
  write_png_rgb8(c.product(std::string(subject_name) + "_frontal.png"), image.width, image.height,
                 draw_contours(image.width, image.height, apply_window(image.hu, parse_window("bone")), contours));
  c.line("II", counts + " read back from the DICOM zips, slice positions within " + mm(worst_z, 4) +
                   " mm of the truth; frontal slice with the femur contour (" + std::to_string(points) +
                   " points) within " + mm(worst) + " mm of the analytic surface",
         worst_z < 1e-3 && worst < 2.5);
}

// ---- chapter III: bone models ---------------------------------------------

void bones_chapter(Context& c) {
  double worst = 0, worst_diagonal = 0;
  std::size_t closed = 0, models = 0, full_facets = 0, table2_ok = 0;
  std::string worst_bone;
  for (Side side : {Side::right, Side::left}) {
    for (Bone bone : all_bones) {
      const TriMesh full = read_mesh(model_path(c.root, bone, side, "full"));
      const int d = dataset_of(bone) - 1;
      const RigidTransform ct_to_standing = inverse(c.plans[static_cast<std::size_t>(d)].standing_to_ct);
      double bone_worst = 0;
      for (const V& v : full.vertices) {
        bone_worst = std::max(bone_worst, std::abs(bone_distance(bone, side, ct_to_standing(v))));
      }
      if (bone_worst > worst) {
        worst = bone_worst;
        worst_bone = bone_model_name(bone, side);
      }
      const MeshReport report = check_mesh(full);
      if (report.boundary_edge_count == 0 && report.non_manifold_edge_count == 0) ++closed;
      ++models;
      full_facets += full.triangles.size();
      const std::string word = bone == Bone::forefoot ? "foot" : std::string(bone_word(bone));
      const TriMesh small = read_mesh(model_path(c.root, bone, side, "small"));
      if (small.triangles.size() <= model_resolution_facets(word, ModelResolution::small)) {
        ++table2_ok;
      }
    }
  }
  for (const CtDatasetPlan& plan : c.plans) {
    worst_diagonal = std::max(worst_diagonal, std::sqrt(2 * plan.pixel_spacing * plan.pixel_spacing + 1.0));
  }
  c.line("III", std::to_string(models) + " full models (" + std::to_string(full_facets) + " facets), " +
                    std::to_string(closed) + " closed and manifold; Hausdorff to the analytic surfaces " + mm(worst) +
                    " mm (" + worst_bone + "; the goal: 1 voxel diagonal, " + mm(worst_diagonal) +
                    " mm at 1 mm slices); small models at Table 2's counts: " + std::to_string(table2_ok) + "/" +
                    std::to_string(models),
         closed == models && table2_ok == models && worst <= worst_diagonal);
}

// ---- chapter IV: FE ---------------------------------------------------------

void fe_chapter(Context& c) {
  const json& levels = c.truth["fe_levels"];
  if (levels.empty()) return;
  // The right femur's finest level if it was meshed, else the first bone's.
  const bool has_femur =
      std::any_of(levels.begin(), levels.end(), [](const json& l) { return l["bone"] == "femur_r"; });
  const std::string name = has_femur ? "femur_r" : levels.front()["bone"].get<std::string>();
  int level = 0;
  for (const json& l : levels) {
    if (l["bone"] == name) level = std::max(level, l["level"].get<int>());
  }
  const std::optional<BoneModelId> model = bone_model_of(name);
  if (!model) {
    throw InputError((c.root / "DOC/truth.json").string() + ": fe_levels names no bone model: '" + name + "'");
  }
  const auto [bone, side] = *model;
  const FeMesh mesh = read_fe_mesh(c.root / "DATA/vakhum_fem" / (subj() + "_fem.zip") /
                                   (name + "_level" + std::to_string(level) + ".neu"));
  const TriMesh surface = read_mesh(model_path(c.root, bone, side, "full"));
  const FeQuality quality = fe_quality(mesh, &surface);
  // The analytic volume of the bone, midpoint rule on a 1 mm grid.
  const Eigen::AlignedBox3d box = bone_box(bone, side);
  double analytic = 0;
  for (double x = box.min().x() + 0.5; x < box.max().x(); x += 1.0) {
    for (double y = box.min().y() + 0.5; y < box.max().y(); y += 1.0) {
      for (double z = box.min().z() + 0.5; z < box.max().z(); z += 1.0) {
        if (bone_distance(bone, side, V(x, y, z)) < 0) analytic += 1.0;
      }
    }
  }
  const double to_surface = 100.0 * (quality.surface->volume_ratio - 1.0);
  const double surface_to_analytic = 100.0 * (quality.surface->surface_volume - analytic) / analytic;
  c.line("IV", std::to_string(levels.size()) + " meshes; " + name + " level " + std::to_string(level) + ": " +
                   std::to_string(mesh.elements.size()) +
                   " hexahedra, " + std::to_string(mesh.materials.size()) + " BONEMAT materials, min scaled Jacobian " +
                   mm(quality.scaled_jacobian_min) + "; volume " + mm(to_surface) + " % of the surface model's (goal 1 %)" +
                   ", boundary Hausdorff " + mm(quality.surface->hausdorff) + " mm; the surface model holds " +
                   mm(surface_to_analytic) + " % more than the analytic bone (the 250 HU threshold lies outside the" +
                   " partial-volume edge)",
         std::abs(to_surface) < 1.0 && quality.scaled_jacobian_min >= 0.2);
}

// ---- chapter V: the skeleton ------------------------------------------------

void skeleton_chapter(Context& c) {
  const FiducialScan up = find_fiducials(c.volumes.at(0));
  const FiducialScan low = find_fiducials(c.volumes.at(1));
  const FiducialAlignment found = align_fiducials_low_to_up(low.fiducials, up.fiducials);
  const RigidTransform truth = transform_of(c.truth["low_to_up"]["matrix"]);
  const double angle = rotation_angle_deg(found.low_to_up.rotation, truth.rotation);
  // The displacement error where the data is: at the matched balls.
  double shift = 0;
  for (const FiducialPair& pair : found.pairs) {
    const V p = low.fiducials[pair.low].centre;
    shift = std::max(shift, (found.low_to_up(p) - truth(p)).norm());
  }
  // The full skeleton, the lower bones carried by the alignment file's C.
  const Alignment alignment =
      read_alignment(c.root / "DATA/vakhum_landmarks" / (subj() + "_landmarks.zip") / (subj() + "_alignment.txt"));
  std::vector<fs::path> upper, lower;
  for (Side side : {Side::right, Side::left}) {
    for (Bone bone : all_bones) {
      (dataset_of(bone) == 1 ? upper : lower).push_back(model_path(c.root, bone, side, "small"));
    }
  }
  const fs::path skeleton = c.product(std::string(subject_name) + "_skeleton.wrl");
  for (const fs::path& written : write_skeleton_vrml(upper, lower, alignment, skeleton)) {
    if (written != skeleton && std::find(c.tour.files.begin(), c.tour.files.end(), written) == c.tour.files.end()) {
      c.tour.files.push_back(written);
    }
  }
  c.line("V", std::to_string(up.fiducials.size()) + " + " + std::to_string(low.fiducials.size()) +
                  " fiducials found, " + std::to_string(found.pairs.size()) + " matched (RMS " + mm(found.rms, 3) +
                  " mm); C_low->up recovered within " + mm(angle, 4) + " deg and " + mm(shift, 3) +
                  " mm at the balls (goal 0.05 deg, 0.1 mm); skeleton VRML with the alignment applied",
         angle <= 0.05 && shift <= 0.1);
}

// ---- chapter VI: kinematics --------------------------------------------------

void kinematics_chapter(Context& c) {
  const std::string name = "vakhum_" + subj() + "walking";
  const Trial trial = read_pgd(c.root / "DATA/vakhum_pgd_invivo" / (subj() + "_pgd_invivo.zip") / (name + ".pgd"));
  std::vector<std::string> segments(segment_codes.begin(), segment_codes.end());
  write_pose_table_csv(trial, segments, c.product(name + "_poses.csv"));
  const JointAngles angles = joint_angles(trial, {Side::right, Side::left});
  write_joint_angles_csv(c.product(name + "_angles.csv"), angles);
  write_joint_angle_plot(c.product(name + "_angles.svg"), angles, name + ": hip, knee and ankle angles");
  double worst = 0;
  for (const JointAngleSeries& s : angles.series) {
    const json& truth = c.truth["joint_angles"][std::string(side_name(s.side))][std::string(joint_name(s.joint))];
    for (std::size_t f = 0; f < s.flexion.size(); ++f) {
      worst = std::max({worst, std::abs(s.flexion[f] - truth["flexion"][f].get<double>()),
                        std::abs(s.adduction[f] - truth["adduction"][f].get<double>()),
                        std::abs(s.rotation[f] - truth["rotation"][f].get<double>())});
    }
  }
  // Eq. 9: the bones into the trial's reference posture, then in motion.
  const RegistrationTable table = read_registration_table(c.root / "DATA/vakhum_landmarks" /
                                                          (subj() + "_landmarks.zip") / (subj() + "_registration.tsv"));
  std::vector<PosedBone> posed;
  for (Side side : {Side::right, Side::left}) {
    for (Bone bone : all_bones) {
      const std::string bone_name = bone_model_name(bone, side);
      const std::string segment = table3_segment_of(*find_bone(bone_name));
      PosedBone p{bone_name, pgd_segment_of(segment), read_mesh(model_path(c.root, bone, side, "small"))};
      const RigidTransform eq9 = ct_to_kinematics(table, subject_name, segment);
      for (V& v : p.mesh.vertices) v = eq9(v);
      posed.push_back(std::move(p));
    }
  }
  const Trial smoothed = smooth_trial(trial, 6.0);
  write_gltf_binary(bone_animation(smoothed, name, posed), AnimationStyle::bones, c.product(name + "_bon_sm.glb"));
  write_hanim_vrml(segment_animation(trial, name), AnimationStyle::segments, c.product(name + "_seg.wrl"));
  // Every CAL landmark against its palpated CT position taken by Eq. 9.
  const fs::path landmarks = c.root / "DATA/vakhum_landmarks" / (subj() + "_landmarks.zip");
  std::map<std::string, const CalRecord*, std::less<>> cal_of;
  for (const CalRecord* r : calibration_landmarks(trial)) cal_of[r->landmark] = r;
  // The Table 3 segment of each PGD segment (the patellae move with the thighs, but have their own rows).
  std::map<std::string, std::string, std::less<>> table3_of;
  for (std::string_view t3 : table3_segments) {
    if (!t3.ends_with("patella")) table3_of[pgd_segment_of(t3)] = std::string(t3);
  }
  double eq9_worst = 0;
  std::size_t compared = 0;
  for (const CtDatasetPlan& plan : c.plans) {
    for (const char* side : {"right", "left"}) {
      const LandmarkTable palpated = read_landmark_table(landmarks / (subj() + "_dataset" + std::to_string(plan.number) +
                                                                     "_landmarks_" + side + ".txt"));
      for (const LandmarkRow& row : palpated.rows) {
        const std::string segment = segment_of_landmark(row.name);
        const auto cal = cal_of.find(row.name);
        const UrpRecord* urp = find_urp(trial, segment);
        if (segment.empty() || cal == cal_of.end() || urp == nullptr) continue;
        // The landmark's bone is in this dataset's frame only if its segment's is.
        const std::string& table3 = table3_of.at(segment);
        const bool upper = table3 == "pelvis" || table3.ends_with("thigh");
        if (upper != (plan.number == 1)) continue;
        const V in_reference = ct_to_kinematics(table, subject_name, table3)(row.position);
        eq9_worst = std::max(eq9_worst, (technical_to_global(*urp)(cal->second->position) - in_reference).norm());
        ++compared;
      }
    }
  }
  c.line("VI", std::to_string(angles.frames) + " frames: poses, joint angles of both sides within " + mm(worst, 3) +
                   " deg of the truth (marker noise " + mm(c.truth["trials"][0]["marker_noise_mm"].get<double>(), 1) +
                   " mm); Eq. 9 puts " + std::to_string(compared) + " palpated landmarks on the PGD's CAL within " +
                   mm(eq9_worst, 4) + " mm; bones in motion (.glb) and H-Anim VRML",
         eq9_worst <= 0.1);
}

// ---- chapter VII: anatomical frames ------------------------------------------

void frames_chapter(Context& c) {
  // The landmark files: dataset1's as they are, dataset2's through C into dataset1's frame.
  const fs::path landmarks = c.root / "DATA/vakhum_landmarks" / (subj() + "_landmarks.zip");
  const Alignment alignment = read_alignment(landmarks / (subj() + "_alignment.txt"));
  LandmarkTable all;
  for (int dataset : {1, 2}) {
    for (const char* side : {"right", "left"}) {
      LandmarkTable t = read_landmark_table(landmarks / (subj() + "_dataset" + std::to_string(dataset) + "_landmarks_" +
                                                         side + ".txt"));
      if (dataset == 2) t = align_landmarks(t, alignment.matrix);
      for (const LandmarkRow& row : t.rows) {
        const bool upper_body = row.body == 1 || row.body == 2 || row.body == 5 || row.body == 6 || row.body == 9;
        if (upper_body != (dataset == 1)) continue;
        all.rows.push_back(row);
      }
    }
  }
  std::sort(all.rows.begin(), all.rows.end(), [](const LandmarkRow& a, const LandmarkRow& b) { return a.number < b.number; });
  const std::vector<AnatomicalFrame> found = anatomical_frames(all, Protocol::virtual_palpation);
  // The analytic frames: from the standing landmarks, into dataset1's frame.
  std::map<std::string, V, std::less<>> truth_landmarks;
  for (const auto& [name, position] : c.truth["landmarks_standing"].items()) truth_landmarks[name] = vector_of(position);
  const LandmarkTable standing = table6_layout(truth_landmarks);
  const std::vector<AnatomicalFrame> analytic = anatomical_frames(standing, Protocol::virtual_palpation);
  const RigidTransform standing_to_up = c.plans[0].standing_to_ct;
  double angle = 0, shift = 0;
  for (std::size_t i = 0; i < found.size() && i < analytic.size(); ++i) {
    const RigidTransform expected = compose(standing_to_up, analytic[i].anatomical_to_table);
    angle = std::max(angle, rotation_angle_deg(found[i].anatomical_to_table.rotation, expected.rotation));
    shift = std::max(shift, (found[i].anatomical_to_table.translation - expected.translation).norm());
  }
  c.line("VII", std::to_string(found.size()) + " anatomical frames (Eq. 10-12) from the landmark files, within " +
                    mm(angle, 6) + " deg and " + mm(shift, 6) + " mm of the analytic frames",
         found.size() == 9 && angle < 1e-3 && shift < 1e-3);
}

}  // namespace

DemoTour run_demo_tour(const fs::path& root, const fs::path& output,
                       const std::function<void(std::string_view, std::size_t, std::size_t)>& progress) {
  Context c;
  c.root = root;
  c.output = output;
  c.progress = progress;
  std::ifstream in(root / "DOC/truth.json");
  c.truth = json::parse(in);
  for (const json& d : c.truth["ct"]) {
    CtDatasetPlan plan;
    plan.number = d["dataset"].get<int>();
    plan.standing_to_ct = transform_of(d["standing_to_ct"]);
    plan.pixel_spacing = d["pixel_spacing_mm"].get<double>();
    for (const json& s : d["sequences"]) {
      const double first = s["first_z_mm"].get<double>(), thickness = s["thickness_mm"].get<double>();
      const std::size_t count = s["slices"].get<std::size_t>();
      for (std::size_t k = 0; k < count; ++k) plan.slice_z.push_back(first + static_cast<double>(k) * thickness);
    }
    std::sort(plan.slice_z.begin(), plan.slice_z.end());
    c.plans.push_back(plan);
  }
  const std::vector<std::pair<const char*, void (*)(Context&)>> chapters = {
      {"catalog", catalog_chapter}, {"CT", ct_chapter},         {"bone models", bones_chapter},
      {"FE", fe_chapter},           {"skeleton", skeleton_chapter}, {"kinematics", kinematics_chapter},
      {"frames", frames_chapter}};
  for (std::size_t i = 0; i < chapters.size(); ++i) {
    if (progress) progress(chapters[i].first, i, chapters.size());
    chapters[i].second(c);
  }
  if (progress) progress("done", chapters.size(), chapters.size());
  return c.tour;
}

}  // namespace vakhum::synthetic
