// Outer faces by face matching: every face of every element keyed by its
// sorted node indices; a key that occurs once is on the boundary.
#include "vakhum/fe/fe_boundary_faces.h"

#include <algorithm>
#include <array>

namespace vakhum {
namespace {

constexpr int tetra4_faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

struct Key {
  std::array<std::uint32_t, 4> sorted;  // a triangle's 4th entry is missing_node
  std::size_t element;
  int local;
  bool operator<(const Key& other) const {
    if (sorted != other.sorted) return sorted < other.sorted;
    return element != other.element ? element < other.element : local < other.local;
  }
};

}  // namespace

std::vector<FeFace> fe_boundary_faces(const FeMesh& mesh) {
  std::vector<Key> keys;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const FeElement& element = mesh.elements[e];
    if (element.type == ElementType::hexa8) {
      for (int f = 0; f < 6; ++f) {
        Key key{{}, e, f};
        for (int c = 0; c < 4; ++c) key.sorted[c] = element.nodes[hexa8_faces[f][c]];
        std::sort(key.sorted.begin(), key.sorted.end());
        keys.push_back(key);
      }
    } else if (element.type == ElementType::tetra4) {
      for (int f = 0; f < 4; ++f) {
        Key key{{0, 0, 0, FeElement::missing_node}, e, f};
        for (int c = 0; c < 3; ++c) key.sorted[c] = element.nodes[tetra4_faces[f][c]];
        std::sort(key.sorted.begin(), key.sorted.begin() + 3);
        keys.push_back(key);
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<FeFace> faces;
  for (std::size_t a = 0; a < keys.size();) {
    std::size_t b = a + 1;
    while (b < keys.size() && keys[b].sorted == keys[a].sorted) ++b;
    if (b == a + 1) {
      const FeElement& element = mesh.elements[keys[a].element];
      FeFace face{keys[a].element, keys[a].local, {}};
      if (element.type == ElementType::hexa8) {
        for (int c = 0; c < 4; ++c) face.nodes.push_back(element.nodes[hexa8_faces[keys[a].local][c]]);
      } else {
        for (int c = 0; c < 3; ++c) face.nodes.push_back(element.nodes[tetra4_faces[keys[a].local][c]]);
      }
      faces.push_back(std::move(face));
    }
    a = b;
  }
  // Element order, as documented (the sort above was by key).
  std::sort(faces.begin(), faces.end(), [](const FeFace& p, const FeFace& q) {
    return p.element != q.element ? p.element < q.element : p.local < q.local;
  });
  return faces;
}

}  // namespace vakhum
