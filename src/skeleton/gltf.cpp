// glTF 2.0 binary (Khronos Group, "glTF 2.0 Specification", 2021: §3.5
// accessors, §3.7 nodes and hierarchy, §3.11 animations, §4.4 GLB).
#include "vakhum/skeleton/gltf.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scene_text.h"
#include "scene_walk.h"
#include "vakhum/geometry/quaternion.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/glb_writer.h"

namespace vakhum {
namespace {

using Json = nlohmann::ordered_json;

// A vector's components rounded to float32 (gltf_number), as a JSON array.
template <class Vector>
Json float_array(const Vector& v) {
  Json out = Json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(gltf_number(v[k]));
  return out;
}

// A colour's components rounded to 3 decimals, as the VRML and X3D files
// write them, then opaque.
Json colour_factor(const Eigen::Vector3d& colour) {
  Json out = Json::array();
  for (int k = 0; k < 3; ++k) out.push_back(std::round(colour[k] * 1000.0) / 1000.0);
  return out;
}

// glTF stores a rotation as a unit quaternion x y z w.
Eigen::Vector4d gltf_quaternion(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector4d q = quaternion_from_matrix(rotation);  // w x y z
  return {q[1], q[2], q[3], q[0]};
}

// The .glb, one scene_walk.h callback at a time: node j is joint j.
class GltfEmitter final : public SceneEmitter {
 public:
  GltfEmitter(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : a_(animation), style_(style), scene_(scene) {}

  std::string take_glb() { return buffer_.glb(document_); }

  void begin_joint(std::size_t j, std::size_t, const std::optional<RigidTransform>& rest) override {
    Json node = {{"name", a_.joints[j].name}};
    const std::vector<std::size_t> children = joint_children(a_, j);
    if (!children.empty()) node["children"] = children;
    nodes_[j] = std::move(node);
    rests_.resize(a_.joints.size());
    rests_[j] = rest;
  }

  void begin_segment(std::size_t j, std::size_t) override {
    primitives_ = Json::array();
    if (!a_.joints[j].shapes.empty()) material_ = material_of(a_.joints[j]);
  }

  void shape(std::size_t, const AnimationShape& shape, std::size_t) override {
    std::vector<float> positions;
    positions.reserve(3 * shape.mesh.vertices.size());
    for (const Eigen::Vector3d& p : shape.mesh.vertices) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p[k] * metres_per_mm));
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * shape.mesh.triangles.size());
    for (const auto& t : shape.mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
    primitive(positions, indices, material_);
  }

  void end_segment(std::size_t j, std::size_t) override {
    if (primitives_.empty()) return;
    meshes_.push_back({{"name", a_.joints[j].segment_name}, {"primitives", std::move(primitives_)}});
    nodes_[j]["mesh"] = meshes_.size() - 1;
  }

  // The rest TRS after the mesh. glTF nodes have no centre: p -> R p + t directly.
  void end_joint(std::size_t j, std::size_t) override {
    if (!rests_[j]) return;
    nodes_[j]["rotation"] = float_array(gltf_quaternion(rests_[j]->rotation));
    nodes_[j]["translation"] = float_array(Eigen::Vector3d(rests_[j]->translation * metres_per_mm));
  }

  // The animation: one time accessor, t = (n - 1) * interval.
  void end_skeleton() override {
    std::vector<float> times;
    for (std::size_t n = 0; n < a_.frames; ++n) times.push_back(static_cast<float>(a_.time(n)));
    time_ = buffer_.add_floats(times, 1, true, GltfTarget::none);
  }

  // Two samplers and channels per moving joint.
  void motion(std::size_t j, const std::vector<RigidTransform>& local) override {
    std::vector<float> rotations;
    std::vector<float> translations;
    Eigen::Vector4d previous(0, 0, 0, 1);
    for (const RigidTransform& motion : local) {
      Eigen::Vector4d q = gltf_quaternion(motion.rotation);
      if (q.dot(previous) < 0.0) q = -q;  // the same rotation, no detour through the interpolation
      previous = q;
      for (int k = 0; k < 4; ++k) rotations.push_back(static_cast<float>(q[k]));
      for (int k = 0; k < 3; ++k) translations.push_back(static_cast<float>(motion.translation[k] * metres_per_mm));
    }
    for (const auto& [values, components, path] :
         {std::tuple{&rotations, std::size_t{4}, "rotation"}, std::tuple{&translations, std::size_t{3}, "translation"}}) {
      const std::size_t output = buffer_.add_floats(*values, components, false, GltfTarget::none);
      channels_.push_back({{"sampler", samplers_.size()}, {"target", {{"node", j}, {"path", path}}}});
      samplers_.push_back({{"input", time_}, {"output", output}, {"interpolation", "LINEAR"}});
    }
  }

