#pragma once
// What the ANSYS APDL and CDB readers and writers share (internal): one
// reader for both, since HyperMesh and CDWRITE mix commands (N, EN, MP) and
// blocks (NBLOCK, EBLOCK) in one deck, and the mapping between ANSYS
// element numbers (ET) and FeMesh element types.

#include <cstdint>
#include <filesystem>
#include <map>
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

/// Every element of `mesh` as ansys_element gives it, and the ITYPE of each
/// ANSYS element number used: 1, 2, ... in increasing element number (the
/// `ET,itype,number` lines both writers begin with).
struct AnsysElements {
  std::vector<AnsysElement> elements;
  std::map<int, std::int64_t> itypes;
};
AnsysElements ansys_elements(const FeMesh& mesh, const std::string& file);

/// Ends a deck whose text so far is `text`: the mesh's kept lines of
/// `extras_format`, then FINISH; and writes it to `path` atomically.
void write_deck(const FeMesh& mesh, const std::string& extras_format, std::string& text,
                const std::filesystem::path& path);

}  // namespace vakhum::ansys
