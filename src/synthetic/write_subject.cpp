// The synthetic subject as the guide's repository (synthetic/write_subject.h).
// The stages, in the order of the guide's chapters, each writing its
// section's archives: the CT (II), the bone models (III), the landmark
// files (V, VII), the FE meshes (IV), the trials (VI) and their simulations,
// then DOC/truth.json and DOC/dataset_description.json.
#include "vakhum/synthetic/write_subject.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vakhum/fe/align_fe_mesh.h"
#include "vakhum/fe/bonemat.h"
#include "vakhum/fe/fe_render.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/hex_mesh.h"
#include "vakhum/geometry/rotation_vector.h"
#include "vakhum/imaging/dicom_series_writer.h"
#include "vakhum/imaging/isosurface.h"
#include "vakhum/imaging/tiff_writer.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/zip_writer.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/smoothing.h"
#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/animation.h"
#include "vakhum/skeleton/bone_names.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/hanim_vrml.h"
#include "vakhum/skeleton/trial_animation.h"
#include "vakhum/surface/component_selection.h"
#include "vakhum/surface/decimate_shells.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/model_resolution.h"
#include "vakhum/surface/taubin_smoothing.h"
#include "vakhum/synthetic/anatomy.h"
#include "vakhum/synthetic/gait_trial.h"
#include "vakhum/synthetic/subject_tables.h"

namespace vakhum::synthetic {
namespace {

namespace fs = std::filesystem;
using ordered_json = nlohmann::ordered_json;

/// "subj901": the short form the guide's file names use.
std::string short_name(std::string_view subject) { return "subj" + std::string(subject.substr(7)); }

/// The smoothing of vakhum_pgd_register's smoothed/ trials, Hz.
constexpr double smoothing_hz = 6.0;

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// Writes the archives of the tree and lists every file.
class Tree {
 public:
  Tree(fs::path root, SubjectSummary& summary) : root_(std::move(root)), summary_(summary) {
    fs::create_directories(root_ / ".scratch");
  }
  ~Tree() {
    std::error_code ignored;
    fs::remove_all(root_ / ".scratch", ignored);
  }

  /// The bytes a path writer gives (the mesh and FE writers take paths).
  std::string through_file(const std::string& name, const std::function<void(const fs::path&)>& write) {
    const fs::path path = root_ / ".scratch" / fs::path(name).filename();
    write(path);
    std::string bytes = read_bytes(path);
    fs::remove(path);
    return bytes;
  }

  /// Deflate level 1 throughout: zlib is a third of the subject's time at
  /// level 6, for archives 4 % smaller.
  void archive(const fs::path& relative, const std::vector<ZipOutputMember>& members) {
    archive_bytes(relative, members, zip_archive_bytes(members, {.deflate_level = 1}, relative.string()));
  }

  /// An archive already built from `members`.
  void archive_bytes(const fs::path& relative, const std::vector<ZipOutputMember>& members, const std::string& bytes) {
    fs::create_directories((root_ / relative).parent_path());
    write_bytes(root_ / relative, bytes);
    for (const ZipOutputMember& m : members) {
      if (!m.name.ends_with('/')) summary_.files.push_back((relative / m.name).generic_string());
    }
    ++summary_.archives;
  }

  void file(const fs::path& relative, const std::string& bytes) {
    fs::create_directories((root_ / relative).parent_path());
    write_bytes(root_ / relative, bytes);
    summary_.files.push_back(relative.generic_string());
  }

