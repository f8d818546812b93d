// glTF 2.0 binary (Khronos Group, "glTF 2.0 Specification", 2021: §3.5
// accessors, §3.7 nodes and hierarchy, §3.11 animations, §4.4 GLB).
#include "vakhum/skeleton/gltf.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

#include "scene_text.h"
#include "vakhum/geometry/quaternion.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"

namespace vakhum {
namespace {

constexpr int float_type = 5126;         // FLOAT
constexpr int unsigned_int_type = 5125;  // UNSIGNED_INT
constexpr int array_buffer = 34962;
constexpr int element_array_buffer = 34963;

// A JSON string literal.
std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + '"';
}

// A float's exact value as JSON (shortest text that reads back as it).
std::string json_float(float value) { return format_shortest(static_cast<double>(value)); }

class Builder {
 public:
  Builder(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : a_(animation), style_(style), scene_(scene) {}

  std::string glb() {
    const std::string json = document();
    std::string chunk_json = json;
    while (chunk_json.size() % 4 != 0) chunk_json += ' ';
    while (bin_.size() % 4 != 0) bin_ += '\0';
    std::string out;
    const auto u32 = [&out](std::size_t value) {
      const auto v = static_cast<std::uint32_t>(value);
      for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xff);  // little-endian
    };
    out += "glTF";
    u32(2);
    u32(12 + 8 + chunk_json.size() + 8 + bin_.size());
    u32(chunk_json.size());
    out += "JSON";
    out += chunk_json;
    u32(bin_.size());
    out += "BIN";
    out += '\0';
    out += bin_;
    return out;
  }

 private:
  // Appends raw floats or uint32s as a buffer view; returns its index.
  template <class T>
  std::size_t add_view(const std::vector<T>& values, int target) {
    const std::size_t offset = bin_.size();
    bin_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    std::string view = "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                       ",\"byteLength\":" + std::to_string(values.size() * sizeof(T));
    if (target != 0) view += ",\"target\":" + std::to_string(target);
    views_.push_back(view + "}");
    return views_.size() - 1;
  }

  // An accessor over a whole view; min/max when `bounds` (per component).
  std::size_t add_accessor(std::size_t view, int component_type, std::size_t count, const char* type,
                           const std::vector<float>* values = nullptr, std::size_t components = 1) {
    std::string accessor = "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" +
                           std::to_string(component_type) + ",\"count\":" + std::to_string(count) + ",\"type\":\"" +
                           type + "\"";
    if (values != nullptr) {
      std::vector<float> low(components, std::numeric_limits<float>::max());
      std::vector<float> high(components, std::numeric_limits<float>::lowest());
      for (std::size_t i = 0; i < values->size(); ++i) {
        low[i % components] = std::min(low[i % components], (*values)[i]);
        high[i % components] = std::max(high[i % components], (*values)[i]);
      }
      const auto list = [](const std::vector<float>& v) {
        std::string text = "[";
        for (std::size_t k = 0; k < v.size(); ++k) {
          if (k > 0) text += ',';
          text += json_float(v[k]);
        }
        return text + "]";
      };
      accessor += ",\"min\":" + list(low) + ",\"max\":" + list(high);
    }
    accessors_.push_back(accessor + "}");
    return accessors_.size() - 1;
  }

