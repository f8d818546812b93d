#pragma once
// Welding by exact position: the STL readers give every distinct corner
// position one vertex index. Positions are equal when their coordinates'
// bit patterns are (float32 for binary STL, double for ASCII STL), with
// -0 taken as +0. An open-addressing hash table (linear probing, load
// <= 1/2). For float32 keys a slot holds the whole key next to the index
// (16 bytes), so a look-up touches one cache line and never the vertex
// array; for double keys a slot holds a 32-bit tag of the hash and the
// index (8 bytes, not 32), and a tag match is confirmed on the vertex.

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "vakhum/io/mapped_file.h"  // advise_huge_pages

namespace vakhum {

template <class Scalar>
class VertexWelder {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>);

 public:
  /// Appends new positions to `vertices`; sized for `expected_vertices`
  /// distinct positions, and grows past that as needed.
  VertexWelder(std::vector<Eigen::Vector3d>& vertices, std::size_t expected_vertices) : vertices_(vertices) {
    std::size_t capacity = 16;
    while (capacity < 2 * expected_vertices) capacity *= 2;
    slots_.reserve(capacity);
    advise_huge_pages(slots_.data(), capacity * sizeof(Slot));
    slots_.assign(capacity, Slot{});
    vertices_.reserve(expected_vertices);
    advise_huge_pages(vertices_.data(), expected_vertices * sizeof(Eigen::Vector3d));
  }

  /// The index of the vertex at each of `count` points (x y z each), a new
  /// one for a position not seen before, to `indices`, in order.
  /// The table slots are prefetched a few points ahead, so that the cache
  /// misses of a table larger than the cache overlap instead of queueing;
  /// with tags (double keys), the vertex a slot names is prefetched too,
  /// half as far ahead, once its slot has arrived.
  void add_all(const Scalar* points, std::size_t count, std::uint32_t* indices) {
    keys_.resize(count);
    hashes_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      keys_[i] = key_of(points + 3 * i);
      hashes_[i] = hash(keys_[i]);
    }
    constexpr std::size_t ahead = 16;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = 0; i < count; ++i) {
      if (i + ahead < count) __builtin_prefetch(&slots_[hashes_[i + ahead] & mask]);
      if constexpr (!full_key) {
        if (i + ahead / 2 < count) {
          const Slot& slot = slots_[hashes_[i + ahead / 2] & mask];
          if (slot.index < vertices_.size()) __builtin_prefetch(&vertices_[slot.index]);
        }
      }
      indices[i] = insert(keys_[i], hashes_[i], points + 3 * i);
    }
  }

 private:
  using Bits = std::conditional_t<sizeof(Scalar) == 4, std::uint32_t, std::uint64_t>;
  struct Key {
    Bits x, y, z;
    bool operator==(const Key&) const = default;
  };
  static constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
  static constexpr bool full_key = sizeof(Scalar) == 4;
  struct FullSlot {
    Key key{};
    std::uint32_t index = empty;
  };
  struct TagSlot {
    std::uint32_t tag = 0;
    std::uint32_t index = empty;
  };
  using Slot = std::conditional_t<full_key, FullSlot, TagSlot>;

  static std::uint32_t tag_of(std::size_t key_hash) { return static_cast<std::uint32_t>(key_hash >> 16); }

  Key key_of_vertex(std::uint32_t index) const {
    const Eigen::Vector3d& v = vertices_[index];
    const Scalar p[3] = {static_cast<Scalar>(v.x()), static_cast<Scalar>(v.y()), static_cast<Scalar>(v.z())};
    return key_of(p);
  }

  std::uint32_t insert(const Key& key, std::size_t key_hash, const Scalar p[3]) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = key_hash & mask;; i = (i + 1) & mask) {
      Slot& slot = slots_[i];
      if (slot.index == empty) {
        const std::uint32_t index = append(p);
        if constexpr (full_key) {
          slot = Slot{key, index};
        } else {
          slot = Slot{tag_of(key_hash), index};
        }
        if (2 * vertices_.size() > slots_.size()) grow();
        return index;
      }
      if constexpr (full_key) {
        if (slot.key == key) return slot.index;
      } else {
        if (slot.tag == tag_of(key_hash) && key_of_vertex(slot.index) == key) return slot.index;
      }
    }
  }

  static Key key_of(const Scalar p[3]) { return Key{canonical_bits(p[0]), canonical_bits(p[1]), canonical_bits(p[2])}; }

  static Bits canonical_bits(Scalar value) {
    const Bits bits = std::bit_cast<Bits>(value);
    return bits == std::bit_cast<Bits>(Scalar(-0.0)) ? Bits{0} : bits;
  }

  // Multiply-xorshift mix of the three words; the high bits are the best mixed.
  static std::size_t hash(const Key& key) {
    std::uint64_t h = std::uint64_t{key.x} * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29)) + std::uint64_t{key.y} * 0xC2B2AE3D27D4EB4Full;
    h = (h ^ (h >> 31)) + std::uint64_t{key.z} * 0x165667B19E3779F9ull;
    h ^= h >> 32;
    return static_cast<std::size_t>(h * 0xD6E8FEB86659FD93ull >> 16);
  }

  std::uint32_t append(const Scalar p[3]) {
    if (vertices_.size() == empty) throw std::length_error("more than 4294967294 distinct vertices");
    // Grow by a quarter, not double: the vertex array is most of the memory.
    if (vertices_.size() == vertices_.capacity()) vertices_.reserve(vertices_.size() + vertices_.size() / 4 + 1024);
    vertices_.emplace_back(double(p[0]), double(p[1]), double(p[2]));
    return static_cast<std::uint32_t>(vertices_.size() - 1);
  }

  void grow() {
    std::vector<Slot> old(2 * slots_.size());
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (const Slot& slot : old) {
      if (slot.index == empty) continue;
      std::size_t i;
      if constexpr (full_key) {
        i = hash(slot.key) & mask;
      } else {
        i = hash(key_of_vertex(slot.index)) & mask;
      }
      while (slots_[i].index != empty) i = (i + 1) & mask;
      slots_[i] = slot;
    }
  }

  std::vector<Eigen::Vector3d>& vertices_;
  std::vector<Slot> slots_;
  std::vector<Key> keys_;             // add_all's batch
  std::vector<std::size_t> hashes_;  // add_all's batch
};

}  // namespace vakhum
