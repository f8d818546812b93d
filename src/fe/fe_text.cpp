#include "fe_text.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"

namespace vakhum::fe_text {

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return out;
}

bool starts_with_word(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    char c = text[i];
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (c != prefix[i]) return false;
  }
  return true;
}

std::string_view strip(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::optional<std::int64_t> parse_integer(std::string_view token) {
  token = strip(token);
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

std::optional<double> parse_real(std::string_view token) {
  token = strip(token);
  if (token.empty() || token.size() > 64) return std::nullopt;
  // Rewrite into the form from_chars reads: D -> E, an implicit exponent
  // (a sign after a digit or '.') gets its E.
  char text[160];  // room for an E before every sign
  std::size_t n = 0;
  for (std::size_t i = 0; i < token.size(); ++i) {
    char c = token[i];
    if (c == 'd' || c == 'D') c = 'E';
    if ((c == '+' || c == '-') && i > 0) {
      const char before = token[i - 1];
      if ((before >= '0' && before <= '9') || before == '.') text[n++] = 'E';
    }
    text[n++] = c;
  }
  const char* first = text;
  if (*first == '+') ++first;
  double value = 0;
  const auto [end, error] = std::from_chars(first, text + n, value, std::chars_format::general);
  if (error != std::errc() || end != text + n || !std::isfinite(value)) return std::nullopt;
  return value;
}

void append_real(std::string& out, double value) {
  const std::size_t start = out.size();
  append_shortest(out, value);
  if (out.find_first_of(".eEn", start) == std::string::npos) out += '.';
}

void FeMeshBuilder::add_node(std::int64_t id, const Eigen::Vector3d& position, std::size_t line) {
  if (id <= 0) throw ParseError(file_, line, "node id " + std::to_string(id) + ": expected an id above 0");
  if (mesh_.nodes.size() >= std::numeric_limits<std::uint32_t>::max() - 1) {
    throw ParseError(file_, line, "more than 2^32 - 2 nodes");
  }
  if (!node_index_.emplace(id, static_cast<std::uint32_t>(mesh_.nodes.size())).second) {
    throw ParseError(file_, line, "node " + std::to_string(id) + " is defined twice, expected unique node ids");
  }
  mesh_.node_ids.push_back(id);
  mesh_.nodes.push_back(position);
  if (id > max_node_id_) max_node_id_ = id;
}

void FeMeshBuilder::add_element(std::int64_t id, ElementType type, std::vector<std::int64_t> node_ids,
                                std::int64_t material, std::int64_t property, std::size_t line) {
  if (id <= 0) throw ParseError(file_, line, "element id " + std::to_string(id) + ": expected an id above 0");
  if (!element_index_.emplace(id, mesh_.elements.size()).second) {
    throw ParseError(file_, line, "element " + std::to_string(id) + " is defined twice, expected unique element ids");
  }
  FeElement element;
  element.id = id;
  element.type = type;
  element.material = material;
  element.property = property;
  mesh_.elements.push_back(std::move(element));
  element_node_ids_.push_back(std::move(node_ids));
  element_lines_.push_back(line);
  if (id > max_element_id_) max_element_id_ = id;
}

FeElement* FeMeshBuilder::last_element() { return mesh_.elements.empty() ? nullptr : &mesh_.elements.back(); }

std::vector<std::int64_t>* FeMeshBuilder::last_element_node_ids() {
  return element_node_ids_.empty() ? nullptr : &element_node_ids_.back();
}

FeMaterial& FeMeshBuilder::material(std::int64_t id, std::size_t line) {
  if (id <= 0) throw ParseError(file_, line, "material id " + std::to_string(id) + ": expected an id above 0");
  const auto [it, added] = material_index_.emplace(id, mesh_.materials.size());
  if (added) {
    FeMaterial material;
    material.id = id;
    mesh_.materials.push_back(material);
  }
  return mesh_.materials[it->second];
}

FeMesh FeMeshBuilder::finish() {
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    FeElement& element = mesh_.elements[e];
    const std::vector<std::int64_t>& ids = element_node_ids_[e];
    const std::string name = "element " + std::to_string(element.id) + " (" +
                             std::string(element_type_name(element.type)) + ")";
    if (ids.size() != node_count(element.type)) {
      throw ParseError(file_, element_lines_[e], name + ": " + std::to_string(ids.size()) + " nodes, expected " +
                                                     std::to_string(node_count(element.type)));
    }
    element.nodes.resize(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) {
      if (ids[k] == 0 && k >= corner_count(element.type)) {
        element.nodes[k] = FeElement::missing_node;  // ANSYS: a mid-side node left out
        continue;
      }
      const auto it = node_index_.find(ids[k]);
      if (it == node_index_.end()) {
        throw ParseError(file_, element_lines_[e], name + ": node " + std::to_string(k + 1) + " is " +
                                                       std::to_string(ids[k]) + ", expected the id of a node of the file");
      }
      element.nodes[k] = it->second;
    }
    if (element.material != 0 && !material_index_.count(element.material)) {
      throw ParseError(file_, element_lines_[e], name + ": material " + std::to_string(element.material) +
                                                     " is not defined in the file");
    }
  }
  return std::move(mesh_);
}

std::int64_t node_id(const FeMesh& mesh, const FeElement& element, std::size_t k) {
  const std::uint32_t node = element.nodes[k];
  return node == FeElement::missing_node ? 0 : mesh.node_ids[node];
}

}  // namespace vakhum::fe_text
