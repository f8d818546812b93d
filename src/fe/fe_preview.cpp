// The boundary of an FE mesh as a coloured glTF mesh, with its legend.
#include "vakhum/fe/fe_preview.h"

#include <limits>

#include "vakhum/fe/fe_boundary_faces.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_glb.h"

namespace vakhum {
namespace {

nlohmann::json legend(const FeColourKey& key, FeColouring colouring) {
  nlohmann::json out = {{"quantity", colouring == FeColouring::modulus    ? "E"
                                     : colouring == FeColouring::material ? "material"
                                                                          : "quality"},
                        {"unit", colouring == FeColouring::quality ? "" : "MPa"},
                        {"min", key.low},
                        {"max", key.high},
                        {"colormap", key.discrete ? "tableau10" : std::string(fe_colour_map_name)}};
  if (key.discrete) {
    nlohmann::json materials = nlohmann::json::array();
    for (const FeSwatch& s : key.swatches) {
      materials.push_back({{"id", s.material}, {"E", s.youngs_modulus}, {"colour", hex_colour(s.colour)}});
    }
    out["materials"] = materials;
  } else {
    nlohmann::json stops = nlohmann::json::array();
    for (int k = 0; k <= 8; ++k) stops.push_back(hex_colour(fe_colour_map(k / 8.0)));
    out["stops"] = stops;
  }
  return out;
}

}  // namespace

std::string fe_preview_glb(const FeMesh& mesh, const FePreviewOptions& options) {
  check_fe_mesh(mesh, options.name);
  const std::vector<FeFace> faces = fe_boundary_faces(mesh);
  if (faces.empty()) throw InputError(options.name + ": the mesh has no solid element (hexa8, tetra4) to show");
  const FeColours colours = fe_element_colours(mesh, options.colouring);

  // The boundary nodes, renumbered in order of first use.
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> vertex_of(mesh.nodes.size(), unused);
  TriMesh surface;
  MeshGlbOptions glb;
  const auto vertex = [&](std::uint32_t node) {
    if (vertex_of[node] == unused) {
      vertex_of[node] = static_cast<std::uint32_t>(surface.vertices.size());
      surface.vertices.push_back(mesh.nodes[node]);
    }
    return vertex_of[node];
  };
  for (const FeFace& face : faces) {
    const auto& n = face.nodes;
    surface.triangles.push_back({vertex(n[0]), vertex(n[1]), vertex(n[2])});
    glb.triangle_colours.push_back(colours.elements[face.element]);
    if (n.size() == 4) {
      surface.triangles.push_back({vertex(n[0]), vertex(n[2]), vertex(n[3])});
      glb.triangle_colours.push_back(colours.elements[face.element]);
    }
  }
  glb.max_triangles = options.max_triangles;
  glb.name = options.name;
  if (colours.key) glb.extras["vakhum_legend"] = legend(*colours.key, options.colouring);
  glb.extras["vakhum_fe"] = {{"elements", mesh.elements.size()},
                             {"nodes", mesh.nodes.size()},
                             {"materials", mesh.materials.size()},
                             {"boundary_faces", faces.size()}};
  return mesh_glb(surface, glb);
}

}  // namespace vakhum
