#pragma once
// What the previews of a subject read, found in the catalog of its tree
// (guide chapter I): the subject's bone models (chapter III), one per bone
// and side at the resolution asked for; the Table 3 registration that takes
// them into the reference posture of the kinematics (§6.4, Eq. 9); the
// alignment C_low->up of its two CT datasets (chapter V). An entry with a
// problem (unreadable, name not understood) is never chosen.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/database/catalog.h"
#include "vakhum/database/catalog_entry.h"
#include "vakhum/skeleton/bone_names.h"

namespace vakhum {

/// The input path of an entry of the tree at `root`: root / path, archive
/// members included (io/input_file.h reads "x.zip/member").
std::filesystem::path entry_input(const std::filesystem::path& root, const CatalogEntry& entry);

/// The subject whose morphology a trial's bones are (§6.4; chapter I,
/// vakhum_pgd_register: "subj006-025" is subject006's motion registered to
/// subject025): the name's registered_to, else its subject; nullopt when
/// the name gives neither.
std::optional<std::string> trial_morphology(const CatalogEntry& trial);

/// The bone and side of a mesh entry's facts; nullopt when its name gives no
/// bone, or no side for a bone that has one.
std::optional<BoneIdentity> entry_bone(const CatalogEntry& mesh);

/// One mesh entry per bone model of `subject` (bone, Table 2 row, side and
/// the name's other words: "phalanx_1" and "phalanx_2" are two models): of
/// its resolutions the first of `resolutions` ("full", "medium", "small"),
/// else any; of its formats the first of stl, ply, obj, surf, vrml. Sorted
/// by path. Meshes whose name gives no bone (a pin, a prosthesis) are left
/// out.
std::vector<CatalogEntry> subject_bone_meshes(const Catalog& catalog, std::string_view subject,
                                              const std::vector<std::string>& resolutions);

/// The registration entry (Table 3) that holds `subject`: of the subject's
/// own registration entries, then of every other one in the tree (a table
/// of several subjects), the first by path whose table has a row of it.
/// Reads the candidates' tables; nullopt when none has the subject.
std::optional<CatalogEntry> subject_registration(const Catalog& catalog, const std::filesystem::path& root,
                                                 std::string_view subject);

/// The subject's alignment entry (C_low->up; the first by path), nullopt
/// when it has none: its bones were scanned in one CT dataset, in one frame.
std::optional<CatalogEntry> subject_alignment(const Catalog& catalog, std::string_view subject);

}  // namespace vakhum
