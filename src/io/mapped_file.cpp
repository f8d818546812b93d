#include "vakhum/io/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>

#include "vakhum/io/input_file.h"

namespace vakhum {

MappedFile::MappedFile(const std::filesystem::path& path) {
  if (archive_location(path)) {  // an archive member: its inflated bytes
    fallback_ = read_file(path);
    data_ = fallback_.data();
    size_ = fallback_.size();
    return;
  }
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) {
    throw cannot_open_error(path);
  }
  struct stat status {};
  if (::fstat(descriptor, &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0) {
    void* address = ::mmap(nullptr, static_cast<std::size_t>(status.st_size), PROT_READ,
                           MAP_PRIVATE | MAP_POPULATE, descriptor, 0);
    if (address != MAP_FAILED) {
      data_ = static_cast<const char*>(address);
      size_ = static_cast<std::size_t>(status.st_size);
      mapped_ = true;
    }
  }
  ::close(descriptor);
  if (!mapped_) {
    fallback_ = read_file(path);
    data_ = fallback_.data();
    size_ = fallback_.size();
  }
}

MappedFile::~MappedFile() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
}

void advise_huge_pages(const void* data, std::size_t bytes) {
  constexpr std::uintptr_t huge_page = 2u << 20;
  if (bytes < 2 * huge_page) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + huge_page - 1) & ~(huge_page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge_page - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace vakhum
