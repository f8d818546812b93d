#pragma once
// ../shared/reference, the third-party files of the conformance tests
// (VAKHUM_REFERENCE_DIR, tests/CMakeLists.txt; its SOURCES.md names each).

#include <filesystem>

namespace vakhum::test {

inline const std::filesystem::path reference_dir = VAKHUM_REFERENCE_DIR;

}  // namespace vakhum::test
