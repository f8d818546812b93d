#pragma once
// The information coded in VAKHUM file and folder names (guide chapter I,
// §1.2 and §6.4): the DOC/DATA section, the subject and the subject it was
// registered to ("vakhum_subj006-025jump.pgd"), the task and its trial
// ("VAKHUM_subject006-025_walking3"), the bone and side ("femur_r"), the
// model resolution, the FE refinement level, the CT dataset and sequence,
// raw/smoothed data and the seg/bon/sm simulation markers. The grammar,
// with what the guide states and what we guessed, is docs/database-layout.md.
//
// A name only adds facts: the kind of an entry comes from its content (the
// catalog reads it). `kind` is used here only to choose between readings of
// a word ("up": CT dataset 1, or stair-climbing direction).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

struct NameFacts {
  /// The section: "doc" for the DOC section, else the DATA section folder:
  /// "vakhum_dicom", "vakhum_landmarks", "vakhum_stl", "vakhum_surf",
  /// "vakhum_vrml", "vakhum_fem", "vakhum_pgd_invivo", "vakhum_pgd_register",
  /// "vakhum_simulation" (chapter I, §1.2).
  std::optional<std::string> section;
  /// The subject, normalised: "subj6", "subj006", "Subject006",
  /// "VAKHUM_subject006", "subject_006" -> "subject006" (3 digits at least,
  /// zero padded, as registration_table.h's subject_key).
  std::optional<std::string> subject;
  /// The subject whose morphology the kinematics were registered to:
  /// "subj006-025" -> "subject025" (chapter I, vakhum_pgd_register; §6.4).
  std::optional<std::string> registered_to;
  /// The task: "walking" (walking, walk), "jump" (jump, jumping), "cycling",
  /// "stair_climbing" (stair, stairs, stairclimbing, stair climbing,
  /// climbing, upstairs, downstairs, and up/down in a kinematics context),
  /// "sit_to_stand" (sit-to-stand, sittostand, sitstand, sts). In a
  /// kinematics context (a PGD or simulation section or kind) an unknown
  /// word is kept verbatim, lowercase, when no known task word is present:
  /// "subj006-025running" -> "running".
  std::optional<std::string> task;
  /// "up" or "down": the direction of a stair-climbing trial ("stairs_up",
  /// "upstairs", "down" in a PGD section). Never set for another task.
  std::optional<std::string> direction;
  /// The repetition of the task: "walking3" -> 3 (§6.4: "third
  /// repetition"), also "walk_2", "trial2", "rep2".
  std::optional<int> trial;
  /// The canonical bone of skeleton/bone_names.h (find_bone): "femur",
  /// "tibia", "iliac", "L4", "phalanx", ...
  std::optional<std::string> bone;
  /// The Table 2 row a bone name gives, as Table 2 prints it: "Femur",
  /// "Medium phalanx", "Full digital ray", "Surgical pin", "Prosthetic hip
  /// cup" (surface/model_resolution.h). Finer than `bone` for the phalanges
  /// and the only fact for the pin and the prostheses.
  std::optional<std::string> table2_bone;
  /// "right" or "left", from the bone name ("femur_r", "rfemur") or a side
  /// word alone ("subj006_landmarks_left": chapter I, vakhum_landmarks).
  std::optional<std::string> side;
  /// The surface model resolution: "full", "medium" or "small" (§3.3).
  std::optional<std::string> resolution;
  /// The FE refinement level, 1 (lowest) to 6 (highest) (chapter IV):
  /// "level3", "lev3", "refinement3" anywhere; "l3" and a lone "3" only in
  /// the FE section or kind.
  std::optional<int> level;
  /// The CT dataset: 1 (the upper part of the limb, D_up) or 2 (the lower
  /// part, D_low) (chapter II, Table 1): "dataset1", "dataset_2", and in a
  /// CT context the words up/upper (1) and low/lower (2).
  std::optional<int> dataset;
  /// The CT sequence N: "sequence2", "seq2", "sequence_2" (Table 1).
  std::optional<int> sequence;
  /// false for a "raw" (or "non-smoothed") folder and in vakhum_pgd_invivo
  /// ("data are not smoothed"); true for a "smoothed" folder or an "sm"
  /// marker; false for a simulation named with seg/bon but no sm.
  std::optional<bool> smoothed;
  /// The simulation marker: "seg" (the segments) or "bon" (the bone
  /// models) (chapter I, vakhum_simulation).
  std::optional<std::string> simulation;
  /// In a landmarks context (vakhum_landmarks or kind "landmarks"): what the
  /// file holds: "alignment" (C_low->up, chapter V), "landmarks" (chapter
  /// VII) or "registration" (Table 3, §6.4).
  std::optional<std::string> role;
  /// The number N of a DOC document "VAKHUM-N-Title": 0 this guide, 1 the
  /// data collection procedure, 2 the landmark palpation, 3 the frame
  /// convention, 4 the PGD file structure (chapter I, the DOC section).
  std::optional<int> document;
  /// The words of the last path component that no rule used, lowercase, in
  /// order (numbers included); never an extension nor "vakhum".
  std::vector<std::string> unknown_words;

  friend bool operator==(const NameFacts&, const NameFacts&) = default;
};

/// Facts from a path relative to the repository root, '/'-separated (a '\\'
/// counts as '/'); archive members as "DATA/vakhum_stl/x.zip/femur_r.stl".
/// Every component contributes; a deeper component overrides a shallower
/// one for the same fact. Extensions (".pgd", ".wrl.gz", ".zip", ...) are
/// dropped from every component; a component of digits and dots only (a
/// DICOM UID) gives nothing.
///
/// `kind` ("ct", "pgd", "mesh", "fe", "simulation", "landmarks", ... or
/// empty, any case) disambiguates words: "up"/"low"/"upper"/"lower" are CT
/// datasets in a CT context (kind "ct" or vakhum_dicom), "up"/"down" stair
/// directions in a kinematics context (kind "pgd"/"simulation" or a PGD or
/// simulation section); "l3" and a lone "3" are levels only in an FE
/// context (kind "fe" or vakhum_fem). A kind, when given, decides the
/// context; else the deepest section does.
///
/// Never throws (other than std::bad_alloc).
NameFacts name_facts(std::string_view path, std::string_view kind = {});

}  // namespace vakhum
