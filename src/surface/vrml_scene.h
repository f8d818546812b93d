#pragma once
// VRML97 syntax level (ISO/IEC 14772-1:1997, Annex A grammar): text parsed
// into a generic node tree, without knowing any node type. Every node keeps
// its type name, DEF name and fields; field values are numbers, words
// (TRUE, FALSE), strings or child nodes. DEF/USE are resolved while parsing
// (a USE shares the DEF'd node), PROTO/EXTERNPROTO declarations and ROUTEs
// are skipped, so are Script interface declarations' types.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vrml_lexer.h"

namespace vakhum {

struct VrmlNode;
using VrmlNodePtr = std::shared_ptr<const VrmlNode>;

struct VrmlField {
  std::string_view name;
  std::size_t line = 0;              ///< line of the field name
  std::vector<double> numbers;       ///< SFFloat/SFInt32/MFVec3f... values in order
  /// (index into numbers, line) at each line change, to locate a number.
  std::vector<std::pair<std::size_t, std::size_t>> number_lines;
  std::vector<std::string_view> words;  ///< TRUE / FALSE
  std::vector<std::string> strings;     ///< unescaped SFString/MFString values
  std::vector<VrmlNodePtr> nodes;       ///< SFNode/MFNode values (NULL left out)
  /// Where each of `nodes` is written: the line of its USE, or of its DEF or type name.
  struct NodeSite {
    std::size_t line = 0;
    bool is_use = false;
  };
  std::vector<NodeSite> node_sites;     ///< parallel to `nodes`

  /// The line on which numbers[index] stands.
  std::size_t line_of_number(std::size_t index) const;
};

struct VrmlNode {
  std::string_view type;      ///< "Transform", "Shape", ... or a PROTO's name
  std::string_view def_name;  ///< DEF name, or empty
  std::size_t line = 0;       ///< line of the type name
  std::vector<VrmlField> fields;

  /// The field `name`, or nullptr when the file leaves it at its default.
  const VrmlField* field(std::string_view name) const;
};

/// Deepest node nesting accepted (guards the parser's recursion).
constexpr std::size_t vrml_max_nesting = 256;

/// Parses a whole VRML97 file (header "#VRML V2.0 utf8" required) into its
/// root nodes. Throws ParseError (file, line, what was expected) on: a
/// missing header, a node or list left open at the end of the file (the
/// line where it started), a USE of an undefined name, a token that fits
/// nowhere, nesting deeper than vrml_max_nesting.
/// @param text  the file's text; the tree refers into it, keep it alive
/// @param root_sites  if given, receives where each root is written (parallel to the result)
std::vector<VrmlNodePtr> parse_vrml_scene(std::string_view text, const std::string& name,
                                          std::vector<VrmlField::NodeSite>* root_sites = nullptr);

}  // namespace vakhum
