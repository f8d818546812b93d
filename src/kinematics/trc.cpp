#include "vakhum/kinematics/trc.h"

#include <array>
#include <cmath>
#include <limits>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/mapped_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

constexpr std::array<std::string_view, 8> header_keys = {"DataRate",     "CameraRate",         "NumFrames",
                                                         "NumMarkers",   "Units",              "OrigDataRate",
                                                         "OrigDataStartFrame", "OrigNumFrames"};

// The cells of a line: split at every tab (empty cells count), each trimmed of spaces.
std::vector<std::string_view> cells_of(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t tab = line.find('\t', begin);
    cells.push_back(trim(line.substr(begin, tab == std::string_view::npos ? std::string_view::npos : tab - begin)));
    if (tab == std::string_view::npos) break;
    begin = tab + 1;
  }
  return cells;
}

std::vector<std::string_view> non_empty(const std::vector<std::string_view>& cells) {
  std::vector<std::string_view> kept;
  for (const std::string_view cell : cells) {
    if (!cell.empty()) kept.push_back(cell);
  }
  return kept;
}

bool is_nan_text(std::string_view cell) {
  return cell.size() == 3 && (cell[0] == 'N' || cell[0] == 'n') && (cell[1] == 'a' || cell[1] == 'A') &&
         (cell[2] == 'N' || cell[2] == 'n');
}

class TrcParser {
 public:
  TrcParser(std::string_view text, const std::string& name) : lines_(text), name_(name) {}

  MarkerTrajectories parse() {
    MarkerTrajectories result;
    std::string_view line;
    if (!next(line) || split_first_word(line) != "PathFileType") {
      fail(1, "not a TRC file: expected a first line starting with 'PathFileType', found '" +
                  std::string(line.substr(0, 40)) + "'");
    }

    const std::vector<std::string_view> keys = non_empty(cells_of(expect_line("the line of header keys")));
    if (keys.size() != header_keys.size() || !std::equal(keys.begin(), keys.end(), header_keys.begin())) {
      std::string expected;
      for (const auto key : header_keys) {
        if (!expected.empty()) expected += ' ';
        expected += key;
      }
      fail(lines_.line_number(), "expected the header keys " + expected);
    }
    const std::vector<std::string_view> values = non_empty(cells_of(expect_line("the line of header values")));
    const std::size_t values_line = lines_.line_number();
    if (values.size() != header_keys.size()) {
      fail(values_line, "expected 8 header values, found " + std::to_string(values.size()));
    }
    if (!parse_number(values[0], result.rate) || result.rate <= 0) {
      fail(values_line, "DataRate: expected a positive number, found '" + std::string(values[0]) + "'");
    }
    std::size_t frames = 0, markers = 0;
    if (!parse_count(values[2], frames)) fail(values_line, "NumFrames: expected an integer, found '" + std::string(values[2]) + "'");
    if (!parse_count(values[3], markers)) fail(values_line, "NumMarkers: expected an integer, found '" + std::string(values[3]) + "'");
    result.units = std::string(values[4]);

    const std::vector<std::string_view> labels = non_empty(cells_of(expect_line("the line of marker names")));
    if (labels.size() < 2 || labels[0] != "Frame#" || labels[1] != "Time") {
      fail(lines_.line_number(), "expected the marker names line to start with 'Frame#' and 'Time'");
    }
    if (labels.size() != markers + 2) {
      fail(lines_.line_number(), "NumMarkers is " + std::to_string(markers) + " but the line names " +
                                     std::to_string(labels.size() - 2) + " markers");
    }
    for (std::size_t m = 0; m < markers; ++m) result.names.emplace_back(labels[m + 2]);

    const std::vector<std::string_view> axes = non_empty(cells_of(expect_line("the line X1 Y1 Z1 ...")));
    for (std::size_t m = 0; m < markers; ++m) {
      for (std::size_t k = 0; k < 3; ++k) {
        const std::string expected = std::string(1, "XYZ"[k]) + std::to_string(m + 1);
        if (3 * m + k >= axes.size() || axes[3 * m + k] != expected) {
          fail(lines_.line_number(), "expected the column label " + expected);
        }
      }
    }

    const std::size_t columns = 2 + 3 * markers;
    std::vector<double> xyz;
    xyz.reserve(std::min(frames, std::size_t{1} << 20) * 3 * markers);
    while (next(line)) {
      if (trim(line).empty()) continue;
      const std::vector<std::string_view> cells = cells_of(line);
      std::size_t used = cells.size();
      while (used > columns && cells[used - 1].empty()) --used;  // trailing empty cells
      if (used != columns) {
        fail(lines_.line_number(), "expected " + std::to_string(columns) + " cells (Frame#, Time, X Y Z of " +
                                       std::to_string(markers) + " markers), found " + std::to_string(used));
      }
      double time = 0;
      if (!parse_number(cells[1], time)) fail(lines_.line_number(), "Time: expected a number, found '" + std::string(cells[1]) + "'");
      result.time.push_back(time);
      for (std::size_t m = 0; m < markers; ++m) {
        const std::string_view* triple = &cells[2 + 3 * m];
        const bool unseen = triple[0].empty() || triple[1].empty() || triple[2].empty() || is_nan_text(triple[0]) ||
                            is_nan_text(triple[1]) || is_nan_text(triple[2]);
        for (std::size_t k = 0; k < 3; ++k) {
          double value = std::numeric_limits<double>::quiet_NaN();
          if (!unseen && !parse_number(triple[k], value)) {
            fail(lines_.line_number(), std::string(1, "XYZ"[k]) + std::to_string(m + 1) + " (" + result.names[m] +
                                           "): expected a number, found '" + std::string(triple[k]) + "'");
          }
          xyz.push_back(value);
        }
      }
    }
    if (result.time.size() != frames) {
      fail(values_line, "NumFrames is " + std::to_string(frames) + " but the file has " +
                            std::to_string(result.time.size()) + " rows of data");
    }
    result.positions = Eigen::Map<const Eigen::Matrix3Xd>(xyz.data(), 3, static_cast<Eigen::Index>(frames * markers));
    return result;
  }

