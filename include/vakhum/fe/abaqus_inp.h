#pragma once
// Abaqus input (.inp), the mesh format of py_bonemat_abaqus (Pegg & Gill
// 2016): *Heading, *Node, *Element, *Elset, *Solid Section, *Material,
// *Elastic, *Density, *Part / *Assembly / *Instance. Keywords and their
// parameters are case-insensitive; a data line that ends with a comma
// continues on the next. Layouts and sources: docs/fe-formats.md.

#include <filesystem>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

/// Reads the nodes and elements of a flat deck, or of every *Instance of
/// the *Assembly (a *Part without one is not part of the model), with the
/// instance's translation and rotation applied (translation first, then
/// the rotation of the angle in degrees about the axis through points a
/// and b). Element types: C3D4, C3D6, C3D8 (R, I, H), C3D10 (M, H), C3D15,
/// C3D20 (R, H), C3D5, C3D13, S3/S4/S6/S8 (R), CPS/CPE/CAX 3-8, T3D2/B31.
/// Materials from *Material with *Elastic and *Density, assigned through
/// *Solid Section, elset=, material=; a material named MAT_<n> keeps id n,
/// the others are numbered in file order. A second part whose ids collide
/// with the first's gets its ids shifted above them. Other keywords are kept
/// in FeMesh::extras (format "abaqus"). Throws ParseError.
FeMesh read_abaqus_inp(const std::filesystem::path& path);

/// Writes what py_bonemat_abaqus and meshio read: *Heading, one *Part
/// (name PART-1) with *Node, one *Element block per type, an *Elset and a
/// *Solid Section per material, *End Part, *Assembly with one *Instance,
/// *End Assembly, then *Material/*Density/*Elastic (names MAT_<id> when the
/// material has none), the kept Abaqus extras. Numbers in the shortest
/// form that reads back exactly (nodes bit-exact). Throws InputError for a
/// mesh check_fe_mesh refuses or a missing mid-side node.
void write_abaqus_inp(const FeMesh& mesh, const std::filesystem::path& path);

}  // namespace vakhum
