#pragma once
// One triangle mesh as glTF 2.0 binary (.glb; Khronos glTF 2.0
// Specification, 2021, §3.7.2 meshes, §4.4 GLB): the website's 3D preview of
// a bone (guide chapter III) or of an FE mesh's boundary (fe/fe_preview.h),
// for three.js's GLTFLoader or any other glTF viewer.
//
// Layout: one scene, one node, one mesh with one triangle primitive:
//   - POSITION: float32 VEC3 in metres, as glTF requires (§3.4: "the units
//     for all linear distances are meters"): the mesh's mm times 0.001, in
//     the mesh's own frame (the CT frame for the guide's bones, §3.2), with
//     min/max;
//   - NORMAL: float32 VEC3, unit, the area-weighted mean of the normals of
//     the vertex's triangles (counter-clockwise corners: the right-hand
//     rule points outwards);
//   - COLOR_0 (only with triangle colours): float32 VEC3, linear RGB as
//     glTF defines vertex colours (§3.7.2.1), each sRGB byte decoded with
//     the sRGB transfer function (IEC 61966-2-1). A vertex shared by
//     triangles of different colours is split into one vertex per colour,
//     so each triangle shows its own colour exactly;
//   - indices: uint32 SCALAR;
//   - one material: metallic 0, roughness 0.8, base colour bone-white
//     without vertex colours, white with them (COLOR_0 multiplies it).
// A mesh of more than max_triangles triangles is decimated first
// (surface/decimate.h, quadric error collapse; triangle colours travel as
// patch labels, which decimation keeps). The scene's extras hold the
// options' extras plus "vakhum_mesh": {"triangles", "vertices" of the input,
// "shown_triangles", "decimated"}; three.js exposes them as
// gltf.scene.userData.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct MeshGlbOptions {
  /// Decimate to this many triangles first when the mesh has more; 0: never.
  std::size_t max_triangles = 200000;
  /// Empty, or one sRGB colour per triangle of the mesh: COLOR_0.
  std::vector<std::array<std::uint8_t, 3>> triangle_colours;
  /// Members added to the scene's extras (a JSON object).
  nlohmann::json extras = nlohmann::json::object();
  /// The mesh's, node's and scene's name.
  std::string name = "mesh";
};

/// The .glb bytes. Throws InputError (io/parse_error.h) for a mesh that
/// check_tri_mesh refuses, an empty mesh, triangle colours that are not one
/// per triangle, or extras that are not a JSON object.
std::string mesh_glb(const TriMesh& mesh, const MeshGlbOptions& options = {});

}  // namespace vakhum
