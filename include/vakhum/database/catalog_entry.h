#pragma once
// One entry of the catalog of a VAKHUM repository tree (guide chapter I):
// one data file, loose or an archive member, with what its content is (kind,
// format and the reader's figures, database/entry_content.h) and what its
// name says (database/name_facts.h). The JSON form is what `vakhum db ls
// --json`, `db show --json` and the website's API print; its keys are in
// docs/database-layout.md.

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "vakhum/database/name_facts.h"

namespace vakhum {

struct CatalogEntry {
  std::int64_t id = 0;       ///< the catalog's row id, stable across re-indexing of an unchanged entry
  std::string path;          ///< relative to ROOT, '/'-separated; a member is "ARCHIVE.zip/MEMBER"
  std::string archive;       ///< the archive of a member ("DATA/vakhum_stl/x.zip"), empty for a loose file
  /// doc, ct, landmarks, alignment, registration, mesh, fe, pgd, simulation or other.
  std::string kind = "other";
  /// dicom, stl, surf, vrml, obj, ply, pgd, nastran, neutral, ansys, abaqus,
  /// vtu, text or pdf; empty when unknown (binary data of no known format).
  std::string format;
  NameFacts facts;           ///< from the path
  std::uint64_t bytes = 0;   ///< the file's size (a member's uncompressed size)
  std::string sha256;        ///< of the bytes, 64 hex digits
  /// The reader's figures as a JSON object, under the key names of that
  /// kind's own `info --json`: facets, vertices, bounding_box (mesh); frames,
  /// interval, rate_hz, segments (pgd); size, pixel_spacing, thickness (ct);
  /// landmarks (landmarks) ...
  nlohmann::json figures = nlohmann::json::object();
  /// Empty when the entry was read and its name understood; else why not
  /// ("unreadable: ...", "name not understood: ...").
  std::string problem;
  // What tells an unchanged entry without reading it again.
  std::int64_t mtime_ns = 0;  ///< modification time (a member's DOS time), ns since 1970
  std::uint32_t crc = 0;      ///< a member's CRC-32 from the central directory; 0 for a loose file
};

/// The entry as a JSON object: id, path, archive (or null), section, kind,
/// format, subject, registered_to, bone, side, resolution, level, dataset,
/// sequence, task, direction, trial, smoothed, simulation, role, bytes,
/// sha256, figures, problem; a fact the name does not give is null.
nlohmann::json entry_json(const CatalogEntry& entry);

}  // namespace vakhum
