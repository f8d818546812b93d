#pragma once
// The allocator of Volume::voxels. Two things make loading a CT dataset
// cheaper than std::allocator would:
//  - elements are default-initialised, so resize() does not zero hundreds of
//    MiB that the decoders overwrite at once (and the first touch of each
//    page happens in the decoding threads, in parallel);
//  - blocks of 4 MiB and more are 2 MiB-aligned and advised for transparent
//    huge pages (madvise), 512 times fewer page faults: a 1000 mm dataset is
//    ~130,000 4 KiB pages.

#include <cstddef>
#include <new>
#include <utility>

namespace vakhum {

/// Storage for `bytes` bytes (huge-page advised when large); std::bad_alloc on failure.
void* allocate_voxel_storage(std::size_t bytes);
/// Frees what allocate_voxel_storage returned.
void free_voxel_storage(void* storage) noexcept;

template <typename T>
struct VoxelAllocator {
  using value_type = T;
  VoxelAllocator() = default;
  template <typename U>
  VoxelAllocator(const VoxelAllocator<U>&) noexcept {}

  T* allocate(std::size_t count) {
    if (count > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_voxel_storage(count * sizeof(T)));
  }
  void deallocate(T* storage, std::size_t) noexcept { free_voxel_storage(storage); }

  /// Default-initialisation: a new voxel is left as it is until it is written.
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  friend bool operator==(const VoxelAllocator&, const VoxelAllocator&) { return true; }
};

}  // namespace vakhum
