// STL reader, ASCII and binary (guide §3.1: the bone models in STL).
//
// Binary STL: an 80-byte header, a uint32 facet count n, then n records of
// 50 bytes (normal, 3 corners as float32 little-endian, a 2-byte attribute).
// A file is binary when its size is 84 + 50 n bytes, up to 49 bytes more
// (writers that append a newline or padding: binary_HalfDonut.stl carries
// one byte 0x0A); the word "solid" decides nothing, since real binary files
// begin with it. Anything else that begins with "solid" is ASCII.
//
// Both encodings are streamed in chunks of about 1 MiB, so that the reader
// holds the mesh and its weld table but never the whole file. Stored normals
// are ignored (writers recompute them from the winding).
#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vakhum/io/byte_order.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/surface/stl.h"
#include "vertex_welder.h"

namespace vakhum {
namespace {

constexpr std::size_t header_bytes = 84;
constexpr std::size_t facet_bytes = 50;
constexpr std::size_t chunk_bytes = std::size_t{1} << 20;

std::string at_byte(std::uint64_t offset) { return "byte " + std::to_string(offset) + ": "; }

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v'; }

bool iequals(std::string_view text, std::string_view lower_keyword) {
  if (text.size() != lower_keyword.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != lower_keyword[i]) return false;
  }
  return true;
}

// Whether the file's first word is "solid" (any case, after blanks).
bool begins_with_solid(std::string_view head) {
  std::size_t i = 0;
  while (i < head.size() && is_space(head[i])) ++i;
  return head.size() >= i + 5 && iequals(head.substr(i, 5), "solid");
}

// ---- binary ----------------------------------------------------------------

TriMesh read_binary(std::FILE* file, const std::string& name, std::uint32_t count) {
  TriMesh mesh;
  mesh.triangles.reserve(count);
  advise_huge_pages(mesh.triangles.data(), count * sizeof(mesh.triangles[0]));
  // A closed triangle mesh has about half as many vertices as facets.
  VertexWelder<float> welder(mesh.vertices, count / 2 + 16);
  // Buffers for at most 1 MiB of facets, or the whole mesh when it is smaller.
  const std::size_t chunk_facets = std::min<std::size_t>(chunk_bytes / facet_bytes, std::max<std::uint32_t>(count, 1));
  std::vector<unsigned char> buffer(chunk_facets * facet_bytes);
  std::vector<float> points(chunk_facets * 9);
  std::vector<std::uint32_t> indices(chunk_facets * 3);
  if (std::fseek(file, static_cast<long>(header_bytes), SEEK_SET) != 0) {
    throw ParseError(name, 0, at_byte(header_bytes) + "cannot seek to the first facet");
  }
  std::uint64_t facet = 0;
  while (facet < count) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(chunk_facets, count - facet));
    const std::size_t got = std::fread(buffer.data(), facet_bytes, n, file);
    if (got != n) {  // the file shrank after its size was taken, or a read error
      throw ParseError(name, 0, at_byte(header_bytes + (facet + got) * facet_bytes) + "expected facet " +
                                    std::to_string(facet + got + 1) + " of " + std::to_string(count) +
                                    ", found the end of the file or a read error");
    }
    for (std::size_t f = 0; f < n; ++f) {
      const unsigned char* corners = buffer.data() + f * facet_bytes + 12;
      for (std::size_t k = 0; k < 9; ++k) {
        const std::uint32_t bits = load_le32(corners + 4 * k);
        if ((bits & 0x7F800000u) == 0x7F800000u) {
          throw ParseError(name, 0, at_byte(header_bytes + (facet + f) * facet_bytes + 12 + 4 * k) + "facet " +
                                        std::to_string(facet + f + 1) + ", corner " + std::to_string(k / 3 + 1) +
                                        ": coordinate is NaN or infinite");
        }
        points[9 * f + k] = std::bit_cast<float>(bits);
      }
    }
    welder.add_all(points.data(), 3 * n, indices.data());
    for (std::size_t f = 0; f < n; ++f) mesh.triangles.push_back({indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]});
    facet += n;
  }
  return mesh;
}

