#pragma once
// What the ANSYS APDL and CDB readers and writers share (internal): one
// reader for both, since HyperMesh and CDWRITE mix commands (N, EN, MP) and
// blocks (NBLOCK, EBLOCK) in one deck, and the mapping between ANSYS
// element numbers (ET) and FeMesh element types.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum::ansys {

/// Reads an APDL deck or CDB archive; uninterpreted lines go to
/// FeMesh::extras with format `extras_format`.
FeMesh read_deck(const std::filesystem::path& path, const std::string& extras_format);

/// The ANSYS element (ET number) that holds `element`, and its node ids in
/// that element's order (degenerate forms for wedges, pyramids and
/// triangles; 0 for a missing mid-side node). InputError naming `file` for
/// a type with no ANSYS element here (quad9).
struct AnsysElement {
  int type_number = 0;
  std::vector<std::int64_t> nodes;
};
AnsysElement ansys_element(const FeMesh& mesh, const FeElement& element, const std::string& file);

}  // namespace vakhum::ansys
