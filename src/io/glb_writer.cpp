// glTF 2.0 binary (Khronos Group, "glTF 2.0 Specification", 2021: §3.6
// buffers, buffer views and accessors; §4.4 GLB file format).
#include "vakhum/io/glb_writer.h"

#include <algorithm>
#include <limits>

namespace vakhum {
namespace {

constexpr int float_type = 5126;         // FLOAT (§3.6.2.2)
constexpr int unsigned_int_type = 5125;  // UNSIGNED_INT

const char* accessor_type(std::size_t components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    default: return "VEC4";
  }
}

}  // namespace

std::size_t GlbBuffer::add_view(const void* data, std::size_t bytes, GltfTarget target) {
  const std::size_t offset = bin_.size();
  bin_.append(static_cast<const char*>(data), bytes);
  nlohmann::ordered_json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
  if (target != GltfTarget::none) view["target"] = static_cast<int>(target);
  views_.push_back(std::move(view));
  return views_.size() - 1;
}

std::size_t GlbBuffer::add_accessor(std::size_t view, int component_type, std::size_t count, std::size_t components,
                                    const std::vector<float>* bounds) {
  nlohmann::ordered_json accessor = {
      {"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", accessor_type(components)}};
  if (bounds != nullptr) {
    std::vector<float> low(components, std::numeric_limits<float>::max());
    std::vector<float> high(components, std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < bounds->size(); ++i) {
      low[i % components] = std::min(low[i % components], (*bounds)[i]);
      high[i % components] = std::max(high[i % components], (*bounds)[i]);
    }
    accessor["min"] = low;  // each float as the double of its value
    accessor["max"] = high;
  }
  accessors_.push_back(std::move(accessor));
  return accessors_.size() - 1;
}

std::size_t GlbBuffer::add_floats(const std::vector<float>& values, std::size_t components, bool bounds,
                                  GltfTarget target) {
  const std::size_t view = add_view(values.data(), values.size() * sizeof(float), target);
  return add_accessor(view, float_type, values.size() / components, components, bounds ? &values : nullptr);
}

std::size_t GlbBuffer::add_indices(const std::vector<std::uint32_t>& indices) {
  const std::size_t view =
      add_view(indices.data(), indices.size() * sizeof(std::uint32_t), GltfTarget::element_array_buffer);
  return add_accessor(view, unsigned_int_type, indices.size(), 1, nullptr);
}

void GlbBuffer::add_members(nlohmann::ordered_json& document) const {
  document["accessors"] = accessors_;
  document["bufferViews"] = views_;
  document["buffers"] = nlohmann::ordered_json::array({{{"byteLength", (bin_.size() + 3) / 4 * 4}}});
}

std::string GlbBuffer::glb(const nlohmann::ordered_json& document) const {
  // A name that is not UTF-8 (a Latin-1 file name) gets U+FFFD, not an exception.
  std::string chunk_json = document.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  while (chunk_json.size() % 4 != 0) chunk_json += ' ';
  std::string bin = bin_;
  while (bin.size() % 4 != 0) bin += '\0';
  std::string out;
  out.reserve(28 + chunk_json.size() + bin.size());
  const auto u32 = [&out](std::size_t value) {
    const auto v = static_cast<std::uint32_t>(value);
    for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xff);  // little-endian
  };
  out += "glTF";
  u32(2);
  u32(12 + 8 + chunk_json.size() + 8 + bin.size());
  u32(chunk_json.size());
  out += "JSON";
  out += chunk_json;
  u32(bin.size());
  out += "BIN";
  out += '\0';
  out += bin;
  return out;
}

}  // namespace vakhum
