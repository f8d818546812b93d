// The synthetic subject's folder: the rule of synthetic/subject_folder.h.
#include "vakhum/synthetic/subject_folder.h"

#include <cstdlib>
#include <string>

#include "vakhum/io/atomic_output.h"

namespace vakhum::synthetic {

namespace fs = std::filesystem;

bool holds_synthetic_subject(const fs::path& root) { return fs::exists(root / "DOC/truth.json"); }

fs::path subject_cache_folder(const SubjectOptions& options) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const fs::path base = xdg != nullptr && *xdg != '\0'     ? fs::path(xdg)
                        : home != nullptr && *home != '\0' ? fs::path(home) / ".cache"
                                                           : fs::temp_directory_path();
  std::string key = std::string(subject_name) + (options.ct.full_size ? "-512" : "-256") + "-noise" +
                    std::to_string(options.marker_noise_mm) + "-seed" + std::to_string(options.seed) + "-fe";
  for (int level : options.fe_levels) key += std::to_string(level);
  for (const std::string& bone : options.fe_bones) key += "-" + bone;
  key += "-layout2";  // the tree's layout: a cache made before a change of it is not reused
  return base / "vakhum" / key;
}

SubjectSummary write_subject_folder(const fs::path& root, const SubjectOptions& options, bool create_parents) {
  OutputSet outputs;
  const fs::path staged =
      outputs.add(root, {.create_parents = create_parents, .folder = true, .folder_marker = "DOC"});
  SubjectSummary summary = write_synthetic_subject(staged, options);
  outputs.commit();
  return summary;
}

fs::path synthetic_subject_folder(const fs::path& folder, const SubjectOptions& options,
                                  const SubjectWritten& written) {
  const fs::path root = folder.empty() ? subject_cache_folder(options) : folder;
  if (holds_synthetic_subject(root)) return root;
  const SubjectSummary summary = write_subject_folder(root, options, true);
  if (written) written(root, summary);
  return root;
}

}  // namespace vakhum::synthetic
