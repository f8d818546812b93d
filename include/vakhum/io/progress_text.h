#pragma once
// The progress of long work as text on a stream (the command line's stderr):
// on a terminal a bar redrawn in place, in a log whole lines, few of them,
// so that a log never reads "26%mesh distance: 27%...".

#include <chrono>
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

namespace vakhum {

struct ProgressTextOptions {
  /// A terminal: one line "label: [#####     ]  42%" redrawn with '\r', ended
  /// by a newline at 100%. Otherwise (a file, a pipe): whole lines
  /// "label: 42%", at least `line_step_percent` apart, and the last at 100%.
  bool terminal = false;
  /// Nothing is written until the work has run this long: short work prints nothing.
  std::chrono::milliseconds quiet_start{1000};
  /// The least progress between two lines when not on a terminal.
  int line_step_percent = 10;
};

/// A callback (done, total) for the library's long functions, writing to
/// `out` (kept by reference: it must outlive the callback). Calls must not
/// overlap (the library's functions report from one thread at a time).
/// done >= total is the end (100%); total 0 counts as done.
std::function<void(std::size_t done, std::size_t total)> progress_text(std::ostream& out, std::string label,
                                                                        const ProgressTextOptions& options = {});

}  // namespace vakhum
