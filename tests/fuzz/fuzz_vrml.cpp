// libFuzzer harness: read_vrml, VRML97 (surface/vrml.h), plain and gzip.
// Each input is read twice: as it is (gzip content when it starts with the
// gzip magic), and gzip-compressed as a .wrl.gz. The meshes must pass
// check_tri_mesh, and when both reads succeed they must agree.
#include "vakhum/surface/vrml.h"

#include <optional>

#include "fuzz_support.h"
#include "vakhum/io/gzip.h"

namespace {

std::optional<vakhum::TriMesh> read(const std::filesystem::path& path) {
  std::optional<vakhum::TriMesh> mesh;
  vakhum::fuzz::accept_input_errors([&] {
    mesh = vakhum::read_vrml(path);
    vakhum::fuzz::expect_consistent(*mesh, "read_vrml " + path.filename().string());
  });
  return mesh;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = vakhum::fuzz;
  const std::string_view bytes = fuzz::as_text(data, size);
  const std::optional<vakhum::TriMesh> plain = read(fuzz::write_input(bytes, "input.wrl"));
  if (vakhum::is_gzip(bytes)) return 0;  // already the gzip path
  const std::optional<vakhum::TriMesh> gzip =
      read(fuzz::write_input(vakhum::gzip_compress(bytes, 1), "input.wrl.gz"));
  if (plain && gzip &&
      (plain->vertices != gzip->vertices || plain->triangles != gzip->triangles ||
       plain->triangle_patch != gzip->triangle_patch)) {
    fuzz::fail("read_vrml: the gzip-compressed file gives another mesh than the plain one");
  }
  return 0;
}
