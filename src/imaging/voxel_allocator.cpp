#include "vakhum/imaging/voxel_allocator.h"

#include <sys/mman.h>

#include <cstdlib>

namespace vakhum {

void* allocate_voxel_storage(std::size_t bytes) {
  constexpr std::size_t huge_page = std::size_t{2} << 20;
  void* storage = nullptr;
  if (bytes >= 2 * huge_page) {
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    storage = std::aligned_alloc(huge_page, rounded);
    if (storage != nullptr) madvise(storage, rounded, MADV_HUGEPAGE);  // advice only: ignore failure
  } else {
    storage = std::malloc(bytes == 0 ? 1 : bytes);
  }
  if (storage == nullptr) throw std::bad_alloc();
  return storage;
}

void free_voxel_storage(void* storage) noexcept { std::free(storage); }

}  // namespace vakhum
