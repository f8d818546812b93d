#include "vakhum/io/ascii_case.h"

namespace vakhum {

std::string ascii_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string lower_extension(const std::filesystem::path& path) { return ascii_lower(path.extension().string()); }

}  // namespace vakhum