  std::size_t add_floats(const std::vector<float>& values, const char* type, std::size_t components, bool bounds,
                         int target) {
    const std::size_t view = add_view(values, target);
    return add_accessor(view, float_type, values.size() / components, type, bounds ? &values : nullptr, components);
  }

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
      const std::size_t position = add_floats(positions, "VEC3", 3, true, array_buffer);
      const std::size_t index = add_accessor(add_view(indices, element_array_buffer), unsigned_int_type,
                                             indices.size(), "SCALAR");
      primitives += std::string(primitives.empty() ? "" : ",") + "{\"attributes\":{\"POSITION\":" +
                    std::to_string(position) + "},\"indices\":" + std::to_string(index) +
                    ",\"material\":" + std::to_string(material) + ",\"mode\":4}";
    }
    return "{\"name\":" + json_string(joint.segment_name) + ",\"primitives\":[" + primitives + "]}";
  }

  // The ground plane (ground_corners): one quad, its material double-sided.
  std::string ground_mesh() {
    std::vector<float> positions;
    for (const Eigen::Vector3d& corner : ground_corners(a_)) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(corner[k] * metres_per_mm));
    }
    const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 2, 3};
    const std::size_t position = add_floats(positions, "VEC3", 3, true, array_buffer);
    const std::size_t index = add_accessor(add_view(indices, element_array_buffer), unsigned_int_type, indices.size(), "SCALAR");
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
      std::string node = "{\"name\":" + json_string(joint.name);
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
        node += ",\"rotation\":[" + json_float(static_cast<float>(q[1])) + "," + json_float(static_cast<float>(q[2])) +
                "," + json_float(static_cast<float>(q[3])) + "," + json_float(static_cast<float>(q[0])) + "]";
        node += ",\"translation\":[" + json_float(static_cast<float>(t.x())) + "," +
                json_float(static_cast<float>(t.y())) + "," + json_float(static_cast<float>(t.z())) + "]";
      }
      nodes.push_back(node + "}");
    }

    // The animation: one time accessor, two samplers per moving joint.
    std::vector<float> times;
    for (std::size_t n = 0; n < a_.frames; ++n) times.push_back(static_cast<float>(a_.time(n)));
    const std::size_t time = add_floats(times, "SCALAR", 1, true, 0);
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
      for (const auto& [values, type, path] :
           {std::tuple{&rotations, "VEC4", "rotation"}, std::tuple{&translations, "VEC3", "translation"}}) {
        const std::size_t output = add_floats(*values, type, std::string_view(type) == "VEC4" ? 4 : 3, false, 0);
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
    nodes.push_back("{\"name\":\"right_side_view\",\"camera\":0,\"translation\":[" + json_float(static_cast<float>(eye.x())) +
                    "," + json_float(static_cast<float>(eye.y())) + "," + json_float(static_cast<float>(eye.z())) + "]}");
    roots += "," + std::to_string(nodes.size() - 1);
    const std::string camera = "{\"name\":\"right side, the whole motion\",\"type\":\"perspective\",\"perspective\":{\"yfov\":" +
                               json_float(static_cast<float>(view.field_of_view)) + ",\"znear\":0.01,\"zfar\":" +
                               json_float(static_cast<float>(std::max(10.0, 4.0 * reach))) + "}}";

    const auto list = [](const std::vector<std::string>& items) {
      std::string text = "[";
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) text += ',';
        text += items[i];
      }
      return text + "]";
    };
    std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"vakhum animate\"},";
    json += "\"scene\":0,\"scenes\":[{\"name\":" + json_string(a_.name) + ",\"nodes\":[" + roots + "]}],";
    json += "\"nodes\":" + list(nodes) + ",\"cameras\":[" + camera + "],";
    if (!meshes.empty()) json += "\"meshes\":" + list(meshes) + ",\"materials\":" + list(materials_) + ",";
    if (!channels.empty()) {
      json += "\"animations\":[{\"name\":" + json_string(a_.name) + ",\"samplers\":[" + samplers +
              "],\"channels\":[" + channels + "]}],";
    }
    json += "\"accessors\":" + list(accessors_) + ",\"bufferViews\":" + list(views_) + ",";
    json += "\"buffers\":[{\"byteLength\":" + std::to_string((bin_.size() + 3) / 4 * 4) + "}]}";
    return json;
  }

  const Animation& a_;
  AnimationStyle style_;
  SceneOptions scene_;
  std::string bin_;
  std::vector<std::string> views_;
  std::vector<std::string> accessors_;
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
