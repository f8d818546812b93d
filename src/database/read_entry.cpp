#include "vakhum/database/read_entry.h"

#include "vakhum/database/subject_inputs.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"

namespace vakhum {

std::string read_entry(const std::filesystem::path& root, const CatalogEntry& entry) {
  std::string bytes = read_file(entry_input(root, entry));
  if (!entry.sha256.empty() && sha256_hex(bytes) != entry.sha256) {
    throw InputError(entry.path + ": changed since the index (sha256 differs): run `vakhum db index " + root.string() +
                     "`");
  }
  return bytes;
}

}  // namespace vakhum
