#pragma once
// What the libFuzzer harnesses of tests/fuzz/ share (scripts/fuzz.sh runs them).
//
// A harness hands its input to one public reader, as the CLI does, and
// accepts the reader's documented errors only: ParseError (malformed input)
// and InputError (input that parses but cannot be used). Anything else, an
// uncaught exception, a sanitizer report, an abort, a timeout or an
// allocation beyond -rss_limit_mb, is a crash that libFuzzer records.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "vakhum/imaging/volume.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum::fuzz {

/// A crash with a message: what the reader got wrong.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

/// This process's scratch folder, $TMPDIR/vakhum-fuzz-PID, removed at a
/// normal exit (a crash leaves it: scripts/fuzz.sh points TMPDIR into the
/// build folder). Per process, so that parallel runs (-jobs, CTest -j) never
/// share a file.
inline const std::filesystem::path& scratch_folder() {
  struct Folder {
    std::filesystem::path path;
    Folder() {
      path = std::filesystem::temp_directory_path() / ("vakhum-fuzz-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

/// Writes `bytes` to scratch_folder()/name, replacing what was there, and
/// returns its path: for the readers that take a path.
inline std::filesystem::path write_input(std::string_view bytes, const std::string& name) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) fail("cannot write the input to " + path.string());
  return path;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read`, accepting the library's two documented error types.
template <typename Read>
void accept_input_errors(Read&& read) {
  try {
    read();
  } catch (const ParseError&) {
  } catch (const InputError&) {
  }
}

/// A mesh a reader returned must be usable as it is, by check_tri_mesh's
/// rule (every writer applies it): corners that index the vertices, finite
/// coordinates, patch labels empty or one valid index per triangle.
inline void expect_consistent(const TriMesh& mesh, const std::string& reader) {
  try {
    check_tri_mesh(mesh, reader);
  } catch (const std::exception& error) {
    fail(std::string("the mesh read is inconsistent: ") + error.what());
  }
}

/// A volume a reader returned must pass check_volume: sizes, voxel count,
/// spacings, direction and slice offsets consistent.
inline void expect_consistent(const Volume& volume, const std::string& reader) {
  try {
    check_volume(volume, reader);
  } catch (const std::exception& error) {
    fail(std::string("the volume read is inconsistent: ") + error.what());
  }
}

}  // namespace vakhum::fuzz
