// A triangle mesh as glTF 2.0 binary (Khronos Group, "glTF 2.0
// Specification", 2021: §3.4 units, §3.7.2 meshes and vertex attributes,
// §4.4 GLB); vertex colours decoded from sRGB (IEC 61966-2-1:1999).
#include "vakhum/surface/mesh_glb.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <unordered_map>

#include "vakhum/io/glb_writer.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/decimate.h"

namespace vakhum {
namespace {

// The sRGB transfer function inverted: an 8-bit sRGB value as linear light.
float linear_from_srgb(std::uint8_t value) {
  const double c = value / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

}  // namespace

std::string mesh_glb(const TriMesh& input, const MeshGlbOptions& options) {
  check_tri_mesh(input, options.name);
  if (input.triangles.empty()) throw InputError(options.name + ": the mesh has no triangle to show");
  const bool coloured = !options.triangle_colours.empty();
  if (coloured && options.triangle_colours.size() != input.triangles.size()) {
    throw InputError(options.name + ": " + std::to_string(options.triangle_colours.size()) + " triangle colours for " +
                     std::to_string(input.triangles.size()) + " triangles");
  }
  if (!options.extras.is_object()) throw InputError(options.name + ": the scene's extras must be a JSON object");

  // The colours as patch labels, so that decimation carries them.
  TriMesh mesh;
  mesh.vertices = input.vertices;
  mesh.triangles = input.triangles;
  std::vector<std::array<std::uint8_t, 3>> class_colours;
  if (coloured) {
    std::map<std::array<std::uint8_t, 3>, std::uint32_t> classes;
    mesh.triangle_patch.reserve(mesh.triangles.size());
    for (const auto& colour : options.triangle_colours) {
      const auto [it, added] = classes.emplace(colour, static_cast<std::uint32_t>(class_colours.size()));
      if (added) class_colours.push_back(colour);
      mesh.triangle_patch.push_back(it->second);
    }
    mesh.patches.resize(class_colours.size());
  }
  bool decimated = false;
  if (options.max_triangles > 0 && mesh.triangles.size() > options.max_triangles) {
    DecimateOptions decimation;
    decimation.target_facets = options.max_triangles;
    mesh = decimate(mesh, decimation).mesh;
    decimated = true;
  }

  // One output vertex per (vertex, colour) in use, in order of first use.
  const std::uint64_t class_count = std::max<std::uint64_t>(1, class_colours.size());
  std::unordered_map<std::uint64_t, std::uint32_t> output_of;
  output_of.reserve(mesh.triangles.size() * 2);
  std::vector<std::uint32_t> source, colour_of;
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::uint32_t colour = coloured ? mesh.triangle_patch[t] : 0;
    for (const std::uint32_t v : mesh.triangles[t]) {
      const auto [it, added] = output_of.emplace(v * class_count + colour, static_cast<std::uint32_t>(source.size()));
      if (added) {
        source.push_back(v);
        colour_of.push_back(colour);
      }
      indices.push_back(it->second);
    }
  }
  std::vector<Eigen::Vector3d> normal_sum(source.size(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t < indices.size(); t += 3) {
    const Eigen::Vector3d& a = mesh.vertices[source[indices[t]]];
    const Eigen::Vector3d area_normal = (mesh.vertices[source[indices[t + 1]]] - a).cross(mesh.vertices[source[indices[t + 2]]] - a);
    for (int k = 0; k < 3; ++k) normal_sum[indices[t + static_cast<std::size_t>(k)]] += area_normal;
  }
  std::vector<float> positions, normals, colours;
  positions.reserve(3 * source.size());
  normals.reserve(3 * source.size());
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[source[i]];
    const double length = normal_sum[i].norm();
    const Eigen::Vector3d n = length > 0 ? Eigen::Vector3d(normal_sum[i] / length) : Eigen::Vector3d::UnitZ();
    for (int k = 0; k < 3; ++k) {
      positions.push_back(static_cast<float>(p[k] * metres_per_mm));
      normals.push_back(static_cast<float>(n[k]));
      if (coloured) colours.push_back(linear_from_srgb(class_colours[colour_of[i]][static_cast<std::size_t>(k)]));
    }
  }

  GlbBuffer buffer;
  nlohmann::ordered_json attributes = {
      {"POSITION", buffer.add_floats(positions, 3, true, GltfTarget::array_buffer)},
      {"NORMAL", buffer.add_floats(normals, 3, false, GltfTarget::array_buffer)}};
  if (coloured) attributes["COLOR_0"] = buffer.add_floats(colours, 3, false, GltfTarget::array_buffer);
  const std::size_t index = buffer.add_indices(indices);

  nlohmann::json extras = options.extras;
  extras["vakhum_mesh"] = {{"triangles", input.triangles.size()},
                           {"vertices", input.vertices.size()},
                           {"shown_triangles", mesh.triangles.size()},
                           {"decimated", decimated}};
  const nlohmann::ordered_json base =
      coloured ? nlohmann::ordered_json::array({1, 1, 1, 1}) : nlohmann::ordered_json::array({0.89, 0.86, 0.79, 1});
  nlohmann::ordered_json document = {
      {"asset", {{"version", "2.0"}, {"generator", "vakhum mesh_glb"}}},
      {"scene", 0},
      {"scenes", nlohmann::ordered_json::array({{{"name", options.name}, {"nodes", nlohmann::ordered_json::array({0})}, {"extras", extras}}})},
      {"nodes", nlohmann::ordered_json::array({{{"name", options.name}, {"mesh", 0}}})},
      {"meshes", nlohmann::ordered_json::array({{{"name", options.name},
                                                  {"primitives", nlohmann::ordered_json::array({{{"attributes", attributes},
                                                                                                  {"indices", index},
                                                                                                  {"material", 0},
                                                                                                  {"mode", 4}}})}}})},
      {"materials", nlohmann::ordered_json::array(
                        {{{"name", coloured ? "vertex colours" : "bone"},
                          {"pbrMetallicRoughness", {{"baseColorFactor", base}, {"metallicFactor", 0}, {"roughnessFactor", 0.8}}}}})}};
  buffer.add_members(document);
  return buffer.glb(document);
}

}  // namespace vakhum
