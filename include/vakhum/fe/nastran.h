#pragma once
// NASTRAN bulk data (guide chapter IV: "NASTRAN ... input format"). Cards
// GRID, CHEXA, CPENTA, CTETRA (linear and quadratic), PSOLID and MAT1, in
// small field (10 fields of 8 columns), large field (GRID*: 8 + 4 x 16 + 8,
// continued by a card that begins with '*') and free field (commas);
// continuation cards; implicit exponents ("2.9+7" = 2.9e7); INCLUDE.
// Layouts and sources: docs/fe-formats.md.

#include <filesystem>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

/// Reads the bulk data section (after BEGIN BULK when the file has one, up
/// to ENDDATA). INCLUDE 'file' is read relative to the including file, at
/// most 16 deep, and a file that includes itself (directly or not) is a
/// ParseError. Every other bulk card (CQUAD4, SPC1, PARAM, ...) is kept
/// verbatim, in order, in FeMesh::extras (format "nastran"), as is the
/// executive and case control before BEGIN BULK. GRID's CP and CD must be
/// blank or 0 (basic frame): a GRID in another frame is a ParseError, since
/// its coordinates would be wrong. Throws ParseError.
FeMesh read_nastran(const std::filesystem::path& path);

enum class NastranField { small, large };

/// Writes BEGIN BULK, the kept NASTRAN extras, MAT1, PSOLID, GRID, the
/// element cards, ENDDATA. Large field by default: its 16 columns hold the
/// 17 significant digits that read back as the same double, so nodes round
/// trip bit-exact; small field rounds to 8 columns. Throws InputError for a
/// mesh check_fe_mesh refuses or an element that is not a solid (the
/// writer has cards for the solids only).
void write_nastran(const FeMesh& mesh, const std::filesystem::path& path, NastranField field = NastranField::large);

}  // namespace vakhum
