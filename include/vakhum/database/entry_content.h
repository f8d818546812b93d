#pragma once
// What a file of the repository holds, told from its content with the
// chapters' own readers (guide chapter I: "the kind of an entry comes from
// its content"): an STL is a mesh wherever it sits. The name only adds
// facts, and breaks no tie but one: an FE file whose first cards are not
// recognised is still an FE file in the vakhum_fem section.
//
// Recognised, in this order:
//   %PDF-                                    doc, pdf
//   DICM at byte 128, or a bare data set     ct, dicom        (read_dicom_header)
//   #VRML with an H-Anim Humanoid or a
//   TimeSensor                               simulation, vrml
//   a bone surface                           mesh, stl|surf|vrml|obj|ply (read_mesh)
//   !URP/!DOF/!CAL records                   pgd, pgd         (parse_pgd)
//   an FE deck by its first cards (fe/fe_mesh_io.h fe_format_of_content),
//   read whole                               fe, patran|nastran|ansys-apdl|ansys-cdb|abaqus|vtu
//                                            (read_fe_mesh: nodes, elements, element_types,
//                                            materials, and the name's level)
//   C_low->up rows                           alignment, text  (parse_alignment)
//   a Table 3 registration table             registration, text
//   a landmark table (Tables 4-8)            landmarks, text
//   other text                               other, text (doc, text in the DOC section)
//   anything else                            other, no format

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "vakhum/database/name_facts.h"

namespace vakhum {

struct EntryContent {
  std::string kind = "other";  ///< as CatalogEntry::kind
  std::string format;          ///< as CatalogEntry::format, empty when unknown
  nlohmann::json figures = nlohmann::json::object();  ///< the reader's figures (CatalogEntry::figures)
  std::string problem;         ///< "unreadable: why", when the kind is known but its reader refused the file
};

/// The content of the input `path` (a file or an archive member), whose
/// bytes are `bytes`, with the name's facts as the only hint (the FE
/// section). Never throws for bad content: a file that looks like a kind
/// but does not read is that kind with a problem.
EntryContent read_entry_content(const std::filesystem::path& path, std::string_view bytes, const NameFacts& facts);

}  // namespace vakhum
