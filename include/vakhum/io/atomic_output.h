#pragma once
// Output files that never exist half-written. Data goes to a temporary file
// next to the destination; commit() flushes it and renames it over the
// destination. If commit() is never reached (an exception, an early return)
// the temporary file is removed and the destination is left untouched.
//
//   AtomicOutput out("poses.csv");
//   out.write("frame,time\n");
//   out.commit();

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace vakhum {

class AtomicOutput {
 public:
  /// Creates the temporary file; throws std::runtime_error naming the path
  /// if it cannot be created.
  explicit AtomicOutput(std::filesystem::path destination);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Appends bytes; throws std::runtime_error on a write error (disk full).
  void write(std::string_view bytes);
  /// Flushes, closes and renames onto the destination.
  void commit();

  const std::filesystem::path& destination() const { return destination_; }

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
};

/// Writes a whole file atomically.
void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes);

}  // namespace vakhum
