#include "vakhum/synthetic/subject_folder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "../test_support/scratch.h"
#include "vakhum/io/atomic_output.h"

namespace vakhum::synthetic {
namespace {

namespace fs = std::filesystem;

// Sets an environment variable for the test's duration.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// The XDG Base Directory Specification: $XDG_CACHE_HOME, else $HOME/.cache.
TEST(SubjectCacheFolder, is_under_xdg_cache_home_else_home_dot_cache_and_names_the_options) {
  SubjectOptions options;
  {
    const ScopedEnvironment xdg("XDG_CACHE_HOME", "/tmp/xdg");
    EXPECT_EQ(subject_cache_folder(options),
              fs::path("/tmp/xdg/vakhum/subject901-256-noise0.500000-seed2002-fe1234-femur_r-layout2"));
  }
  const ScopedEnvironment xdg("XDG_CACHE_HOME", "");
  const ScopedEnvironment home("HOME", "/home/u");
  options.ct.full_size = true;
  options.marker_noise_mm = 0.0;
  options.seed = 7;
  options.fe_levels = {2, 6};
  options.fe_bones = {"all"};
  EXPECT_EQ(subject_cache_folder(options),
            fs::path("/home/u/.cache/vakhum/subject901-512-noise0.000000-seed7-fe26-all-layout2"));
}

TEST(SyntheticSubjectFolder, a_folder_that_holds_a_subject_is_used_as_it_is) {
  const ScratchDirectory dir;
  fs::create_directories(dir / "DOC");
  dir.write("DOC/truth.json", "{}");
  EXPECT_TRUE(holds_synthetic_subject(dir.path()));
  bool written = false;
  EXPECT_EQ(synthetic_subject_folder(dir.path(), {}, [&](const fs::path&, const SubjectSummary&) { written = true; }),
            dir.path());
  EXPECT_FALSE(written);
  EXPECT_FALSE(holds_synthetic_subject(dir / "DOC"));
}

TEST(WriteSubjectFolder, refuses_a_folder_that_is_no_earlier_subject_before_any_work) {
  const ScratchDirectory dir;
  fs::create_directories(dir / "mine");
  dir.write("mine/notes.txt", "");
  EXPECT_THROW(write_subject_folder(dir / "mine", {}), OutputPathError);
  EXPECT_THROW(write_subject_folder(dir / "no/such/folder", {}), OutputPathError);
  EXPECT_FALSE(fs::exists(dir / "no"));
}

}  // namespace
}  // namespace vakhum::synthetic
