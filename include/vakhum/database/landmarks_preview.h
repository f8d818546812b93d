#pragma once
// The preview of a landmarks entry of the catalog (guide chapter VII): its
// anatomical landmarks and the anatomical frames built from them (Eq. 10-12
// with the §7.3 recipes, landmarks/anatomical_frame.h), with the bone
// models of the same subject to draw them on. The website's
// /api/entries/{id}/landmarks.json (docs/api.md):
//
//   {"file": PATH, "subject": "subject901", "side": "right", "dataset": 1,
//    "protocol": "virtual", "frame": "ct", "units": "mm",
//    "points": [{"number": 1, "name": "RAS", "body": 1, "status": null, "position": [x, y, z]}, ...],
//    "frames": [{"segment": "RTHIGH", "description": "right thigh", "body": 2,
//                "origin": [x, y, z], "x": [..], "y": [..], "z": [..]}, ...],
//    "not_computed": [{"segment": "IPELVI", "description": "pelvis", "why": "..."}],
//    "meshes": [{"id": 12, "path": "...", "bone": "femur", "side": "right", "resolution": "medium"}, ...]}
//
// Positions and origins in mm, axes unit vectors (the columns of Rot_AF), all
// in the table's frame: the CT frame of virtual palpation (Table 6; "frame":
// "ct"), the segments' technical frames of manual palpation (Table 4;
// "frame": "technical", and no meshes: those frames are not the bones').
// A frame whose landmarks the table lacks (a file of one side and one CT
// dataset has only some segments) is listed in not_computed with the
// reason. The meshes: the subject's bone models (database/subject_inputs.h,
// medium resolution first) in the table's CT frame: of its side (and the
// midline bones) when the name gives one, of its CT dataset when it gives
// one (chapter V: D_up the pelvis, femora and patellae; D_low the rest).

#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/database/catalog.h"
#include "vakhum/database/catalog_entry.h"

namespace vakhum {

/// Every entry the preview reads or lists.
struct LandmarksPreviewInputs {
  CatalogEntry landmarks;
  /// The subject's bone models of the file's side and CT dataset (listed
  /// for virtual palpation only).
  std::vector<CatalogEntry> meshes;
};

/// The inputs of the preview of `entry`. Throws InputError when it is no
/// landmarks entry.
LandmarksPreviewInputs landmarks_preview_inputs(const Catalog& catalog, const CatalogEntry& entry);

/// The JSON text above. Throws InputError when the table's protocol cannot
/// be told (infer_protocol), ParseError when the table does not read.
std::string landmarks_preview_json(const std::filesystem::path& root, const LandmarksPreviewInputs& inputs);

}  // namespace vakhum
