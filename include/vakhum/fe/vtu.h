#pragma once
// VTK XML UnstructuredGrid (.vtu), for ParaView: the mesh with the node and
// element ids as point and cell data ("node_id", "element_id", and the
// element's "property"), and, when the mesh has materials, cell data
// "material" (id), "E" (MPa), "nu" and "density" (g/cm^3, NaN where the
// material gives none; NaN for E, nu and density of an element without
// material), and the whole material table as FieldData (material_id,
// material_E, material_nu, material_density), so that materials no element
// uses are kept too.

#include <filesystem>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

/// Reads a .vtu: DataArrays in format="ascii" or format="binary" (inline
/// base64, header_type UInt32 or UInt64, no compressor), one Piece. Node
/// and element ids from node_id/element_id when present (else 1..n),
/// materials from the FieldData table, else from the cell data of
/// the first element of each material. Throws ParseError.
FeMesh read_vtu(const std::filesystem::path& path);

/// Writes ASCII DataArrays, numbers in the shortest form that reads back
/// exactly (nodes bit-exact). Throws InputError for a mesh check_fe_mesh
/// refuses or a missing mid-side node (VTK has no such cell).
void write_vtu(const FeMesh& mesh, const std::filesystem::path& path);

}  // namespace vakhum