// ---- ASCII -----------------------------------------------------------------

// Whitespace-separated tokens of a text file read in 1 MiB chunks (a smaller
// file in one buffer of its size, so that a small mesh does not pay for a
// zero-filled megabyte). A token stays valid until the next call. Counts
// lines for the error messages.
class TokenStream {
 public:
  TokenStream(std::FILE* file, const std::string& name, std::uintmax_t file_size)
      : file_(file),
        name_(name),
        buffer_(static_cast<std::size_t>(std::min<std::uintmax_t>(chunk_bytes, file_size + 1))),
        data_(buffer_.data()) {}

  /// The tokens of `text`, read in place (a part of a file already in memory).
  TokenStream(std::string_view text, const std::string& name)
      : file_(nullptr), name_(name), data_(text.data()), end_(text.size()), eof_(true) {}

  /// The next token; empty at the end of the file.
  std::string_view next() {
    for (;;) {
      while (begin_ < end_ && is_space(data_[begin_])) {
        if (data_[begin_] == '\n') ++line_;
        ++begin_;
      }
      if (begin_ < end_) break;
      if (!fill()) return {};
    }
    return take_until([](char c) { return is_space(c); });
  }

  /// Consumes the next token when it is `lower` exactly and returns true;
  /// otherwise consumes nothing (next() then reads the token, in any case).
  bool skip_word(std::string_view lower) {
    if (!look_ahead()) return false;
    const std::size_t after = begin_ + lower.size();
    if (after > end_) return false;
    for (std::size_t i = 0; i < lower.size(); ++i) {  // (short words: no call to memcmp)
      if (data_[begin_ + i] != lower[i]) return false;
    }
    if (after == end_ ? !eof_ : !is_space(data_[after])) return false;
    begin_ = after;
    return true;
  }

  /// Consumes the next token when it is a finite number, which goes to
  /// `value`, and returns true; otherwise consumes nothing. The number is
  /// parsed in place, its characters scanned once.
  bool next_number(double& value) {
    if (!look_ahead()) return false;
    const char* first = data_ + begin_;
    const char* last = data_ + end_;
    const char* end = scan_number(first, last, value);
    if (end == nullptr || (end == last ? !eof_ : !is_space(*end))) return false;
    begin_ = static_cast<std::size_t>(end - data_);
    return true;
  }

  /// The rest of the current line without its blanks at either end (a solid name).
  std::string_view rest_of_line() {
    for (;;) {
      while (begin_ < end_ && (data_[begin_] == ' ' || data_[begin_] == '\t')) ++begin_;
      if (begin_ < end_) break;
      if (!fill()) return {};
    }
    return trim(take_until([](char c) { return c == '\n' || c == '\r'; }));
  }

  std::size_t line() const { return line_; }

 private:
  // Skips blanks and makes sure that 64 bytes (or the rest of the file)
  // follow, so that a short token can be read in place; false at the end.
  bool look_ahead() {
    for (;;) {
      while (begin_ < end_ && is_space(data_[begin_])) {
        if (data_[begin_] == '\n') ++line_;
        ++begin_;
      }
      if (begin_ < end_) break;
      if (!fill()) return false;
    }
    if (end_ - begin_ < 64 && !eof_) fill();
    return begin_ < end_;
  }

  template <class Stop>
  std::string_view take_until(Stop stop) {
    std::size_t i = begin_;
    for (;;) {
      while (i < end_ && !stop(data_[i])) ++i;
      if (i < end_) break;
      const std::size_t scanned = i - begin_;
      const bool more = fill();  // moves the partial token to the front
      i = begin_ + scanned;
      if (!more) break;
    }
    const std::string_view token(data_ + begin_, i - begin_);
    begin_ = i;
    return token;
  }

