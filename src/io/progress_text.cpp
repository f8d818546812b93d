// Progress text for a terminal (a bar redrawn in place) or a log (lines).
#include "vakhum/io/progress_text.h"

#include <algorithm>

namespace vakhum {

std::function<void(std::size_t, std::size_t)> progress_text(std::ostream& out, std::string label,
                                                            const ProgressTextOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  return [&out, label = std::move(label), options, start, last = -1, ended = false](std::size_t done,
                                                                                   std::size_t total) mutable {
    if (ended) return;
    if (last < 0 && std::chrono::steady_clock::now() - start < options.quiet_start) return;
    const bool end = done >= total;
    const int percent = end ? 100 : static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total));
    if (percent == last && !end) return;
    if (options.terminal) {
      constexpr int width = 20;
      const int filled = percent * width / 100;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.append(static_cast<std::size_t>(width - filled), ' ');
      std::string number = std::to_string(percent);
      number.insert(0, 3 - std::min<std::size_t>(3, number.size()), ' ');
      out << '\r' << label << ": [" << bar << "] " << number << '%' << (end ? "\n" : "") << std::flush;
    } else {
      if (last >= 0 && percent < last + options.line_step_percent && !end) return;
      out << label << ": " << percent << "%\n" << std::flush;
    }
    last = percent;
    ended = end;
  };
}

}  // namespace vakhum
