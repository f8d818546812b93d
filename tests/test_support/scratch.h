#pragma once
// The one scratch folder of the tests: a fresh directory under the
// system's temporary directory, removed with everything in it when the
// test ends (also when it fails).
//
//   const ScratchDirectory dir;
//   const auto path = dir.write("bad.stl", bytes);   // dir / "bad.stl"
//   run_python(dir.path(), script, ok);

#include <filesystem>
#include <random>
#include <string>
#include <string_view>

#include "vakhum/io/atomic_output.h"

namespace vakhum {

class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() / ("vakhum-test-" + std::to_string(random()) + std::to_string(random()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

  /// Writes `bytes` to the file `name` in the directory; returns its path.
  std::filesystem::path write(const std::string& name, std::string_view bytes) const {
    write_file_atomically(path_ / name, bytes);
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace vakhum