  // Moves the unread bytes to the front and reads more after them.
  bool fill() {
    if (eof_) return false;
    const std::size_t unread = end_ - begin_;
    if (unread == buffer_.size()) {
      throw ParseError(name_, line_, "a word or line longer than " + std::to_string(buffer_.size()) + " bytes");
    }
    std::memmove(buffer_.data(), buffer_.data() + begin_, unread);
    begin_ = 0;
    end_ = unread;
    const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
    if (got == 0) {
      if (std::ferror(file_)) throw std::runtime_error(name_ + ": read failed: " + std::strerror(errno));
      eof_ = true;
      return false;
    }
    end_ += got;
    return true;
  }

  std::FILE* file_;
  const std::string& name_;
  std::vector<char> buffer_;  // the chunk read from file_, which data_ points to; else empty
  const char* data_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  std::size_t line_ = 1;
  bool eof_ = false;
};

class AsciiStlParser {
 public:
  /// `hint` is appended to every error message.
  AsciiStlParser(std::FILE* file, const std::string& name, std::uintmax_t size, std::string hint)
      : tokens_(file, name, size), name_(name), size_(size), hint_(std::move(hint)) {}

  /// A part of a file in memory (parse_part).
  AsciiStlParser(std::string_view text, const std::string& name)
      : tokens_(text, name), name_(name), size_(text.size()) {}

  /// The whole file, its corners welded in batches as they are read.
  TriMesh parse() {
    TriMesh mesh;
    // About 250 bytes per facet in the usual layout, half as many vertices as facets.
    const auto facets = static_cast<std::size_t>(size_ / 250) + 16;
    mesh.triangles.reserve(facets);
    mesh.triangle_patch.reserve(facets);
    VertexWelder<double> welder(mesh.vertices, facets / 2);
    // Corners are welded in batches (add_all prefetches the table): the
    // points of the facets read since the last batch, then their indices.
    constexpr std::size_t batch_facets = 4096;
    std::vector<double> points;
    points.reserve(9 * batch_facets);
    std::vector<std::uint32_t> indices(3 * batch_facets);
    std::size_t batch_start = 0;  // the first triangle of the batch
    const auto weld = [&] {
      welder.add_all(points.data(), points.size() / 3, indices.data());
      for (std::size_t k = 0; k < points.size() / 3; ++k) mesh.triangles[batch_start + k / 3][k % 3] = indices[k];
      points.clear();
      batch_start = mesh.triangles.size();
    };
    read_solids(
        false, false,
        [&](const double* corners) {
          points.insert(points.end(), corners, corners + 9);
          mesh.triangles.push_back({});  // its corners come with the batch
          mesh.triangle_patch.push_back(static_cast<std::uint32_t>(mesh.patches.size() - 1));
          if (points.size() == 9 * batch_facets) weld();
        },
        [&](std::string_view solid) { mesh.patches.push_back(MeshPatch{std::string(solid), "", "", 0}); });
    if (mesh.patches.empty()) fail("expected 'solid', found only blanks");
    weld();
    return mesh;
  }

  /// A part of the file that begins at a line of a facet (inside a solid),
  /// or at the file's start when `at_start`: the nine coordinates of each
  /// facet to `points`, the solids begun in it as (facets before, name) to
  /// `solids`. Returns whether a solid is open at the part's end.
  bool parse_part(bool at_start, std::vector<double>& points,
                  std::vector<std::pair<std::size_t, std::string>>& solids) {
    return read_solids(
        !at_start, true, [&](const double* corners) { points.insert(points.end(), corners, corners + 9); },
        [&](std::string_view solid) { solids.emplace_back(points.size() / 9, solid); });
  }

