#include "vakhum/fe/fe_mesh.h"

#include <array>
#include <cmath>
#include <unordered_set>

#include "vakhum/io/parse_error.h"

namespace vakhum {

namespace {

struct TypeFacts {
  ElementType type;
  std::string_view name;
  std::size_t nodes;
  int dimension;
  std::size_t corners;  ///< the leading nodes that are corners (never missing)
};

constexpr std::array<TypeFacts, 14> type_facts = {{
    {ElementType::line2, "line2", 2, 1, 2},
    {ElementType::tri3, "tri3", 3, 2, 3},
    {ElementType::quad4, "quad4", 4, 2, 4},
    {ElementType::tetra4, "tetra4", 4, 3, 4},
    {ElementType::pyramid5, "pyramid5", 5, 3, 5},
    {ElementType::wedge6, "wedge6", 6, 3, 6},
    {ElementType::hexa8, "hexa8", 8, 3, 8},
    {ElementType::tri6, "tri6", 6, 2, 3},
    {ElementType::quad8, "quad8", 8, 2, 4},
    {ElementType::tetra10, "tetra10", 10, 3, 4},
    {ElementType::pyramid13, "pyramid13", 13, 3, 5},
    {ElementType::wedge15, "wedge15", 15, 3, 6},
    {ElementType::hexa20, "hexa20", 20, 3, 8},
    {ElementType::quad9, "quad9", 9, 2, 4},
}};

const TypeFacts& facts(ElementType type) { return type_facts[static_cast<std::size_t>(type)]; }

// Ids must be > 0 and unique; `what` is "node", "element" or "material".
template <typename Id>
void check_ids(const std::vector<Id>& ids, const char* what, const std::string& context) {
  std::unordered_set<Id> seen;
  seen.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] <= 0) {
      throw InputError(context + ": " + what + " " + std::to_string(i + 1) + " has id " + std::to_string(ids[i]) +
                       ", expected an id above 0");
    }
    if (!seen.insert(ids[i]).second) {
      throw InputError(context + ": " + what + " id " + std::to_string(ids[i]) + " is given twice");
    }
  }
}

}  // namespace

std::size_t node_count(ElementType type) { return facts(type).nodes; }
std::size_t corner_count(ElementType type) { return facts(type).corners; }
int dimension(ElementType type) { return facts(type).dimension; }
std::string_view element_type_name(ElementType type) { return facts(type).name; }

std::optional<ElementType> element_type_from_name(std::string_view name) {
  for (const TypeFacts& f : type_facts) {
    if (f.name == name) return f.type;
  }
  return std::nullopt;
}

void check_fe_mesh(const FeMesh& mesh, const std::string& context) {
  if (mesh.node_ids.size() != mesh.nodes.size()) {
    throw InputError(context + ": " + std::to_string(mesh.node_ids.size()) + " node ids for " +
                     std::to_string(mesh.nodes.size()) + " nodes");
  }
  check_ids(mesh.node_ids, "node", context);
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    if (!mesh.nodes[n].allFinite()) {
      throw InputError(context + ": node " + std::to_string(mesh.node_ids[n]) + " has a NaN or infinite coordinate");
    }
  }
  std::vector<std::int64_t> element_ids(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) element_ids[e] = mesh.elements[e].id;
  check_ids(element_ids, "element", context);
  std::vector<std::int64_t> material_ids(mesh.materials.size());
  for (std::size_t m = 0; m < mesh.materials.size(); ++m) material_ids[m] = mesh.materials[m].id;
  check_ids(material_ids, "material", context);
  const std::unordered_set<std::int64_t> materials(material_ids.begin(), material_ids.end());
  for (const FeElement& element : mesh.elements) {
    const TypeFacts& f = facts(element.type);
    const std::string name = context + ": element " + std::to_string(element.id) + " (" + std::string(f.name) + ")";
    if (element.nodes.size() != f.nodes) {
      throw InputError(name + " has " + std::to_string(element.nodes.size()) + " nodes, expected " +
                       std::to_string(f.nodes));
    }
    for (std::size_t k = 0; k < element.nodes.size(); ++k) {
      const std::uint32_t node = element.nodes[k];
      if (node == FeElement::missing_node && k >= f.corners) continue;  // an ANSYS missing mid-side node
      if (node >= mesh.nodes.size()) {
        throw InputError(name + ": node " + std::to_string(k + 1) + " is not a node of the mesh");
      }
    }
    if (element.material != 0 && !materials.count(element.material)) {
      throw InputError(name + " refers to material " + std::to_string(element.material) +
                       ", which the mesh does not define");
    }
  }
}

}  // namespace vakhum
