#pragma once
// A read-only view of a whole input file, memory-mapped (no copy, no
// zero-filled buffer to fault in), for the large text inputs (PGD trials).
// Files that cannot be mapped (pipes, /dev/stdin) and archive members
// (input_file.h) are read into memory.

#include <filesystem>
#include <string>
#include <string_view>

namespace vakhum {

class MappedFile {
 public:
  /// Throws std::runtime_error naming the file if it cannot be opened or read.
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view text() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
  std::string fallback_;  // the bytes, when the file could not be mapped
};

/// Asks the kernel to back a large buffer (e.g. the rows of a 100,000-frame
/// DOF block) with transparent huge pages, which makes filling it several
/// times cheaper in page faults. Only a hint: does nothing where unsupported.
void advise_huge_pages(const void* data, std::size_t bytes);

}  // namespace vakhum