 private:
  static std::string_view split_first_word(std::string_view line) {
    std::string_view word;
    split_fields(line, &word, 1);
    return word;
  }

  bool next(std::string_view& line) { return lines_.next(line); }

  std::string_view expect_line(const std::string& what) {
    std::string_view line;
    if (!next(line)) fail(lines_.line_number() + 1, "the file ends before " + what);
    return line;
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const { throw ParseError(name_, line, what); }

  LineScanner lines_;
  const std::string& name_;
};

}  // namespace

std::string format_trc(const MarkerTrajectories& trajectories, std::string_view file_name) {
  const std::size_t markers = trajectories.names.size();
  const std::size_t frames = trajectories.frame_count();
  for (const std::string& name : trajectories.names) {
    if (name.empty() || name.find_first_of("\t\r\n") != std::string::npos) {
      throw InputError("a TRC marker name must be non-empty, without tabs or line breaks: '" + name + "'");
    }
  }
  if (!(trajectories.rate > 0) || !std::isfinite(trajectories.rate)) {
    throw InputError("a TRC file needs a positive frame rate, not " + format_shortest(trajectories.rate));
  }
  if (static_cast<std::size_t>(trajectories.positions.cols()) != frames * markers) {
    throw InputError("TRC positions: expected 3 x " + std::to_string(frames * markers) + " (frames x markers), found 3 x " +
                     std::to_string(trajectories.positions.cols()));
  }
  const std::string rate = format_rounded(trajectories.rate, 6);
  std::string text = "PathFileType\t4\t(X/Y/Z)\t" + std::string(file_name) + "\n";
  for (std::size_t k = 0; k < header_keys.size(); ++k) {
    text += header_keys[k];
    text += k + 1 < header_keys.size() ? '\t' : '\n';
  }
  text += rate + '\t' + rate + '\t' + std::to_string(frames) + '\t' + std::to_string(markers) + '\t' +
          trajectories.units + '\t' + rate + "\t1\t" + std::to_string(frames) + '\n';
  text += "Frame#\tTime";
  for (const std::string& name : trajectories.names) text += '\t' + name + "\t\t";
  text += "\n\t";
  for (std::size_t m = 1; m <= markers; ++m) {
    const std::string index = std::to_string(m);
    text += "\tX" + index + "\tY" + index + "\tZ" + index;
  }
  text += "\n\n";

  text.reserve(text.size() + frames * (16 + markers * 3 * 14));
  char buffer[3 * (max_fixed_chars + 1)];
  for (std::size_t f = 0; f < frames; ++f) {
    text += std::to_string(f + 1);
    text += '\t';
    append_fixed(text, trajectories.time[f], 6);
    for (std::size_t m = 0; m < markers; ++m) {
      const auto p = trajectories.positions.col(static_cast<Eigen::Index>(f * markers + m));
      if (!p.allFinite()) {
        text += "\t\t\t";  // not seen: three empty cells
        continue;
      }
      char* end = buffer;
      for (int k = 0; k < 3; ++k) {
        *end++ = '\t';
        end = write_fixed(end, p[k], 6);
      }
      text.append(buffer, end);
    }
    text += '\n';
  }
  return text;
}

void write_trc(const std::filesystem::path& path, const MarkerTrajectories& trajectories) {
  write_file_atomically(path, format_trc(trajectories, path.filename().string()));
}

MarkerTrajectories read_trc(const std::filesystem::path& path) {
  const MappedFile file(path);
  return parse_trc(file.text(), path.string());
}

MarkerTrajectories parse_trc(std::string_view text, const std::string& file_name) {
  return TrcParser(text, file_name).parse();
}

}  // namespace vakhum
