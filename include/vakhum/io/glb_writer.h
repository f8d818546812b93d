#pragma once
// The binary side of a glTF 2.0 file (Khronos Group, "glTF 2.0
// Specification", 2021): one buffer of float32 and uint32 arrays with their
// buffer views (§3.6.1) and accessors (§3.6.2), and the GLB container that
// carries the JSON document and that buffer (§4.4). Every .glb writer builds
// its document around one GlbBuffer: the animation (skeleton/gltf.h) and the
// browser previews (surface/mesh_glb.h).
//
// Layout: each array is its own buffer view, appended in order, so that every
// view starts 4-byte aligned (float32 and uint32 only); the buffer is padded
// with zeros to 4 bytes, the JSON chunk with spaces (§4.4.3). Values are
// written in the host's byte order, which glTF's little-endian requires.
//
// The JSON is built as a nlohmann::ordered_json document (members in the
// order they are set). A float is put in it as the double of the same value
// (gltf_number), which the document prints with the shortest digits that
// read back as that double: a reader gets the float exactly.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vakhum {

/// glTF 2.0 (§3.4) and H-Anim 1.1 give positions in metres; vakhum works in mm.
inline constexpr double metres_per_mm = 0.001;

/// What a buffer view is bound to (§3.6.1: bufferView.target); none for
/// animation data, which no vertex attribute reads.
enum class GltfTarget { none = 0, array_buffer = 34962, element_array_buffer = 34963 };

/// `value` rounded to float32, the precision of the accessors' data, as
/// the double the JSON document holds.
inline double gltf_number(double value) { return static_cast<double>(static_cast<float>(value)); }

class GlbBuffer {
 public:
  /// Appends `values`, `components` floats per element (1 SCALAR, 2 VEC2,
  /// 3 VEC3, 4 VEC4), as a buffer view with an accessor over all of it; the
  /// accessor carries min/max per component when `bounds` (§3.6.2.5:
  /// required of POSITION and of animation input). Returns the accessor's
  /// index.
  std::size_t add_floats(const std::vector<float>& values, std::size_t components, bool bounds, GltfTarget target);

  /// Appends triangle (or any) indices: a SCALAR UNSIGNED_INT accessor on an
  /// ELEMENT_ARRAY_BUFFER view. Returns the accessor's index.
  std::size_t add_indices(const std::vector<std::uint32_t>& indices);

  /// Sets the document's members for this buffer: "accessors", "bufferViews"
  /// and "buffers":[{"byteLength":N}].
  void add_members(nlohmann::ordered_json& document) const;

  /// The .glb: the 12-byte header (magic "glTF", version 2, length), the
  /// JSON chunk holding `document` (a whole glTF document, add_members
  /// called on it), the BIN chunk holding the buffer.
  std::string glb(const nlohmann::ordered_json& document) const;

 private:
  std::size_t add_view(const void* data, std::size_t bytes, GltfTarget target);
  std::size_t add_accessor(std::size_t view, int component_type, std::size_t count, std::size_t components,
                           const std::vector<float>* bounds);

  std::string bin_;
  nlohmann::ordered_json views_ = nlohmann::ordered_json::array();
  nlohmann::ordered_json accessors_ = nlohmann::ordered_json::array();
};

}  // namespace vakhum
