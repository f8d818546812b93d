#pragma once
// A .glb read back as the glTF 2.0 specification lays it out (Khronos,
// 2021: §4.4 GLB, §3.6 buffers and accessors), for the tests of the glTF
// writers: the container checked, the JSON parsed with nlohmann::json, the
// accessors' data read from the BIN chunk, and the structure checked.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vakhum::test {

inline std::uint32_t u32(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k)
    value = value << 8 | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(k)]);
  return value;
}

// glTF 2.0 §3.6.2: component types and the number of components of each type.
inline std::size_t component_size(int component_type) {
  switch (component_type) {
    case 5120:
    case 5121:
      return 1;  // BYTE, UNSIGNED_BYTE
    case 5122:
    case 5123:
      return 2;  // SHORT, UNSIGNED_SHORT
    case 5125:
    case 5126:
      return 4;  // UNSIGNED_INT, FLOAT
    default:
      return 0;
  }
}

inline std::size_t components_of(const std::string& type) {
  static const std::map<std::string, std::size_t> count = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                           {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  const auto it = count.find(type);
  return it == count.end() ? 0 : it->second;
}

// A .glb split into its JSON document and binary chunk, each checked against
// the specification's layout (§4.4): a 12-byte header (magic "glTF",
// version 2, total length), a JSON chunk padded with spaces to 4 bytes, a
// BIN chunk padded with zeros to 4 bytes, nothing after it.
struct Glb {
  nlohmann::json json;
  std::string bin;

  explicit Glb(const std::string& bytes) {
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_EQ(u32(bytes, 4), 2u);
    EXPECT_EQ(u32(bytes, 8), bytes.size());
    const std::uint32_t json_length = u32(bytes, 12);
    EXPECT_EQ(u32(bytes, 16), 0x4E4F534Au);  // "JSON"
    EXPECT_EQ(json_length % 4, 0u);
    const std::string text = bytes.substr(20, json_length);
    json = nlohmann::json::parse(text);
    const std::size_t end_of_json = text.find_last_of('}') + 1;
    EXPECT_EQ(text.substr(end_of_json), std::string(json_length - end_of_json, ' ')) << "JSON padding is spaces";
    const std::size_t bin_header = 20 + json_length;
    const std::uint32_t bin_length = u32(bytes, bin_header);
    EXPECT_EQ(u32(bytes, bin_header + 4), 0x004E4942u);  // "BIN\0"
    EXPECT_EQ(bin_length % 4, 0u);
    EXPECT_EQ(bin_header + 8 + bin_length, bytes.size()) << "nothing after the BIN chunk";
    bin = bytes.substr(bin_header + 8, bin_length);
  }

  std::vector<float> floats(std::size_t accessor) const {
    const nlohmann::json& a = json["accessors"][accessor];
    const nlohmann::json& view = json["bufferViews"][a["bufferView"].get<std::size_t>()];
    EXPECT_EQ(a["componentType"], 5126);
    std::vector<float> values(a["count"].get<std::size_t>() * components_of(a["type"]));
    std::memcpy(values.data(), bin.data() + view["byteOffset"].get<std::size_t>() + a.value("byteOffset", 0u),
                values.size() * 4);
    return values;
  }

  std::vector<std::uint32_t> indices(std::size_t accessor) const {
    const nlohmann::json& a = json["accessors"][accessor];
    const nlohmann::json& view = json["bufferViews"][a["bufferView"].get<std::size_t>()];
    EXPECT_EQ(a["componentType"], 5125);
    std::vector<std::uint32_t> values(a["count"].get<std::size_t>());
    std::memcpy(values.data(), bin.data() + view["byteOffset"].get<std::size_t>() + a.value("byteOffset", 0u),
                values.size() * 4);
    return values;
  }

  std::size_t node(const std::string& name) const {
    for (std::size_t i = 0; i < json["nodes"].size(); ++i) {
      if (json["nodes"][i].value("name", "") == name) return i;
    }
    ADD_FAILURE() << "no node named " << name;
    return 0;
  }
};

// Every buffer view inside the buffer, every accessor inside its view, the
// bounds the specification requires (§5.1.1: POSITION and animation input
// accessors have min and max), index values below the vertex count.
inline void expect_valid_structure(const Glb& glb) {
  const nlohmann::json& j = glb.json;
  EXPECT_EQ(j["asset"]["version"], "2.0");
  ASSERT_EQ(j["buffers"].size(), 1u);
  const std::size_t buffer_length = j["buffers"][0]["byteLength"];
  EXPECT_LE(buffer_length, glb.bin.size());
  EXPECT_GE(buffer_length + 3, glb.bin.size()) << "the BIN chunk pads the buffer by 3 bytes at most";
  for (const nlohmann::json& view : j["bufferViews"]) {
    EXPECT_EQ(view["buffer"], 0);
    EXPECT_LE(view["byteOffset"].get<std::size_t>() + view["byteLength"].get<std::size_t>(), buffer_length);
    EXPECT_EQ(view["byteOffset"].get<std::size_t>() % 4, 0u);
  }
  for (const nlohmann::json& a : j["accessors"]) {
    const nlohmann::json& view = j["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::size_t element = component_size(a["componentType"]) * components_of(a["type"]);
    ASSERT_GT(element, 0u) << a.dump();
    EXPECT_LE(a.value("byteOffset", 0u) + a["count"].get<std::size_t>() * element,
              view["byteLength"].get<std::size_t>());
  }
  std::vector<std::size_t> inputs;
  for (const nlohmann::json& animation : j.value("animations", nlohmann::json::array())) {
    for (const nlohmann::json& sampler : animation["samplers"]) inputs.push_back(sampler["input"]);
  }
  for (const std::size_t input : inputs) {
    EXPECT_TRUE(j["accessors"][input].contains("min") && j["accessors"][input].contains("max")) << "input " << input;
  }
  for (const nlohmann::json& mesh : j.value("meshes", nlohmann::json::array())) {
    for (const nlohmann::json& primitive : mesh["primitives"]) {
      const nlohmann::json& position = j["accessors"][primitive["attributes"]["POSITION"].get<std::size_t>()];
      EXPECT_TRUE(position.contains("min") && position.contains("max"));
      EXPECT_EQ(position["type"], "VEC3");
      const nlohmann::json& indices = j["accessors"][primitive["indices"].get<std::size_t>()];
      EXPECT_EQ(indices["componentType"], 5125);
      EXPECT_EQ(indices["count"].get<std::size_t>() % 3, 0u);
      const nlohmann::json& view = j["bufferViews"][indices["bufferView"].get<std::size_t>()];
      const std::size_t vertices = position["count"];
      for (std::size_t i = 0; i < indices["count"].get<std::size_t>(); ++i) {
        std::uint32_t index = 0;
        std::memcpy(&index, glb.bin.data() + view["byteOffset"].get<std::size_t>() + 4 * i, 4);
        ASSERT_LT(index, vertices) << "index " << i;
      }
    }
  }
}

}  // namespace vakhum::test
