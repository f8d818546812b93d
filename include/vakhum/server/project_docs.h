#pragma once
// The project's documentation (docs/*.md), compiled into the library at
// build time, so that `vakhum serve` shows it at /docs/{name} wherever the
// binary is installed, with no file to find at run time.

#include <optional>
#include <string_view>
#include <vector>

namespace vakhum::server {

struct ProjectDoc {
  std::string_view name;      ///< the file name without ".md": "pgd-format"
  std::string_view markdown;  ///< its text
};

/// Every docs/*.md of the source tree when the library was built, by name.
const std::vector<ProjectDoc>& project_docs();

/// The document called `name` ("pgd-format", also "pgd-format.md"), if any.
std::optional<ProjectDoc> project_doc(std::string_view name);

}  // namespace vakhum::server
