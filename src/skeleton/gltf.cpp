// glTF 2.0 binary (Khronos Group, "glTF 2.0 Specification", 2021: §3.5
// accessors, §3.7 nodes and hierarchy, §3.11 animations, §4.4 GLB).
#include "vakhum/skeleton/gltf.h"

#include <algorithm>
#include <cstdint>

#include "scene_text.h"
#include "vakhum/geometry/quaternion.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/glb_writer.h"
#include "vakhum/io/number_format.h"

namespace vakhum {
namespace {

class Builder {
 public:
  Builder(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : a_(animation), style_(style), scene_(scene) {}

  std::string glb() { return buffer_.glb(document()); }

 private:
  std::string mesh(const AnimationJoint& joint) {
    std::string primitives;
    const std::size_t material = material_of(joint);
    for (const AnimationShape& shape : joint.shapes) {
      std::vector<float> positions;
      positions.reserve(3 * shape.mesh.vertices.size());
      for (const Eigen::Vector3d& p : shape.mesh.vertices) {
        for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p[k] * metres_per_mm));
      }
      std::vector<std::uint32_t> indices;
      indices.reserve(3 * shape.mesh.triangles.size());
      for (const auto& t : shape.mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
      const std::size_t position = buffer_.add_floats(positions, 3, true, GltfTarget::array_buffer);
      const std::size_t index = buffer_.add_indices(indices);
      primitives += std::string(primitives.empty() ? "" : ",") + "{\"attributes\":{\"POSITION\":" +
                    std::to_string(position) + "},\"indices\":" + std::to_string(index) +
                    ",\"material\":" + std::to_string(material) + ",\"mode\":4}";
    }
    return "{\"name\":" + gltf_json_string(joint.segment_name) + ",\"primitives\":[" + primitives + "]}";
  }