 private:
  // The grammar: solids of facets, from inside a solid (its 'solid' line
  // read) when `inside`. Each facet's nine coordinates go to on_facet, each
  // solid's name to on_solid. Returns at the end of the tokens, false when
  // no solid is open; inside one, true when `may_end_inside` (a part cut at
  // a facet), else an error.
  template <class OnFacet, class OnSolid>
  bool read_solids(bool inside, bool may_end_inside, OnFacet&& on_facet, OnSolid&& on_solid) {
    for (;;) {
      if (!inside) {
        const std::string_view token = tokens_.next();
        if (token.empty()) return false;
        if (!iequals(token, "solid")) fail("expected 'solid' or the end of the file, found " + quoted(token));
        on_solid(tokens_.rest_of_line());
        inside = true;
      }
      const std::string_view token = tokens_.next();
      if (token.empty() && may_end_inside) return true;
      if (iequals(token, "endsolid")) {
        tokens_.rest_of_line();  // the name repeated after endsolid
        inside = false;
        continue;
      }
      if (!iequals(token, "facet")) fail("expected 'facet' or 'endsolid', found " + quoted(token));
      expect("normal");
      for (int k = 0; k < 3; ++k) expect_word("a normal component");  // recomputed, never trusted
      expect("outer");
      expect("loop");
      double corners[9];
      for (int corner = 0; corner < 3; ++corner) {
        expect("vertex");
        for (int k = 0; k < 3; ++k) {
          double& value = corners[3 * corner + k];
          if (!tokens_.next_number(value)) {  // a long token, or not a number: read as a word
            const std::string_view number = expect_word("a vertex coordinate");
            if (!parse_number(number, value)) fail("vertex coordinate " + quoted(number) + " is not a finite number");
          }
        }
      }
      expect("endloop");
      expect("endfacet");
      on_facet(corners);
    }
  }

  static std::string quoted(std::string_view token) {
    if (token.empty()) return "the end of the file";
    std::string text(1, '\'');
    for (const char c : token.substr(0, 40)) text += static_cast<unsigned char>(c) < 0x20 ? '?' : c;  // binary bytes
    text.append(token.size() > 40 ? "...'" : "'");
    return text;
  }

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(name_, tokens_.line(), what + hint_); }

  void expect(std::string_view keyword) {
    if (tokens_.skip_word(keyword)) return;  // the usual spelling, read in place
    const std::string_view token = tokens_.next();
    if (!iequals(token, keyword)) fail("expected '" + std::string(keyword) + "', found " + quoted(token));
  }

  std::string_view expect_word(const char* what) {
    const std::string_view token = tokens_.next();
    if (token.empty()) fail(std::string("expected ") + what + ", found the end of the file");
    return token;
  }

  TokenStream tokens_;
  const std::string& name_;
  std::uintmax_t size_;
  std::string hint_;
};

// ASCII on several threads: the text is read in windows of 2 MiB a thread,
// cut at lines that begin with the word "facet" (every writer puts one
// facet keyword a line); the parts are parsed at once, each in place, and
// welded in order while the next window is parsed, so that the mesh is the
// one a single pass gives. A part that fails, a window with no such line,
// or a part that does not end as its place needs (inside a solid, or, the
// last, outside) gives up: the file is then read again in one pass, which
// finds the first error with its line number, or reads what the cuts
// could not.
constexpr std::size_t window_bytes_a_thread = std::size_t{2} << 20;

bool is_facet_line(std::string_view text, std::size_t line) {
  while (line < text.size() && (text[line] == ' ' || text[line] == '\t')) ++line;
  return text.size() - line > 5 && text.compare(line, 5, "facet") == 0 && is_space(text[line + 5]);
}

// The start of the first facet line after `from`, or npos.
std::size_t facet_line_after(std::string_view text, std::size_t from) {
  for (std::size_t newline = text.find('\n', from); newline != std::string_view::npos;
       newline = text.find('\n', newline + 1)) {
    if (is_facet_line(text, newline + 1)) return newline + 1;
  }
  return std::string_view::npos;
}

