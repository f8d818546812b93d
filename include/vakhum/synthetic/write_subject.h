#pragma once
// The synthetic subject written as the guide's repository (chapter I): the
// DOC and DATA tree of docs/database-layout.md, every DATA file inside the
// .zip archives its section holds, named as the guide names them, with the
// ground truth in DOC/truth.json (issue 9; docs/synthetic-subject.md).
//
//   DOC/truth.json
//   DOC/dataset_description.json                                 licence and how to cite (BIDS-shaped)
//   DATA/vakhum_dicom/subj901_dataset{1,2}_sequence{1,2,3}.zip    CT (chapter II)
//   DATA/vakhum_stl|surf|vrml/subj901_<bone>_<r|l>_<full|medium|small>.zip   (chapter III)
//   DATA/vakhum_landmarks/subj901_landmarks.zip                  landmarks, alignment, Table 3
//   DATA/vakhum_fem/subj901_fem.zip                              hexahedral meshes (chapter IV): with materials,
//                                                                without_materials/, registered/, TIFF pictures
//   DATA/vakhum_pgd_invivo/subj901_pgd_invivo.zip                walking and sit-to-stand (chapter VI)
//   DATA/vakhum_pgd_register/subj901-902_pgd_register.zip       raw/ and smoothed/ (§6.4)
//   DATA/vakhum_simulation/subj901_simulation.zip                HANIMsimulation/ seg, bon, sm

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/synthetic/gait_trial.h"
#include "vakhum/synthetic/synthetic_ct.h"

namespace vakhum::synthetic {

/// The synthetic subject's number, and that of the second morphology its
/// motion is registered to (vakhum_pgd_register).
inline constexpr std::string_view subject_name = "subject901";
inline constexpr std::string_view registered_subject_name = "subject902";
/// The second morphology is the first scaled by this factor.
inline constexpr double registered_scale = 1.08;

struct SubjectOptions {
  SyntheticCtOptions ct;          ///< size, noise and seed of the CT
  double marker_noise_mm = 0.5;   ///< skin-marker noise of the trials; 0: exact
  std::uint64_t seed = 2002;      ///< the seed of the marker noise (the CT has its own)
  /// Chapter IV: the levels (1-6) of each bone in `fe_bones`, and those
  /// bones by model name ("femur_r", "tibia_l", ...; "all": every bone
  /// model). The default keeps the whole subject within its 30 s; the
  /// guide's full set is `fe_levels` 1-6 with `fe_bones` {"all"}.
  std::vector<int> fe_levels = {1, 2, 3, 4};
  std::vector<std::string> fe_bones = {"femur_r"};
  double walking_s = 3.3;         ///< three gait cycles
  double sit_to_stand_s = 4.0;    ///< one rise and sit
  double surface_threshold = 250.0;  ///< HU of the bone surfaces (chapter III)
  std::size_t smoothing_iterations = 5;  ///< Taubin passes on the extracted surfaces
  /// Called with (stage, done, total) as the work goes.
  std::function<void(std::string_view stage, std::size_t done, std::size_t total)> progress;
};

/// What was written.
struct SubjectSummary {
  std::vector<std::string> files;  ///< every file (archive members as ARCHIVE.zip/MEMBER), relative to the root
  std::size_t archives = 0;
  std::size_t ct_slices = 0;
  std::size_t bone_surfaces = 0;   ///< full-resolution bone models
  std::size_t trial_frames = 0;    ///< frames of the walking trial
};

/// The subject standing, as the gait generator takes it: every standing
/// landmark that has a PGD segment, and the heel and toe contact points;
/// `scale` as standing_landmarks' (the second morphology: registered_scale).
StandingSubject standing_subject(double scale = 1.0);

/// Writes the subject into `root` (made if missing; it must be empty).
/// Deterministic: the same options give the same bytes.
SubjectSummary write_synthetic_subject(const std::filesystem::path& root, const SubjectOptions& options = {});

}  // namespace vakhum::synthetic
