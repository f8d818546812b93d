#pragma once
// What the FE readers and writers share (internal): case-insensitive words,
// Fortran/NASTRAN numbers, and FeMeshBuilder, which collects nodes and
// elements by file id with the line each came from and resolves the
// elements' node ids at the end (NASTRAN and Abaqus allow an element before
// its nodes).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "vakhum/fe/fe_mesh.h"

namespace vakhum::fe_text {

/// ASCII upper case.
std::string upper(std::string_view text);
/// Whether `text` begins with `prefix` (upper case), ignoring case.
bool starts_with_word(std::string_view text, std::string_view prefix);
/// Blanks (spaces, tabs, CR) at both ends removed.
std::string_view strip(std::string_view text);

/// A whole token, blanks around it allowed, as an integer.
std::optional<std::int64_t> parse_integer(std::string_view token);

/// A whole token, blanks around it allowed, as a finite real in the forms
/// Fortran and NASTRAN write: "1.5", "1.5E+3", "1.5D+3", "1.5+3" and
/// "-1.5-3" (the implicit exponent of NASTRAN and of Fortran's E format when
/// the exponent has 3 digits: "1.0-100"), ".5", "5." and integers.
std::optional<double> parse_real(std::string_view token);

/// Appends the shortest text that reads back as exactly `value`, with a
/// '.' or an exponent so that it reads as a real ("2." not "2").
void append_real(std::string& out, double value);

/// Collects a mesh as a reader finds it.
class FeMeshBuilder {
 public:
  explicit FeMeshBuilder(std::string file) : file_(std::move(file)) {}

  FeMesh& mesh() { return mesh_; }
  const std::string& file() const { return file_; }

  /// A node; ParseError at `line` for an id <= 0 or given twice.
  void add_node(std::int64_t id, const Eigen::Vector3d& position, std::size_t line);
  /// An element on node ids (0 for a missing mid-side node); its nodes
  /// resolved by finish(). ParseError at `line` for an id <= 0 or given twice.
  void add_element(std::int64_t id, ElementType type, std::vector<std::int64_t> node_ids, std::int64_t material,
                   std::int64_t property, std::size_t line);
  /// The last element added, for a reader that continues it (EMORE).
  FeElement* last_element();
  std::vector<std::int64_t>* last_element_node_ids();
  /// A material; ParseError at `line` for an id <= 0. A material id given
  /// again updates the same material (ANSYS MP EX, then MP NUXY).
  FeMaterial& material(std::int64_t id, std::size_t line);
  bool has_node(std::int64_t id) const { return node_index_.count(id) != 0; }
  std::int64_t max_element_id() const { return max_element_id_; }
  std::int64_t max_node_id() const { return max_node_id_; }

  /// Resolves every element's node ids (ParseError at the element's line for
  /// an id that is no node, a corner given as 0, a material that is not
  /// defined) and returns the mesh.
  FeMesh finish();

 private:
  std::string file_;
  FeMesh mesh_;
  std::unordered_map<std::int64_t, std::uint32_t> node_index_;
  std::unordered_map<std::int64_t, std::size_t> element_index_;
  std::unordered_map<std::int64_t, std::size_t> material_index_;
  std::vector<std::vector<std::int64_t>> element_node_ids_;
  std::vector<std::size_t> element_lines_;
  std::int64_t max_element_id_ = 0;
  std::int64_t max_node_id_ = 0;
};

/// Node `k` of `element` as a file id (0 for a missing node).
std::int64_t node_id(const FeMesh& mesh, const FeElement& element, std::size_t k);

}  // namespace vakhum::fe_text