  void end_scene() override {
    // The scene's other roots: the ground (SceneOptions::ground) and the
    // camera of side_view (glTF cameras look along their node's -z, y up).
    Json roots = Json::array({0});
    if (scene_.ground) {
      ground_mesh();
      nodes_.push_back({{"name", "ground"}, {"mesh", meshes_.size() - 1}});
      roots.push_back(nodes_.size() - 1);
    }
    const SideView view = side_view(a_);
    const Eigen::Vector3d eye = view.position * metres_per_mm;
    const Eigen::AlignedBox3d box = animation_bounds(a_);
    const double reach = (eye - box.center() * metres_per_mm).norm() + box.sizes().norm() * metres_per_mm;  // m
    nodes_.push_back({{"name", "right_side_view"}, {"camera", 0}, {"translation", float_array(eye)}});
    roots.push_back(nodes_.size() - 1);
    const Json camera = {{"name", "right side, the whole motion"},
                         {"type", "perspective"},
                         {"perspective",
                          {{"yfov", gltf_number(view.field_of_view)},
                           {"znear", 0.01},
                           {"zfar", gltf_number(std::max(10.0, 4.0 * reach))}}}};

    document_ = {{"asset", {{"version", "2.0"}, {"generator", "vakhum animate"}}},
                 {"scene", 0},
                 {"scenes", Json::array({{{"name", a_.name}, {"nodes", roots}}})},
                 {"nodes", nodes_},
                 {"cameras", Json::array({camera})}};
    if (!meshes_.empty()) {
      document_["meshes"] = meshes_;
      document_["materials"] = materials_;
    }
    if (!channels_.empty()) {
      document_["animations"] = Json::array({{{"name", a_.name}, {"samplers", samplers_}, {"channels", channels_}}});
    }
    buffer_.add_members(document_);
  }

 private:
  void primitive(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices, std::size_t material) {
    const std::size_t position = buffer_.add_floats(positions, 3, true, GltfTarget::array_buffer);
    const std::size_t index = buffer_.add_indices(indices);
    primitives_.push_back(
        {{"attributes", {{"POSITION", position}}}, {"indices", index}, {"material", material}, {"mode", 4}});
  }

  // The ground plane (ground_corners): one quad, its material double-sided.
  void ground_mesh() {
    std::vector<float> positions;
    for (const Eigen::Vector3d& corner : ground_corners(a_)) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(corner[k] * metres_per_mm));
    }
    const Eigen::Vector3d colour = scene_text::ground_colour();
    Json base = colour_factor(colour);
    base.push_back(1);
    materials_.push_back({{"name", "ground"},
                          {"doubleSided", true},
                          {"emissiveFactor", colour_factor(scene_text::ground_emissive_colour())},
                          {"pbrMetallicRoughness", {{"baseColorFactor", base}, {"metallicFactor", 0}, {"roughnessFactor", 1}}}});
    primitives_ = Json::array();
    primitive(positions, {0, 1, 2, 0, 2, 3}, materials_.size() - 1);
    meshes_.push_back({{"name", "ground"}, {"primitives", std::move(primitives_)}});
  }

  // One material per colour: per side for segments, one bone-white for bones.
  std::size_t material_of(const AnimationJoint& joint) {
    Json base = colour_factor(scene_text::shape_colour(joint, style_ == AnimationStyle::bones));
    base.push_back(1);
    const Json material = {
        {"name", style_ == AnimationStyle::bones ? "bone" : "segment"},
        {"pbrMetallicRoughness", {{"baseColorFactor", base}, {"metallicFactor", 0}, {"roughnessFactor", 0.8}}}};
    for (std::size_t m = 0; m < materials_.size(); ++m) {
      if (materials_[m] == material) return m;
    }
    materials_.push_back(material);
    return materials_.size() - 1;
  }

  const Animation& a_;
  AnimationStyle style_;
  SceneOptions scene_;
  GlbBuffer buffer_;
  Json document_;
  Json nodes_ = Json::array();
  Json meshes_ = Json::array();
  Json materials_ = Json::array();
  Json samplers_ = Json::array();
  Json channels_ = Json::array();
  std::vector<std::optional<RigidTransform>> rests_;  // per joint: frame 1 when it moves
  Json primitives_;           // of the segment being walked
  std::size_t material_ = 0;  // of the segment being walked
  std::size_t time_ = 0;      // the animation's time accessor
};

}  // namespace

std::string gltf_binary(const Animation& animation, AnimationStyle style, const SceneOptions& scene) {
  GltfEmitter emitter(animation, style, scene);
  walk_scene(animation, emitter);
  return emitter.take_glb();
}

void write_gltf_binary(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
                       const SceneOptions& scene) {
  check_animation_meshes(animation, path);
  write_file_atomically(path, gltf_binary(animation, style, scene));
}

}  // namespace vakhum
