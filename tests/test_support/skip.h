#pragma once
// VAKHUM_SKIP_OR_FAIL(reason): skip a test whose inputs are not at hand
// (../shared, a Python peer), but fail it in CI. With the environment
// variable CI=true a skip would hide a test that never ran: there the test
// fails with the reason (ADD_FAILURE) and returns. Elsewhere it is
// GTEST_SKIP() with the reason. `reason` is a stream expression:
//   if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (python3-vtk9)");
//   VAKHUM_SKIP_OR_FAIL(path << " is absent (../shared/reference)");
// Use it in a test body or in a void helper that the body returns after.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string_view>

namespace vakhum::test {

/// True when the environment says CI=true: a skip is a failure there.
inline bool skips_fail() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string_view(ci) == "true";
}

}  // namespace vakhum::test

#define VAKHUM_SKIP_OR_FAIL(reason)                                                  \
  do {                                                                               \
    if (::vakhum::test::skips_fail()) {                                              \
      ADD_FAILURE() << "CI=true, so this skip is a failure: " << reason; /* NOLINT */ \
      return;                                                                        \
    }                                                                                \
    GTEST_SKIP() << reason; /* NOLINT */                                             \
  } while (false)