// The start of the last facet line after `from`, or npos.
std::size_t last_facet_line(std::string_view text, std::size_t from) {
  for (std::size_t newline = text.rfind('\n'); newline != std::string_view::npos && newline >= from;
       newline = newline == 0 ? std::string_view::npos : text.rfind('\n', newline - 1)) {
    if (is_facet_line(text, newline + 1)) return newline + 1;
  }
  return std::string_view::npos;
}

struct AsciiPart {
  std::vector<double> points;                               // 9 a facet
  std::vector<std::pair<std::size_t, std::string>> solids;  // begun at (facets before, name)
  bool open_at_end = false;
  bool failed = false;
};

std::optional<TriMesh> read_ascii_in_parts(std::FILE* file, const std::string& name, std::uintmax_t size,
                                           std::size_t threads) {
  TriMesh mesh;
  const auto facets = static_cast<std::size_t>(size / 250) + 16;
  mesh.triangles.reserve(facets);
  mesh.triangle_patch.reserve(facets);
  VertexWelder<double> welder(mesh.vertices, facets / 2);
  std::vector<std::uint32_t> indices;
  // Welds a window's parts into the mesh, in order: false when one failed
  // or ends out of its place (inside a solid, or, the file's last, outside).
  const auto weld = [&](const std::vector<AsciiPart>& parts, bool last_window) {
    for (std::size_t p = 0; p < parts.size(); ++p) {
      if (parts[p].failed || parts[p].open_at_end == (last_window && p + 1 == parts.size())) return false;
      const std::vector<double>& points = parts[p].points;
      const std::size_t count = points.size() / 9;
      indices.resize(3 * count);
      welder.add_all(points.data(), 3 * count, indices.data());
      std::size_t solid = 0;
      for (std::size_t f = 0; f < count; ++f) {
        for (; solid < parts[p].solids.size() && parts[p].solids[solid].first == f; ++solid) {
          mesh.patches.push_back(MeshPatch{parts[p].solids[solid].second, "", "", 0});
        }
        mesh.triangles.push_back({indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]});
        mesh.triangle_patch.push_back(static_cast<std::uint32_t>(mesh.patches.size() - 1));
      }
      for (; solid < parts[p].solids.size(); ++solid) {  // solids begun after the part's last facet
        mesh.patches.push_back(MeshPatch{parts[p].solids[solid].second, "", "", 0});
      }
    }
    return true;
  };
  // Each window is parsed in two parts a thread while the window before it
  // is welded, one task beside them; the parts' memory is kept from window
  // to window.
  const std::size_t wanted = threads * window_bytes_a_thread, parts_a_window = 2 * threads;
  std::vector<char> window(wanted + window_bytes_a_thread);  // [0, filled): the text not parsed yet
  std::size_t filled = 0;
  std::array<std::vector<AsciiPart>, 2> window_parts;  // of this window, and of the one before
  bool end_of_file = false, at_start = true, welded = true;
  for (std::size_t w = 0; !end_of_file; ++w) {
    if (window.size() < filled + wanted) window.resize(filled + wanted);  // a long tail kept
    const std::size_t got = std::fread(window.data() + filled, 1, wanted, file);
    filled += got;
    if (got < wanted) {
      if (std::ferror(file)) throw std::runtime_error(name + ": read failed: " + std::strerror(errno));
      end_of_file = true;
    }
    const std::string_view text(window.data(), filled);
    std::vector<std::size_t> cuts = {0};
    for (std::size_t k = 1; k < parts_a_window; ++k) {
      const std::size_t cut = facet_line_after(text, std::max(cuts.back(), k * text.size() / parts_a_window));
      if (cut == std::string_view::npos) break;
      cuts.push_back(cut);
    }
    const std::size_t end = end_of_file ? text.size() : last_facet_line(text, cuts.back() + 1);
    if (end == std::string_view::npos) return std::nullopt;
    cuts.push_back(end);
    std::vector<AsciiPart>& current = window_parts[w % 2];
    const std::vector<AsciiPart>& before = window_parts[(w + 1) % 2];
    current.resize(cuts.size() - 1);
    for (AsciiPart& part : current) {
      part.points.clear();
      part.solids.clear();
      part.failed = false;
    }
    parallel_for(current.size() + 1, threads, [&](std::size_t task, std::size_t) {
      if (task == 0) {
        if (w > 0) welded = weld(before, false);
        return;
      }
      AsciiPart& part = current[task - 1];
      try {
        AsciiStlParser parser(text.substr(cuts[task - 1], cuts[task] - cuts[task - 1]), name);
        part.open_at_end = parser.parse_part(at_start && task == 1, part.points, part.solids);
      } catch (const ParseError&) {
        part.failed = true;
      }
    });
    if (!welded) return std::nullopt;
    std::memmove(window.data(), window.data() + end, filled - end);
    filled -= end;
    at_start = false;
    if (end_of_file && !weld(current, true)) return std::nullopt;
  }
  if (mesh.patches.empty()) return std::nullopt;
  return mesh;
}

