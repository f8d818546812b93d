#pragma once
// Text for the XML formats vakhum writes (X3D, SVG, VTK .vtp/.pvd).

#include <string>
#include <string_view>

namespace vakhum {

/// `text` with & < > " escaped, for element text and attribute values.
std::string xml_escaped(std::string_view text);

}  // namespace vakhum
