#pragma once
// Patran 2.5 neutral file (guide chapter IV: "NEUTRAL (Patran 2.5)"), the
// format BONEMAT reads and writes. Packets: 25 title, 26 summary, 1 node,
// 2 element, 3 material, 4 element property, 21 named component, 99 end.
// Each packet begins with a header card (I2,8I8): IT ID IV KC N1..N5, then
// KC data cards. Fields are read by column, since some writers (HyperMesh)
// abut them; an element's node card may hold all its nodes on one line, as
// BONEMAT writes it. Layouts and sources: docs/fe-formats.md.

#include <filesystem>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum {

/// Reads nodes (packet 1), elements (2: bar, tri, quad, tet, wedge, hex,
/// linear and quadratic), materials (3, BONEMAT's layout: rho at value 2,
/// Ex at 27, nu at 30) and the title (25). Packets 4 and 21, and any other,
/// are kept verbatim in FeMesh::extras (format "patran"). Throws ParseError.
FeMesh read_patran_neutral(const std::filesystem::path& path);

/// Writes packets 25, 26, 1, 2 (PID = FeElement::property, the material id
/// when it is 0), 3 (96 values as BONEMAT writes them: rho at 2, Ex Ey Ez
/// at 27-29, nu at 30-32, G = E / (2 (1 + nu)) at 33-35), the kept Patran
/// extras, then 99. Coordinates in E16.9 (10 significant digits: not
/// bit-exact). Throws InputError for a mesh check_fe_mesh refuses.
void write_patran_neutral(const FeMesh& mesh, const std::filesystem::path& path);

}  // namespace vakhum
