#include "vakhum/skeleton/bone_outputs.h"

#include <set>
#include <string>

#include "vakhum/io/parse_error.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {

std::vector<std::filesystem::path> add_bone_outputs(OutputSet& outputs, const std::filesystem::path& folder,
                                                    const std::vector<std::filesystem::path>& inputs,
                                                    bool any_extension) {
  std::set<std::string> names;
  for (const auto& input : inputs) {
    if (!names.insert(input.filename().string()).second) {
      throw InputError(input.string() + ": a second file named " + input.filename().string() +
                       "; each output is named after its input");
    }
  }
  std::vector<std::filesystem::path> staged;
  for (const auto& input : inputs) {
    OutputRules rules{.create_parents = true};
    if (!any_extension) rules.extensions = surface_extensions;
    staged.push_back(outputs.add(folder / input.filename(), rules));
  }
  return staged;
}

}  // namespace vakhum