// An ASCII STL: in parts when it is large enough and there are threads for
// them, else, or when the parts give up, in one pass.
TriMesh read_ascii(std::FILE* file, const std::string& name, std::uintmax_t size, const std::string& hint) {
  const std::size_t threads = std::min<std::size_t>(default_thread_count(), size / window_bytes_a_thread);
  if (threads >= 2) {
    if (std::optional<TriMesh> mesh = read_ascii_in_parts(file, name, size, threads)) return std::move(*mesh);
    std::rewind(file);
  }
  return AsciiStlParser(file, name, size, hint).parse();
}

}  // namespace

TriMesh read_stl(const std::filesystem::path& path) {
  const std::string name = path.string();
  const InputFile file(path);  // a file, or an archive member's bytes
  const long end = std::fseek(file.get(), 0, SEEK_END) == 0 ? std::ftell(file.get()) : -1;
  if (end < 0 || std::fseek(file.get(), 0, SEEK_SET) != 0) {
    throw std::runtime_error(name + ": cannot determine the file size: " + std::strerror(errno));
  }
  const auto size = static_cast<std::uintmax_t>(end);
  if (size == 0) throw ParseError(name, 0, "empty file: expected a binary or ASCII STL");

  unsigned char head[header_bytes] = {};
  const std::size_t head_size = std::fread(head, 1, header_bytes, file.get());
  const std::string_view head_text(reinterpret_cast<const char*>(head), head_size);
  std::uint32_t count = 0;
  std::uint64_t binary_size = 0;
  if (head_size == header_bytes) {
    count = load_le32(head + 80);
    binary_size = header_bytes + std::uint64_t{count} * facet_bytes;
    if (size >= binary_size && size - binary_size < facet_bytes) return read_binary(file.get(), name, count);
  }
  // What a binary reading would have needed, for the messages below.
  const std::string as_binary =
      head_size < header_bytes
          ? "it is " + std::to_string(size) + " bytes, too short for a binary STL (84-byte header and count)"
          : "as a binary STL, the count field at byte 80 says " + std::to_string(count) + " facets, which need " +
                std::to_string(binary_size) + " bytes, but the file has " + std::to_string(size);
  if (!begins_with_solid(head_text)) {
    throw ParseError(name, 0, at_byte(head_size < header_bytes ? 0 : 80) + as_binary +
                                  "; and it does not begin with 'solid' as an ASCII STL does");
  }
  // A truncated binary file whose header begins with "solid" reads as ASCII
  // and fails; control bytes in its first 84 bytes (NUL padding, a small
  // count) tell it from real text, and the message then says both readings.
  const bool looks_binary = std::any_of(head_text.begin(), head_text.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x09;
  });
  std::rewind(file.get());
  return read_ascii(file.get(), name, size,
                    looks_binary ? " (read as ASCII because it begins with 'solid'; " + as_binary + ")" : "");
}

}  // namespace vakhum