  // The ground plane (ground_corners): one quad, its material double-sided.
  std::string ground_mesh() {
    std::vector<float> positions;
    for (const Eigen::Vector3d& corner : ground_corners(a_)) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(corner[k] * metres_per_mm));
    }
    const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 2, 3};
    const std::size_t position = buffer_.add_floats(positions, 3, true, GltfTarget::array_buffer);
    const std::size_t index = buffer_.add_indices(indices);
    const Eigen::Vector3d colour = scene_text::ground_colour();
    // Emissive too: a side view sees the ground at a grazing angle to the light.
    materials_.push_back("{\"name\":\"ground\",\"doubleSided\":true,\"emissiveFactor\":[" +
                         format_rounded(0.6 * colour.x(), 3) + "," + format_rounded(0.6 * colour.y(), 3) + "," +
                         format_rounded(0.6 * colour.z(), 3) + "],\"pbrMetallicRoughness\":{\"baseColorFactor\":[" +
                         format_rounded(colour.x(), 3) + "," + format_rounded(colour.y(), 3) + "," +
                         format_rounded(colour.z(), 3) + ",1],\"metallicFactor\":0,\"roughnessFactor\":1}}");
    return "{\"name\":\"ground\",\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) +
           "},\"indices\":" + std::to_string(index) + ",\"material\":" + std::to_string(materials_.size() - 1) +
           ",\"mode\":4}]}";
  }

  std::size_t material_of(const AnimationJoint& joint) {
    const Eigen::Vector3d colour = scene_text::shape_colour(joint, style_ == AnimationStyle::bones);
    std::string material = "{\"name\":\"" + std::string(style_ == AnimationStyle::bones ? "bone" : "segment") +
                           "\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[" + format_rounded(colour.x(), 3) + "," +
                           format_rounded(colour.y(), 3) + "," + format_rounded(colour.z(), 3) +
                           ",1],\"metallicFactor\":0,\"roughnessFactor\":0.8}}";
    for (std::size_t m = 0; m < materials_.size(); ++m) {
      if (materials_[m] == material) return m;
    }
    materials_.push_back(material);
    return materials_.size() - 1;
  }

  std::string document() {
    // Nodes and meshes: node j is joint j.
    std::vector<std::string> nodes;
    std::vector<std::string> meshes;
    for (std::size_t j = 0; j < a_.joints.size(); ++j) {
      const AnimationJoint& joint = a_.joints[j];
      std::string node = "{\"name\":" + gltf_json_string(joint.name);
      std::string children;
      for (std::size_t c = j + 1; c < a_.joints.size(); ++c) {
        if (a_.joints[c].parent != j) continue;
        if (!children.empty()) children += ',';
        children += std::to_string(c);
      }
      if (!children.empty()) node += ",\"children\":[" + children + "]";
      if (!joint.shapes.empty()) {
        meshes.push_back(mesh(joint));
        node += ",\"mesh\":" + std::to_string(meshes.size() - 1);
      }
      if (joint_moves(a_, j)) {
        const RigidTransform first = joint_local_motion(a_, j, 0);
        const Eigen::Vector4d q = quaternion_from_matrix(first.rotation);
        const Eigen::Vector3d t = first.translation * metres_per_mm;
        node += ",\"rotation\":[" + gltf_json_float(static_cast<float>(q[1])) + "," + gltf_json_float(static_cast<float>(q[2])) +
                "," + gltf_json_float(static_cast<float>(q[3])) + "," + gltf_json_float(static_cast<float>(q[0])) + "]";
        node += ",\"translation\":[" + gltf_json_float(static_cast<float>(t.x())) + "," +
                gltf_json_float(static_cast<float>(t.y())) + "," + gltf_json_float(static_cast<float>(t.z())) + "]";
      }
      nodes.push_back(node + "}");
    }

    // The animation: one time accessor, two samplers per moving joint.
    std::vector<float> times;
    for (std::size_t n = 0; n < a_.frames; ++n) times.push_back(static_cast<float>(a_.time(n)));
    const std::size_t time = buffer_.add_floats(times, 1, true, GltfTarget::none);
    std::string samplers;
    std::string channels;
    std::size_t sampler = 0;
    for (std::size_t j = 0; j < a_.joints.size(); ++j) {
      if (!joint_moves(a_, j)) continue;
      std::vector<float> rotations;
      std::vector<float> translations;
      Eigen::Vector4d previous(1, 0, 0, 0);
      for (std::size_t n = 0; n < a_.frames; ++n) {
        const RigidTransform local = joint_local_motion(a_, j, n);
        Eigen::Vector4d q = quaternion_from_matrix(local.rotation);
        if (q.dot(previous) < 0.0) q = -q;  // the same rotation, no detour through the interpolation
        previous = q;
        for (const int k : {1, 2, 3, 0}) rotations.push_back(static_cast<float>(q[k]));
        for (int k = 0; k < 3; ++k) translations.push_back(static_cast<float>(local.translation[k] * metres_per_mm));
      }
      for (const auto& [values, components, path] :
           {std::tuple{&rotations, std::size_t{4}, "rotation"}, std::tuple{&translations, std::size_t{3}, "translation"}}) {
        const std::size_t output = buffer_.add_floats(*values, components, false, GltfTarget::none);
        samplers += std::string(samplers.empty() ? "" : ",") + "{\"input\":" + std::to_string(time) +
                    ",\"output\":" + std::to_string(output) + ",\"interpolation\":\"LINEAR\"}";
        channels += std::string(channels.empty() ? "" : ",") + "{\"sampler\":" + std::to_string(sampler++) +
                    ",\"target\":{\"node\":" + std::to_string(j) + ",\"path\":\"" + path + "\"}}";
      }
    }

    // The scene's other roots: the ground (SceneOptions::ground) and the
    // camera of side_view (glTF cameras look along their node's -z, y up).
    std::string roots = "0";
    if (scene_.ground) {
      meshes.push_back(ground_mesh());
      nodes.push_back("{\"name\":\"ground\",\"mesh\":" + std::to_string(meshes.size() - 1) + "}");
      roots += "," + std::to_string(nodes.size() - 1);
    }
    const SideView view = side_view(a_);
    const Eigen::Vector3d eye = view.position * metres_per_mm;
    const Eigen::AlignedBox3d box = animation_bounds(a_);
    const double reach = (eye - box.center() * metres_per_mm).norm() + box.sizes().norm() * metres_per_mm;  // m
    nodes.push_back("{\"name\":\"right_side_view\",\"camera\":0,\"translation\":[" + gltf_json_float(static_cast<float>(eye.x())) +
                    "," + gltf_json_float(static_cast<float>(eye.y())) + "," + gltf_json_float(static_cast<float>(eye.z())) + "]}");
    roots += "," + std::to_string(nodes.size() - 1);
    const std::string camera = "{\"name\":\"right side, the whole motion\",\"type\":\"perspective\",\"perspective\":{\"yfov\":" +
                               gltf_json_float(static_cast<float>(view.field_of_view)) + ",\"znear\":0.01,\"zfar\":" +
                               gltf_json_float(static_cast<float>(std::max(10.0, 4.0 * reach))) + "}}";

    const auto list = [](const std::vector<std::string>& items) {
      std::string text = "[";
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) text += ',';
        text += items[i];
      }
      return text + "]";
    };
    std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"vakhum animate\"},";
    json += "\"scene\":0,\"scenes\":[{\"name\":" + gltf_json_string(a_.name) + ",\"nodes\":[" + roots + "]}],";
    json += "\"nodes\":" + list(nodes) + ",\"cameras\":[" + camera + "],";
    if (!meshes.empty()) json += "\"meshes\":" + list(meshes) + ",\"materials\":" + list(materials_) + ",";
    if (!channels.empty()) {
      json += "\"animations\":[{\"name\":" + gltf_json_string(a_.name) + ",\"samplers\":[" + samplers +
              "],\"channels\":[" + channels + "]}],";
    }
    json += buffer_.json_members() + "}";
    return json;
  }

  const Animation& a_;
  AnimationStyle style_;
  SceneOptions scene_;
  GlbBuffer buffer_;
  std::vector<std::string> materials_;
};

}  // namespace

std::string gltf_binary(const Animation& animation, AnimationStyle style, const SceneOptions& scene) {
  return Builder(animation, style, scene).glb();
}

void write_gltf_binary(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
                       const SceneOptions& scene) {
  check_animation_meshes(animation, path);
  write_file_atomically(path, gltf_binary(animation, style, scene));
}

}  // namespace vakhum