 private:
  fs::path root_;
  SubjectSummary& summary_;
};

ordered_json ordered_vector_json(const Eigen::Vector3d& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

ordered_json transform_json(const RigidTransform& t) {
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < 3; ++r) {
    rows.push_back({t.rotation(r, 0), t.rotation(r, 1), t.rotation(r, 2), t.translation(r)});
  }
  rows.push_back({0.0, 0.0, 0.0, 1.0});
  return rows;
}

/// The Table 2 row of a bone (the forefoot block counts as a foot).
std::string_view table2_word(Bone bone) { return bone == Bone::forefoot ? "foot" : bone_word(bone); }

struct BoneModel {
  Bone bone;
  Side side;
  TriMesh full, medium, small;
};

void report(const SubjectOptions& options, std::string_view stage, std::size_t done, std::size_t total) {
  if (options.progress) options.progress(stage, done, total);
}

// ---- chapter II ------------------------------------------------------------

void write_ct(Tree& tree, const std::vector<CtDatasetPlan>& plans, const std::vector<Volume>& volumes,
              const std::string& subj, SubjectSummary& summary) {
  struct Sequence {
    std::size_t dataset;
    const CtSequence* sequence;
    fs::path archive;
    std::vector<ZipOutputMember> members;
    std::string bytes;
  };
  std::vector<Sequence> sequences;
  for (std::size_t d = 0; d < plans.size(); ++d) {
    for (const CtSequence& s : plans[d].sequences) {
      sequences.push_back({d, &s,
                           fs::path("DATA/vakhum_dicom") / (subj + "_dataset" + std::to_string(plans[d].number) +
                                                             "_sequence" + std::to_string(s.number) + ".zip"),
                           {}, {}});
    }
  }
  // Each archive deflates on one thread (io/zip_writer.h): the six go in
  // parallel, at level 1 (CT noise leaves deflate little to gain).
  parallel_for(sequences.size(), 0, [&](std::size_t i, std::size_t) {
    Sequence& q = sequences[i];
    const CtDatasetPlan& plan = plans[q.dataset];
    DicomSeriesInfo info;
    info.patient_name = "VAKHUM^SYNTHETIC^" + std::string(subject_name);
    info.patient_id = std::string(subject_name);
    info.study_id = "dataset" + std::to_string(plan.number);
    info.study_description = info.study_id + " (" + plan.name + ")";
    info.series_number = q.sequence->number;
    info.series_description = "sequence" + std::to_string(q.sequence->number) + ": " + q.sequence->description;
    info.slice_thickness = q.sequence->thickness;
    info.file_extension = ".dcm";
    for (auto& [name, bytes] :
         dicom_series_files(volumes[q.dataset], info, q.sequence->first_slice, q.sequence->slice_count, 1)) {
      q.members.push_back({name, std::move(bytes), ZipMethod::deflate});
    }
    q.bytes = zip_archive_bytes(q.members, {.deflate_level = 1}, q.archive.string());
  });
  for (Sequence& q : sequences) {
    summary.ct_slices += q.members.size();
    tree.archive_bytes(q.archive, q.members, q.bytes);
  }
}

// ---- chapter III -----------------------------------------------------------

std::vector<BoneModel> extract_bones(const std::vector<CtDatasetPlan>& plans, const std::vector<Volume>& volumes,
                                     const SubjectOptions& options) {
  std::vector<BoneModel> models;
  for (std::size_t d = 0; d < plans.size(); ++d) {
    Volume segmented = volumes[d];
    erase_fiducials(segmented, plans[d]);
    const TriMesh isosurface_mesh = isosurface(segmented, options.surface_threshold);
    for (Side side : {Side::right, Side::left}) {
      for (Bone bone : all_bones) {
        if (dataset_of(bone) != plans[d].number) continue;
        BoneModel model{bone, side, {}, {}, {}};
        const Eigen::Vector3d seed = plans[d].standing_to_ct(interior_point(bone, side));
        model.full = seeded_component(isosurface_mesh, seed).mesh;
        if (options.smoothing_iterations > 0) {
          model.full = taubin_smoothing(model.full, {.iterations = options.smoothing_iterations});
        }
        for (ModelResolution resolution : {ModelResolution::medium, ModelResolution::small}) {
          const std::size_t target = model_resolution_facets(table2_word(bone), resolution);
          TriMesh& out = resolution == ModelResolution::medium ? model.medium : model.small;
          out = decimate_shells(model.full, shell_targets(model.full, target, resolution), {}).result.mesh;
        }
        models.push_back(std::move(model));
        report(options, "bone models", models.size(), 2 * all_bones.size());
      }
    }
  }
  return models;
}

void write_bones(Tree& tree, const std::vector<BoneModel>& models, const std::string& subj) {
  struct Format {
    const char* section;
    const char* extension;
  };
  for (const BoneModel& m : models) {
    const std::string name = bone_model_name(m.bone, m.side);
    for (const auto& [resolution, mesh] : {std::pair<const char*, const TriMesh*>{"full", &m.full},
                                           {"medium", &m.medium},
                                           {"small", &m.small}}) {
      for (const Format f : {Format{"vakhum_stl", ".stl"}, Format{"vakhum_surf", ".surf"},
                             Format{"vakhum_vrml", ".wrl"}}) {
        const std::string member = name + f.extension;
        const TriMesh& model = *mesh;  // clang 14 cannot capture a structured binding
        std::string bytes = tree.through_file(member, [&](const fs::path& p) { write_mesh(model, p); });
        tree.archive(fs::path("DATA") / f.section / (subj + "_" + name + "_" + resolution + ".zip"),
                     {{member, std::move(bytes), ZipMethod::deflate}});
      }
    }
  }
}

// ---- chapters V and VII ----------------------------------------------------

void write_landmarks(Tree& tree, const std::vector<CtDatasetPlan>& plans, const RegistrationTable& registration,
                     const std::string& subj) {
  std::vector<ZipOutputMember> members;
  for (const CtDatasetPlan& plan : plans) {
    for (Side side : {Side::right, Side::left}) {
      members.push_back({subj + "_dataset" + std::to_string(plan.number) + "_landmarks_" +
                             (side == Side::right ? "right" : "left") + ".txt",
                         format_landmark_table(palpated_landmarks(plan, side)), ZipMethod::deflate});
    }
  }
  members.push_back({subj + "_alignment.txt", format_alignment(subject_alignment()), ZipMethod::deflate});
  members.push_back({subj + "_registration.tsv", format_registration_table_tsv(registration), ZipMethod::deflate});
  tree.archive(fs::path("DATA/vakhum_landmarks") / (subj + "_landmarks.zip"), members);
}

// ---- chapter IV ------------------------------------------------------------

// Each chosen bone at each level, as the guide's vakhum_fem holds its
// meshes: with BONEMAT materials mapped from the bone's own CT dataset in
// NEUTRAL, NASTRAN and ANSYS (.neu, .bdf, .cdb), in that dataset's frame;
// the NEUTRAL mesh without materials (without_materials/), for users who
// map their own; a TIFF picture coloured by E ("an image of each mesh");
// and, for the bones of the lower dataset, the meshes with materials
// registered to the upper one with C_low->up (registered/).
ordered_json write_fe(Tree& tree, const std::vector<BoneModel>& models, const std::vector<Volume>& volumes,
                      const SubjectOptions& options, const std::string& subj) {
  const auto listed = [&](const std::string& name) {
    return std::find(options.fe_bones.begin(), options.fe_bones.end(), name) != options.fe_bones.end();
  };
  std::vector<const BoneModel*> chosen;
  for (const BoneModel& m : models) {
    if (listed("all") || listed(bone_model_name(m.bone, m.side))) chosen.push_back(&m);
  }
  const Eigen::Matrix4d low_to_up = subject_alignment().matrix;
  std::vector<ZipOutputMember> members;
  ordered_json levels = ordered_json::array();
  const auto add = [&](const std::string& member, const std::function<void(const fs::path&)>& write) {
    members.push_back({member, tree.through_file(member, write), ZipMethod::deflate});
  };
  for (const BoneModel* m : chosen) {
    const std::string name = bone_model_name(m->bone, m->side);
    const int dataset = dataset_of(m->bone);
    for (int level : options.fe_levels) {
      HexMeshOptions hex;
      hex.level = level;
      hex.name = name;
      const FeMesh mesh = hex_mesh(m->full, hex);
      const BonematResult mapped = map_materials(mesh, volumes[static_cast<std::size_t>(dataset - 1)], {});
      const std::string stem = name + "_level" + std::to_string(level);
      for (const char* extension : {".neu", ".bdf", ".cdb"}) {
        add(stem + extension, [&](const fs::path& p) { write_fe_mesh(mapped.mesh, p); });
      }
      add("without_materials/" + stem + ".neu", [&](const fs::path& p) { write_fe_mesh(mesh, p); });
      FeRenderOptions picture;
      picture.colouring = FeColouring::modulus;
      picture.width = 800;
      picture.height = 700;
      picture.title = subj + " " + stem + ".neu (FE level " + std::to_string(level) + ")";
      add(stem + ".tiff", [&](const fs::path& p) {
        write_tiff_rgb8(p, render_fe_mesh(mapped.mesh, picture), picture.title);
      });
      if (dataset == 2) {
        const FeMesh registered = align_fe_mesh(mapped.mesh, low_to_up, "C_low->up");
        for (const char* extension : {".neu", ".bdf", ".cdb"}) {
          add("registered/" + stem + extension, [&](const fs::path& p) { write_fe_mesh(registered, p); });
        }
      }
      levels.push_back({{"bone", name},
                        {"dataset", dataset},
                        {"level", level},
                        {"nodes", mesh.nodes.size()},
                        {"elements", mesh.elements.size()},
                        {"materials", mapped.mesh.materials.size()}});
      report(options, "FE meshes", levels.size(), chosen.size() * options.fe_levels.size());
    }
  }
  tree.archive(fs::path("DATA/vakhum_fem") / (subj + "_fem.zip"), members);
  return levels;
}

// ---- chapter VI ------------------------------------------------------------

std::vector<PosedBone> posed_bones(const std::vector<BoneModel>& models, const RegistrationTable& registration) {
  std::vector<PosedBone> posed;
  for (const BoneModel& m : models) {
    const std::string name = bone_model_name(m.bone, m.side);
    const std::string segment = table3_segment_of(*find_bone(name));
    const RigidTransform ct_to_reference = ct_to_kinematics(registration, subject_name, segment);  // Eq. 9
    PosedBone bone{name, pgd_segment_of(segment), m.small};
    for (Eigen::Vector3d& v : bone.mesh.vertices) v = ct_to_reference(v);
    posed.push_back(std::move(bone));
  }
  return posed;
}

}  // namespace

StandingSubject standing_subject(double scale) {
  StandingSubject subject;
  for (const auto& [name, position] : standing_landmarks(scale)) {
    if (!segment_of_landmark(name).empty()) subject.landmarks[name] = position;
  }
  for (Side side : {Side::right, Side::left}) {
    const FootContacts contacts = foot_contacts(side, scale);
    subject.heel[static_cast<std::size_t>(side)] = contacts.heel;
    subject.toe[static_cast<std::size_t>(side)] = contacts.toe;
  }
  return subject;
}

SubjectSummary write_synthetic_subject(const fs::path& root, const SubjectOptions& options) {
  if (fs::exists(root) && !fs::is_empty(root)) {
    throw InputError(root.string() + ": the synthetic subject needs an empty folder");
  }
  for (const std::string& name : options.fe_bones) {
    if (name != "all" && !bone_model_of(name)) {
      throw InputError("FE bone '" + name + "': expected a bone model name such as femur_r or tibia_l, or all");
    }
  }
  SubjectSummary summary;
  Tree tree(root, summary);
  const std::string subj = short_name(subject_name);
  const std::string registered_subj = subj + "-" + std::string(registered_subject_name.substr(7));

  // Chapter II: the CT datasets.
  const std::vector<CtDatasetPlan> plans = plan_ct_datasets(options.ct);
  std::vector<Volume> volumes;
  for (const CtDatasetPlan& plan : plans) {
    volumes.push_back(synthetic_ct(plan, options.ct, [&](std::size_t done, std::size_t total) {
      report(options, "CT dataset" + std::to_string(plan.number), done, total);
    }));
  }
  write_ct(tree, plans, volumes, subj, summary);

  // Chapter III: the bone models, extracted from the CT in its frames.
  const std::vector<BoneModel> models = extract_bones(plans, volumes, options);
  summary.bone_surfaces = models.size();
  write_bones(tree, models, subj);

  // Chapters V and VII: landmarks, alignment, Table 3.
  const RegistrationTable registration = subject_registration(std::string(subject_name), plans);
  write_landmarks(tree, plans, registration, subj);

  // Chapter IV: hexahedral meshes with materials from each bone's dataset.
  ordered_json fe_levels = ordered_json::array();
  if (!options.fe_levels.empty() && !options.fe_bones.empty()) {
    fe_levels = write_fe(tree, models, volumes, options, subj);
  }

  // Chapter VI: the trials, registered to the second morphology, and their simulations.
  const StandingSubject standing = standing_subject(1.0);
  GaitOptions walking_options{.task = GaitTask::walking, .duration_s = options.walking_s,
                              .noise_mm = options.marker_noise_mm, .seed = options.seed};
  walking_options.cycle_s = default_cycle_s(GaitTask::walking);
  GaitOptions rising_options{.task = GaitTask::sit_to_stand, .duration_s = options.sit_to_stand_s,
                             .noise_mm = options.marker_noise_mm, .seed = options.seed + 1};
  rising_options.cycle_s = default_cycle_s(GaitTask::sit_to_stand);
  const GaitTrial walking = generate_gait_trial(standing, walking_options);
  const GaitTrial rising = generate_gait_trial(standing, rising_options);
  summary.trial_frames = walking.truth.frame_count;
  const std::string walking_name = "vakhum_" + subj + "walking";
  tree.archive(fs::path("DATA/vakhum_pgd_invivo") / (subj + "_pgd_invivo.zip"),
               {{walking_name + ".pgd", format_pgd(walking.trial), ZipMethod::deflate},
                {"vakhum_" + subj + "sittostand.pgd", format_pgd(rising.trial), ZipMethod::deflate}});
  const GaitTrial registered = generate_gait_trial(standing_subject(registered_scale), walking_options);
  const std::string registered_name = "vakhum_" + registered_subj + "walking.pgd";
  tree.archive(fs::path("DATA/vakhum_pgd_register") / (registered_subj + "_pgd_register.zip"),
               {{"raw/" + registered_name, format_pgd(registered.trial), ZipMethod::deflate},
                {"smoothed/" + registered_name, format_pgd(smooth_trial(registered.trial, smoothing_hz)),
                 ZipMethod::deflate}});

  const std::vector<PosedBone> posed = posed_bones(models, registration);
  std::vector<ZipOutputMember> simulations;
  for (const bool smoothed : {false, true}) {
    for (const bool bones : {false, true}) {
      const TrialAnimation made = trial_animation(walking.trial, walking_name, bones ? posed : std::vector<PosedBone>{},
                                                  smoothed ? smoothing_hz : 0.0);
      simulations.push_back({"HANIMsimulation/" + simulation_file_name(walking_name, made.style, smoothed, "wrl"),
                             hanim_vrml_text(made.animation, made.style), ZipMethod::deflate});
    }
  }
  tree.archive(fs::path("DATA/vakhum_simulation") / (subj + "_simulation.zip"), simulations);

  // DOC/truth.json: every generating parameter.
  ordered_json truth;
  truth["subject"] = subject_name;
  truth["registered_to"] = registered_subject_name;
  truth["registered_scale"] = registered_scale;
  truth["frames"] = {{"standing", "y up, x anterior, z right, mm; the ground at y = -10 (ERRATA, Reference frames)"},
                     {"ct", "DICOM patient coordinates (LPS), mm, one frame per dataset"}};
  truth["seeds"] = {{"ct_noise", options.ct.seed}, {"marker_noise", options.seed}};
  ordered_json datasets = ordered_json::array();
  for (const CtDatasetPlan& plan : plans) {
    ordered_json sequences = ordered_json::array();
    for (const CtSequence& s : plan.sequences) {
      sequences.push_back({{"sequence", s.number},
                           {"description", s.description},
                           {"thickness_mm", s.thickness},
                           {"slices", s.slice_count},
                           {"first_z_mm", plan.slice_z[s.first_slice]},
                           {"last_z_mm", plan.slice_z[s.first_slice + s.slice_count - 1]}});
    }
    datasets.push_back({{"dataset", plan.number},
                        {"name", plan.name},
                        {"columns", plan.columns},
                        {"pixel_spacing_mm", plan.pixel_spacing},
                        {"noise_hu", options.ct.noise_hu},
                        {"standing_to_ct", transform_json(plan.standing_to_ct)},
                        {"sequences", sequences}});
  }
  truth["ct"] = datasets;
  const RigidTransform c = low_to_up();
  truth["low_to_up"] = {{"matrix", transform_json(c)},
                        {"rotation_vector_deg", ordered_vector_json(rotation_vector_from_matrix(c.rotation) * 180.0 / M_PI)},
                        {"translation_mm", ordered_vector_json(c.translation)}};
  truth["hu"] = {{"air", -1000}, {"fat", -100}, {"muscle", 40}, {"marrow", "25 to 50"},
                 {"trabecular", "150 to 600, rising toward the epiphyses"}, {"cortical", "1900 to 1300"},
                 {"aluminium", 2500}, {"pin", 1400}};
  const BoneDensityRelations law;
  truth["hu_to_density"] = {{"law", "rho_QCT = a + b HU (g/cm^3), E = b_E rho^c_E (MPa): BONEMAT's defaults"},
                            {"a", law.calibration.a}, {"b", law.calibration.b},
                            {"b_E", law.elasticity.relations[0].b}, {"c_E", law.elasticity.relations[0].c}};
  ordered_json landmarks;
  for (const auto& [name, p] : standing_landmarks()) landmarks[name] = ordered_vector_json(p);
  truth["landmarks_standing"] = landmarks;
  ordered_json balls = ordered_json::array();
  for (const FiducialBall& f : fiducials()) {
    ordered_json ball = {{"name", f.name}, {"bone", bone_word(f.bone)}, {"radius_mm", f.radius},
                 {"standing", ordered_vector_json(f.centre)}};
    for (const CtDatasetPlan& plan : plans) {
      const Eigen::Vector3d ct = plan.standing_to_ct(f.centre);
      if (ct.z() > plan.slice_z.front() + f.radius && ct.z() < plan.slice_z.back() - f.radius) {
        ball["dataset" + std::to_string(plan.number)] = ordered_vector_json(ct);
      }
    }
    balls.push_back(ball);
  }
  truth["fiducials"] = balls;
  ordered_json registration_json = ordered_json::array();
  for (const SegmentRegistration& r : registration.entries) {
    registration_json.push_back(
        {{"segment", r.segment}, {"theta_deg", ordered_vector_json(r.theta)}, {"d_mm", ordered_vector_json(r.translation)}});
  }
  truth["registration"] = registration_json;
  truth["fe_levels"] = fe_levels;
  const auto angle_curves = [](const GaitTruth& t) {
    ordered_json sides;
    for (Side side : {Side::right, Side::left}) {
      ordered_json joints;
      const char* joint_names[] = {"hip", "knee", "ankle"};
      for (std::size_t j = 0; j < 3; ++j) {
        ordered_json flexion = ordered_json::array(), adduction = ordered_json::array(), rotation = ordered_json::array();
        for (const Eigen::Vector3d& a : t.joint_angles[static_cast<std::size_t>(side)][j]) {
          flexion.push_back(a.x());
          adduction.push_back(a.y());
          rotation.push_back(a.z());
        }
        joints[joint_names[j]] = {{"flexion", flexion}, {"adduction", adduction}, {"rotation", rotation}};
      }
      sides[side == Side::right ? "right" : "left"] = joints;
    }
    return sides;
  };
  truth["trials"] = ordered_json::array({{{"file", "DATA/vakhum_pgd_invivo/" + subj + "_pgd_invivo.zip/" + walking_name + ".pgd"},
                                   {"task", "walking"}, {"frames", walking.truth.frame_count},
                                   {"interval_s", walking.truth.interval_s}, {"marker_noise_mm", options.marker_noise_mm},
                                   {"seed", walking_options.seed}},
                                  {{"file", "DATA/vakhum_pgd_invivo/" + subj + "_pgd_invivo.zip/vakhum_" + subj +
                                                "sittostand.pgd"},
                                   {"task", "sit_to_stand"}, {"frames", rising.truth.frame_count},
                                   {"interval_s", rising.truth.interval_s}, {"marker_noise_mm", options.marker_noise_mm},
                                   {"seed", rising_options.seed}}});
  truth["joint_angles"] = angle_curves(walking.truth);
  tree.file("DOC/truth.json", truth.dump(1) + "\n");

  // DOC/dataset_description.json: the licence and how to cite, shaped like a
  // BIDS dataset_description.json (the website's subject page shows it).
  const ordered_json description = {
      {"Name", "VAKHUM synthetic subject " + std::string(subject_name)},
      {"BIDSVersion", "1.9.0"},
      {"DatasetType", "raw"},
      {"License", "CC0-1.0"},
      {"Authors", {"vakhum (synthetic subject generator)"}},
      {"HowToAcknowledge",
       "Generated data with ground truth (DOC/truth.json): no acknowledgement is required. When you use it, cite the "
       "procedures it follows: S. Van Sint Jan et al., How to use the VAKHUM database?, VAKHUM project, 2002."},
      {"ReferencesAndLinks",
       {"S. Van Sint Jan (coordinator), F. Taddei, I. Hilal, V. Sholukha: How to use the VAKHUM database?, v1.1, "
        "VAKHUM project (EC IST programme), 2002",
        "http://www.ulb.ac.be/project/vakhum/"}},
      {"GeneratedBy", {{{"Name", "vakhum demo --subject"}, {"Description", "docs/synthetic-subject.md"}}}}};
  tree.file("DOC/dataset_description.json", description.dump(1) + "\n");
  return summary;
}

}  // namespace vakhum::synthetic
