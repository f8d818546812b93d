#pragma once
// The synthetic subject's tables, from its construction (issue 9):
//  - the virtual-palpation landmark files of each CT dataset (guide §7.1,
//    Table 6 layout), right and left, in the dataset's CT frame;
//  - the alignment C_low->up of chapter V;
//  - the Table 3 registration (§6.4, Eq. 9) that takes each bone from its
//    CT dataset's frame into the reference posture of the kinematics, which
//    for this subject is the standing frame of synthetic/anatomy.h (the
//    trials' URP is the standing posture).

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/landmarks/landmark_table.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/synthetic/anatomy.h"
#include "vakhum/synthetic/synthetic_ct.h"

namespace vakhum::synthetic {

/// The Table 6 acronyms of one side in Table 6's order (39): pelvis AS PS IT
/// PY PP IC PI AC, femur GT AT ME LE MP LP MC LC FH, shank TT MR LR YT MM HF
/// LM, foot CA ST PT TN FM SM VM VT, patella PA PM PL P1 P2 P3 P4.
const std::vector<std::string_view>& table6_acronyms();

/// The Table 6 body of a side's acronym: right 1-5, left 1, 6-9.
int table6_body(std::string_view acronym, Side side);

/// A Table 6 of both sides (N 1-78, the virtual bodies) from landmark
/// positions by name (standing_landmarks, or truth.json's); InputError
/// naming the first one missing.
LandmarkTable table6_layout(const std::map<std::string, Eigen::Vector3d, std::less<>>& landmarks);

/// The dataset that holds a bone: dataset1 (up) the pelvis, femora and
/// patellae; dataset2 (low) the shank and foot bones (guide chapter II).
int dataset_of(Bone bone);

/// One side's landmarks that lie within a dataset's slices (2 mm inside its
/// first and last slice), in its CT frame, numbered as in Table 6 (right
/// 1-39, left 40-78).
LandmarkTable palpated_landmarks(const CtDatasetPlan& dataset, Side side, double scale = 1.0);

/// C_low->up as an alignment file holds it.
Alignment subject_alignment();

/// The Table 3 rows of `subject` (subject_key form): for each of the nine
/// segments, theta_CT and d_CT of Eq. 9 from its bones' dataset to the
/// standing frame. `datasets` is plan_ct_datasets()'s result.
RegistrationTable subject_registration(const std::string& subject, const std::vector<CtDatasetPlan>& datasets);

}  // namespace vakhum::synthetic
