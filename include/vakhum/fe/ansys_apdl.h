#pragma once
// ANSYS APDL input (guide chapter IV: "ANSYS input format"): the commands
// /PREP7, N, ET, MP (EX, NUXY or PRXY, DENS), TYPE, MAT, REAL, E, EN,
// EMORE, FINISH, as BONEMAT's exporters and HyperMesh write them. The reader
// also takes the NBLOCK/EBLOCK blocks of a CDB archive in the same deck
// (HyperMesh writes them into .inp decks): see ansys_cdb.h.

#include <filesystem>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

/// Reads an APDL deck. Element types come from ET (the ANSYS element
/// number: SOLID185/45 hexa8 or its degenerate wedge, pyramid and tetra
/// forms, SOLID285 tetra4, SOLID187/92 tetra10, SOLID186/95 hexa20 and its
/// degenerate forms; MESH200, SHELL181/281, SURF154 and other surface
/// types by node count); for a type the reader does not know, from the
/// node count. Commands that build no mesh (CSYS, CM, D, F, ...) are kept
/// verbatim in FeMesh::extras (format "ansys-apdl"). Throws ParseError.
FeMesh read_ansys_apdl(const std::filesystem::path& path);

/// Writes /PREP7, ET per element type (4 nodes -> 285, 8 -> 45, 10 -> 187,
/// 20 -> 186, wedges and pyramids as degenerate 45/186, triangles and
/// quadrilaterals 181/281, lines 180), MP EX/NUXY/DENS per material, N per
/// node, then per element TYPE/MAT/REAL (when they change) and EN + EMORE,
/// the kept APDL extras, FINISH. Numbers in the shortest form that reads
/// back exactly. Throws InputError for a mesh check_fe_mesh refuses or an
/// element type ANSYS has no element for here (quad9).
void write_ansys_apdl(const FeMesh& mesh, const std::filesystem::path& path);

}  // namespace vakhum
