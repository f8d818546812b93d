#pragma once
// ANSYS CDB archive (CDWRITE output): NBLOCK and EBLOCK blocks, each read by
// the Fortran format line that follows its header ("(3i8,6e16.9)",
// "(3i9,6e21.13e3)", "(19i8)", "(19i10)", ...), ET, MPTEMP/MPDATA. Element
// types as ansys_apdl.h says; a mid-side node given as 0 is
// FeElement::missing_node. Layouts and sources: docs/fe-formats.md.

#include <filesystem>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

/// Reads a CDB archive (and any APDL commands in it, as read_ansys_apdl).
/// An NBLOCK ends at "N,R5.3,LOC,-1," (or any "N," line) and an EBLOCK at
/// "-1". Other blocks and commands are kept verbatim in FeMesh::extras
/// (format "ansys-cdb"). Throws ParseError.
FeMesh read_ansys_cdb(const std::filesystem::path& path);

/// Writes /PREP7, ET, NBLOCK (3i9,6e21.13e3), EBLOCK (19i9) (wider integer
/// fields when an id has 9 digits or more), MPTEMP and
/// MPDATA EX/NUXY/DENS, the kept CDB extras, FINISH. 14 significant digits:
/// nodes are not bit-exact. Throws InputError as write_ansys_apdl.
void write_ansys_cdb(const FeMesh& mesh, const std::filesystem::path& path);

}  // namespace vakhum
