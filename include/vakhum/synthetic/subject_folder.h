#pragma once
// Where the synthetic subject (write_subject.h) is when a command is given
// no tree: `vakhum demo` without --subject-dir, `vakhum serve` without ROOT,
// and any folder that does not hold one yet. One rule for all of them:
//   - no folder given: the cache folder of the subject's options,
//     $XDG_CACHE_HOME/vakhum/ (else ~/.cache/vakhum/, else the system's
//     temporary folder) /subject901-<size>-noise<mm>-seed<n>-fe<levels>;
//   - a folder without DOC/truth.json (the last file the writer makes):
//     the subject is written there first, as one output (io/atomic_output.h),
//     so that an interrupted run leaves no half subject to be taken for one.
// docs/synthetic-subject.md.

#include <filesystem>
#include <functional>

#include "vakhum/synthetic/write_subject.h"

namespace vakhum::synthetic {

/// Whether `root` holds a whole synthetic subject (its DOC/truth.json).
bool holds_synthetic_subject(const std::filesystem::path& root);

/// The cache folder of the subject made with `options` (above).
std::filesystem::path subject_cache_folder(const SubjectOptions& options);

/// Writes the subject into `root` as one output: all of it, or nothing. An
/// existing `root` is replaced only if it holds DOC/ (an earlier subject);
/// `create_parents` makes the missing folders above it. OutputPathError
/// (io/atomic_output.h) before any work for a `root` that cannot be written.
SubjectSummary write_subject_folder(const std::filesystem::path& root, const SubjectOptions& options,
                                    bool create_parents = false);

/// Called when a subject was written: its folder and what it holds.
using SubjectWritten = std::function<void(const std::filesystem::path& root, const SubjectSummary& summary)>;

/// The folder of the subject a command uses: `folder`, or the cache folder
/// of `options` when `folder` is empty; written there first when it holds no
/// subject (write_subject_folder, the folders above it made), and then
/// `written` is called.
std::filesystem::path synthetic_subject_folder(const std::filesystem::path& folder, const SubjectOptions& options,
                                               const SubjectWritten& written = {});

}  // namespace vakhum::synthetic
