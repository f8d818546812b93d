#pragma once
// ASCII case folding for the formats' keywords, names and file extensions:
// A-Z become a-z, every other byte passes unchanged (no locale).

#include <filesystem>
#include <string>
#include <string_view>

namespace vakhum {

/// `text` with A-Z turned to a-z.
std::string ascii_lower(std::string_view text);

/// The extension of `path`, dot included, in lower case: "FEMUR.STL" -> ".stl".
std::string lower_extension(const std::filesystem::path& path);

}  // namespace vakhum
