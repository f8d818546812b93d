// The previews of trials, landmarks and the skeleton (database/
// trial_preview.h, landmarks_preview.h, skeleton_preview.h), on a small
// tree laid out as the synthetic subject's (synthetic/write_subject.h): its
// landmark, alignment and Table 3 files, a short noise-free walk, and each
// bone as an octahedron around the construction's interior point of that
// bone, in its CT dataset's frame, at three sizes for the three resolutions.
// The truth is the construction's: the standing frame (the trial's
// reference posture), the gait generator's joint angles, and Eq. 5, Eq.
// 10-12 written out again here. The .glb files are read by VTK's
// vtkGLTFReader (/usr/bin/python3, python3-vtk9), never by our own code.
#include "vakhum/database/landmarks_preview.h"
#include "vakhum/database/skeleton_preview.h"
#include "vakhum/database/subject_inputs.h"
#include "vakhum/database/trial_preview.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../imaging/python_check.h"
#include "../test_support/scratch.h"
#include "../test_support/reference_kinematics.h"
#include "../test_support/skip.h"
#include "vakhum/database/index_repository.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_writer.h"
#include "vakhum/kinematics/joint_angles_csv.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/synthetic/subject_tables.h"
#include "vakhum/synthetic/write_subject.h"

namespace vakhum {
namespace {

namespace fs = std::filesystem;
using V = Eigen::Vector3d;
using json = nlohmann::json;
using synthetic::Bone;

// The octahedron's half-diagonal of each resolution, mm: which was chosen shows.
double half_size(const std::string& resolution) {
  return resolution == "small" ? 4.0 : resolution == "medium" ? 6.0 : 8.0;
}

TriMesh octahedron(const V& centre, double r) {
  TriMesh m;
  for (const V& d : {V(r, 0, 0), V(-r, 0, 0), V(0, r, 0), V(0, -r, 0), V(0, 0, r), V(0, 0, -r)}) {
    m.vertices.push_back(centre + d);
  }
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

std::string bone_file(Bone bone, Side side) {
  return std::string(synthetic::bone_word(bone)) + (side == Side::right ? "_r" : "_l");
}

struct PreviewTree {
  ScratchDirectory scratch;
  fs::path root = scratch / "tree";
  std::vector<synthetic::CtDatasetPlan> plans = synthetic::plan_ct_datasets({});
  synthetic::GaitTrial walking;
  std::unique_ptr<Catalog> catalog;

  PreviewTree() {
    const auto archive = [&](const std::string& relative, const std::vector<ZipOutputMember>& members) {
      fs::create_directories((root / relative).parent_path());
      write_zip_archive(root / relative, members);
    };
    // Chapters V and VII: landmarks of each dataset and side, C_low->up, Table 3.
    std::vector<ZipOutputMember> landmarks;
    for (const synthetic::CtDatasetPlan& plan : plans) {
      for (Side side : {Side::right, Side::left}) {
        landmarks.push_back({"subj901_dataset" + std::to_string(plan.number) + "_landmarks_" +
                                 (side == Side::right ? "right" : "left") + ".txt",
                             format_landmark_table(synthetic::palpated_landmarks(plan, side))});
      }
    }
    landmarks.push_back({"subj901_alignment.txt", format_alignment(synthetic::subject_alignment())});
    landmarks.push_back({"subj901_registration.tsv",
                         format_registration_table_tsv(synthetic::subject_registration("subject901", plans))});
    archive("DATA/vakhum_landmarks/subj901_landmarks.zip", landmarks);
    // Chapter III: every bone at three resolutions, in its dataset's CT frame.
    for (Bone bone : synthetic::all_bones) {
      for (Side side : {Side::right, Side::left}) {
        const V centre = plans[static_cast<std::size_t>(synthetic::dataset_of(bone) - 1)].standing_to_ct(
            synthetic::interior_point(bone, side));
        for (const std::string resolution : {"full", "medium", "small"}) {
          const fs::path stl = scratch / "bone.stl";
          write_mesh(octahedron(centre, half_size(resolution)), stl);
          archive("DATA/vakhum_stl/subj901_" + bone_file(bone, side) + "_" + resolution + ".zip",
                  {{bone_file(bone, side) + ".stl", read_file(stl)}});
        }
      }
    }
    // Chapter VI: a noise-free walk of 0.6 s, and the same registered to subject902.
    synthetic::GaitOptions options;
    options.duration_s = 0.6;
    options.noise_mm = 0.0;
    walking = synthetic::generate_gait_trial(synthetic::standing_subject(), options);
    archive("DATA/vakhum_pgd_invivo/subj901_pgd_invivo.zip", {{"vakhum_subj901walking.pgd", format_pgd(walking.trial)}});
    archive("DATA/vakhum_pgd_register/subj901-902_pgd_register.zip",
            {{"raw/vakhum_subj901-902walking.pgd", format_pgd(walking.trial)}});
    IndexOptions one_thread;
    one_thread.threads = 1;
    index_repository(root, one_thread);
    catalog = open_catalog(default_catalog_path(root).string(), true);
  }

  CatalogEntry entry(const std::string& path) const {
    const std::optional<CatalogEntry> e = catalog->entry(path);
    EXPECT_TRUE(e.has_value()) << path;
    return e ? *e : CatalogEntry{};
  }
  CatalogEntry walk() const { return entry("DATA/vakhum_pgd_invivo/subj901_pgd_invivo.zip/vakhum_subj901walking.pgd"); }
};

const PreviewTree& preview_tree() {
  static const PreviewTree t;
  return t;
}

// Each mesh primitive of a .glb as VTK's glTF reader gives it at `time_s`
// (node transforms and the animation applied): the centre of its box, mm,
// one "x y z" line per primitive, after a first line with the counts.
struct VtkScene {
  std::size_t nodes = 0, animations = 0, primitives = 0;
  std::vector<V> centres;
};

std::optional<VtkScene> vtk_scene(const std::string& glb, double time_s, const std::string& name) {
  const fs::path folder = preview_tree().scratch / ("vtk_" + name);
  fs::create_directories(folder);
  write_file_atomically(folder / "scene.glb", glb);
  std::ostringstream script;
  script << "import json, struct, sys, vtk\n"
            "r = vtk.vtkGLTFReader()\n"
            "r.SetFileName(sys.argv[0].replace('check.py', 'scene.glb'))\n"
            "r.UpdateInformation()\n"
            "n = r.GetNumberOfAnimations()\n"
            "for a in range(n): r.EnableAnimation(a)\n"
            "r.UpdateTimeStep("
         << time_s
         << ")\n"
            "data = open(sys.argv[0].replace('check.py', 'scene.glb'), 'rb').read()\n"
            "doc = json.loads(data[20:20 + struct.unpack_from('<I', data, 12)[0]])\n"
            "out = r.GetOutput()\n"
            "it = out.NewIterator(); it.InitTraversal(); centres = []\n"
            "while not it.IsDoneWithTraversal():\n"
            "    b = it.GetCurrentDataObject().GetBounds()\n"
            "    centres.append([(b[0] + b[1]) * 500, (b[2] + b[3]) * 500, (b[4] + b[5]) * 500])\n"
            "    it.GoToNextItem()\n"
            "print(len(doc['nodes']), n, len(centres))\n"
            "for c in centres: print(*c)\n";
  bool ok = false;
  const std::string out = test::run_python(folder, script.str(), ok);
  EXPECT_TRUE(ok) << out;
  if (!ok) return std::nullopt;
  std::istringstream lines(out);
  VtkScene scene;
  lines >> scene.nodes >> scene.animations >> scene.primitives;
  for (V c; lines >> c.x() >> c.y() >> c.z();) scene.centres.push_back(c);
  return scene;
}

// The nearest centre to `p` and its distance.
double nearest(const std::vector<V>& centres, const V& p) {
  double best = 1e300;
  for (const V& c : centres) best = std::min(best, (c - p).norm());
  return best;
}

TEST(SubjectInputs, one_mesh_per_bone_at_the_resolution_asked_and_the_subjects_tables) {
  const PreviewTree& t = preview_tree();
  for (const std::string resolution : {"small", "medium"}) {
    const std::vector<CatalogEntry> meshes = subject_bone_meshes(*t.catalog, "subject901", {resolution, "full"});
    ASSERT_EQ(meshes.size(), 16u);
    for (const CatalogEntry& m : meshes) {
      EXPECT_EQ(m.facts.resolution, resolution) << m.path;
      EXPECT_TRUE(m.path.ends_with(".stl")) << m.path;
    }
  }
  const std::optional<CatalogEntry> registration = subject_registration(*t.catalog, t.root, "subj901");
  ASSERT_TRUE(registration.has_value());
  EXPECT_EQ(registration->path, "DATA/vakhum_landmarks/subj901_landmarks.zip/subj901_registration.tsv");
  const std::optional<CatalogEntry> alignment = subject_alignment(*t.catalog, "subject901");
  ASSERT_TRUE(alignment.has_value());
  EXPECT_EQ(alignment->path, "DATA/vakhum_landmarks/subj901_landmarks.zip/subj901_alignment.txt");
  EXPECT_FALSE(subject_registration(*t.catalog, t.root, "subject902").has_value());
  EXPECT_TRUE(subject_bone_meshes(*t.catalog, "subject902", {"small"}).empty());
  EXPECT_EQ(trial_morphology(t.entry("DATA/vakhum_pgd_register/subj901-902_pgd_register.zip/raw/"
                                     "vakhum_subj901-902walking.pgd")),
            "subject902");
  EXPECT_EQ(trial_morphology(t.walk()), "subject901");
}

TEST(TrialPreview, bones_of_a_registered_trial_need_its_morphologys_tables) {
  const PreviewTree& t = preview_tree();
  const CatalogEntry registered =
      t.entry("DATA/vakhum_pgd_register/subj901-902_pgd_register.zip/raw/vakhum_subj901-902walking.pgd");
  try {
    trial_preview_inputs(*t.catalog, t.root, registered, true);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("subject902"), std::string::npos) << error.what();
  }
  EXPECT_THROW(trial_preview_inputs(*t.catalog, t.root, t.entry("DATA/vakhum_landmarks/subj901_landmarks.zip/"
                                                                 "subj901_alignment.txt"),
                                    false),
               InputError);
  EXPECT_TRUE(trial_preview_inputs(*t.catalog, t.root, registered, false).bones.empty());
}

// The bones move as Eq. 9 then Eq. 5 say: each octahedron, registered into
// the standing frame (the reference posture), is where the segment's pose
// of that frame (Eq. 5 from the URP and DOF numbers) carries its centre.
TEST(TrialPreview, animation_glb_moves_the_small_bones_by_eq_5_as_vtk_reads_it) {
  if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (Debian python3-vtk9)");
  const PreviewTree& t = preview_tree();
  const TrialPreviewInputs inputs = trial_preview_inputs(*t.catalog, t.root, t.walk(), true);
  ASSERT_EQ(inputs.bones.size(), 16u);
  for (const CatalogEntry& b : inputs.bones) EXPECT_EQ(b.facts.resolution, "small") << b.path;
  const std::string glb = trial_animation_glb(t.root, inputs, 0.0);
  const Trial trial = read_pgd(entry_input(t.root, t.walk()));  // the numbers of the file
  for (const std::size_t frame : {std::size_t{0}, std::size_t{30}}) {
    const std::optional<VtkScene> scene = vtk_scene(glb, 0.01 * static_cast<double>(frame), "bones" + std::to_string(frame));
    ASSERT_TRUE(scene.has_value());
    EXPECT_EQ(scene->animations, 1u);
    EXPECT_EQ(scene->nodes, 8u + 1u);  // the 8 joints of the humanoid, the camera
    ASSERT_EQ(scene->primitives, 16u);
    for (Bone bone : synthetic::all_bones) {
      for (Side side : {Side::right, Side::left}) {
        const std::string code = bone == Bone::hemipelvis                              ? "IPE"
                                 : bone == Bone::femur || bone == Bone::patella         ? "TH"
                                 : bone == Bone::tibia || bone == Bone::fibula          ? "SH"
                                                                                        : "FO";
        const std::string segment = code == "IPE" ? code : (side == Side::right ? "R" : "L") + code;
        const UrpRecord* urp = find_urp(trial, segment);
        const DofRecord* dof = find_dof(trial, segment);
        ASSERT_TRUE(urp && dof);
        const double u[6] = {urp->rotation_vector.x(), urp->rotation_vector.y(), urp->rotation_vector.z(),
                             urp->position.x(),        urp->position.y(),        urp->position.z()};
        const V expected = test::eq5_pose(u, &dof->rows[6 * frame])(synthetic::interior_point(bone, side));
        EXPECT_LT(nearest(scene->centres, expected), 0.05) << bone_file(bone, side) << " at frame " << frame + 1;
      }
    }
  }
}

TEST(TrialPreview, segments_animation_and_smoothing_read_in_vtk) {
  if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (Debian python3-vtk9)");
  const PreviewTree& t = preview_tree();
  const TrialPreviewInputs inputs = trial_preview_inputs(*t.catalog, t.root, t.walk(), false);
  const std::string raw = trial_animation_glb(t.root, inputs, 0.0);
  const std::string smoothed = trial_animation_glb(t.root, inputs, 6.0);
  EXPECT_NE(raw, smoothed);
  const std::optional<VtkScene> scene = vtk_scene(smoothed, 0.3, "segments");
  ASSERT_TRUE(scene.has_value());
  EXPECT_EQ(scene->animations, 1u);
  EXPECT_EQ(scene->primitives, 7u);  // one hull per segment
}

// angles.json: the same numbers as the `pgd angles` CSV of the trial, and
// within 0.01 degrees of the generator's exact curves (noise-free trial).
TEST(TrialPreview, angles_json_matches_the_csv_and_the_generators_truth) {
  const PreviewTree& t = preview_tree();
  const json doc = json::parse(trial_angles_json(t.root, t.walk()));
  EXPECT_EQ(doc["units"], "degrees");
  EXPECT_EQ(doc["file"], t.walk().path);
  EXPECT_TRUE(doc["not_computed"].empty());
  const std::size_t frames = t.walking.truth.frame_count;
  ASSERT_EQ(doc["frames"].get<std::size_t>(), frames);
  ASSERT_EQ(doc["time_s"].size(), frames);
  ASSERT_EQ(doc["joints"].size(), 6u);
  // The CSV, parsed as text.
  std::istringstream csv(format_joint_angles_csv(joint_angles(read_pgd(entry_input(t.root, t.walk())),
                                                              {Side::right, Side::left})));
  std::string line;
  std::getline(csv, line);
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string frame, time, side, joint, flexion, adduction, rotation;
    for (std::string* f : {&frame, &time, &side, &joint, &flexion, &adduction, &rotation}) std::getline(fields, *f, ',');
    const std::size_t n = std::stoul(frame) - 1;
    const json& series = doc["joints"][joint + (side == "right" ? "_r" : "_l")];
    EXPECT_NEAR(doc["time_s"][n].get<double>(), std::stod(time), 1e-9);
    EXPECT_NEAR(series["flexion"][n].get<double>(), std::stod(flexion), 1e-9) << line;
    EXPECT_NEAR(series["adduction"][n].get<double>(), std::stod(adduction), 1e-9) << line;
    EXPECT_NEAR(series["rotation"][n].get<double>(), std::stod(rotation), 1e-9) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 6 * frames);
  const char* joints[] = {"hip", "knee", "ankle"};
  for (Side side : {Side::right, Side::left}) {
    for (std::size_t j = 0; j < 3; ++j) {
      const json& series = doc["joints"][std::string(joints[j]) + (side == Side::right ? "_r" : "_l")];
      const auto& truth = t.walking.truth.joint_angles[static_cast<std::size_t>(side)][j];
      for (std::size_t n = 0; n < frames; ++n) {
        EXPECT_NEAR(series["flexion"][n].get<double>(), truth[n].x(), 0.01);
        EXPECT_NEAR(series["adduction"][n].get<double>(), truth[n].y(), 0.01);
        EXPECT_NEAR(series["rotation"][n].get<double>(), truth[n].z(), 0.01);
      }
    }
  }
}

// |v|
V unit(const V& v) { return v.normalized(); }

// The right thigh's frame by Eq. 10-12 and the §7.3 recipe, from the JSON's
// own points: P1 RLE, P2 RME, P3 RFH, P4 RMI = mid(RME, RLE), P5 RFH; origin
// RMI; Rot+ = Rot_X(-90).
TEST(LandmarksPreview, points_frames_by_eq_10_to_12_and_the_bones_of_that_dataset_and_side) {
  const PreviewTree& t = preview_tree();
  const CatalogEntry entry =
      t.entry("DATA/vakhum_landmarks/subj901_landmarks.zip/subj901_dataset1_landmarks_right.txt");
  const json doc = json::parse(landmarks_preview_json(t.root, landmarks_preview_inputs(*t.catalog, entry)));
  EXPECT_EQ(doc["protocol"], "virtual");
  EXPECT_EQ(doc["frame"], "ct");
  EXPECT_EQ(doc["subject"], "subject901");
  EXPECT_EQ(doc["side"], "right");
  EXPECT_EQ(doc["dataset"], 1);
  std::map<std::string, V> points;
  for (const json& p : doc["points"]) points[p["name"]] = V(p["position"][0], p["position"][1], p["position"][2]);
  // The points are the construction's landmarks in dataset1's CT frame.
  const auto standing = synthetic::standing_landmarks();
  ASSERT_TRUE(points.contains("RFH") && points.contains("RME") && points.contains("RLE"));
  for (const auto& [name, p] : points) {
    EXPECT_LT((p - t.plans[0].standing_to_ct(standing.at(name))).norm(), 1.0) << name;  // palpation error < 1 mm
  }
  const V p1 = points["RLE"], p2 = points["RME"], p3 = points["RFH"], p4 = (points["RME"] + points["RLE"]) / 2,
          p5 = points["RFH"];
  const V x = unit(unit(p2 - p1).cross(unit(p3 - p2)));
  const V y = unit(x.cross(unit(p5 - p4)));
  const V z = x.cross(y);
  Eigen::Matrix3d rot15;
  rot15 << x, y, z;
  const Eigen::Matrix3d rot = rot15 * Eigen::AngleAxisd(-M_PI / 2, V::UnitX()).toRotationMatrix();
  const json* thigh = nullptr;
  for (const json& f : doc["frames"]) {
    if (f["segment"] == "RTHIGH") thigh = &f;
  }
  ASSERT_NE(thigh, nullptr) << doc["frames"].dump();
  const auto vec = [](const json& v) { return V(v[0], v[1], v[2]); };
  EXPECT_LT((vec((*thigh)["origin"]) - p4).norm(), 1e-9);
  EXPECT_LT((vec((*thigh)["x"]) - rot.col(0)).norm(), 1e-9);
  EXPECT_LT((vec((*thigh)["y"]) - rot.col(1)).norm(), 1e-9);
  EXPECT_LT((vec((*thigh)["z"]) - rot.col(2)).norm(), 1e-9);
  // The pelvis needs the left ASIS, not in a right-side file.
  bool pelvis_missing = false;
  for (const json& f : doc["not_computed"]) pelvis_missing = pelvis_missing || f["segment"] == "IPELVI";
  EXPECT_TRUE(pelvis_missing) << doc["not_computed"].dump();
  // The bones to draw them on: dataset1's of the right side, medium first.
  std::set<std::string> bones;
  for (const json& m : doc["meshes"]) {
    bones.insert(m["bone"].get<std::string>() + "_" + m["side"].get<std::string>());
    EXPECT_EQ(m["resolution"], "medium");
    const std::optional<CatalogEntry> mesh = t.catalog->entry(m["id"].get<std::int64_t>());
    ASSERT_TRUE(mesh.has_value());
    EXPECT_EQ(mesh->path, m["path"]);
  }
  EXPECT_EQ(bones.size(), 3u);
  EXPECT_TRUE(bones.contains("femur_right") && bones.contains("patella_right")) << doc["meshes"].dump();
}

// Chapter V: every bone in D_up's frame, the lower ones moved by C; the
// scene turned y up, so that the bones stand as in the standing frame: the
// vector between any two bones is the vector between their interior points.
TEST(SkeletonPreview, aligned_skeleton_stands_as_the_subject_does_in_vtk) {
  if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (Debian python3-vtk9)");
  const PreviewTree& t = preview_tree();
  const SkeletonPreviewInputs inputs = skeleton_preview_inputs(*t.catalog, "subj901");
  EXPECT_TRUE(inputs.alignment.has_value());
  ASSERT_EQ(inputs.bones.size(), 16u);
  const std::optional<VtkScene> scene = vtk_scene(skeleton_glb(t.root, inputs), 0.0, "skeleton");
  ASSERT_TRUE(scene.has_value());
  EXPECT_EQ(scene->nodes, 1u + 16u + 1u);  // HumanoidRoot, a node per bone, the camera
  ASSERT_EQ(scene->primitives, 16u);
  const V femur = synthetic::interior_point(Bone::femur, Side::right);
  // The femur's centre in the scene, found as the centre nearest to the
  // other bones' pattern: the offset that maps the standing femur onto it.
  double best = 1e300;
  for (const V& c : scene->centres) {
    const V offset = c - femur;
    double worst = 0;
    for (Bone bone : synthetic::all_bones) {
      for (Side side : {Side::right, Side::left}) {
        worst = std::max(worst, nearest(scene->centres, synthetic::interior_point(bone, side) + offset));
      }
    }
    best = std::min(best, worst);
  }
  EXPECT_LT(best, 0.05);  // mm; without C the lower bones would be tens of mm off
  EXPECT_THROW(skeleton_preview_inputs(*t.catalog, "subject902"), InputError);
}

}  // namespace
}  // namespace vakhum
