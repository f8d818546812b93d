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
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "vakhum/io/byte_order.h"
#include "vakhum/io/input_file.h"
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
      : file_(file), name_(name), buffer_(static_cast<std::size_t>(std::min<std::uintmax_t>(chunk_bytes, file_size + 1))) {}

  /// The next token; empty at the end of the file.
  std::string_view next() {
    for (;;) {
      while (begin_ < end_ && is_space(buffer_[begin_])) {
        if (buffer_[begin_] == '\n') ++line_;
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
      if (buffer_[begin_ + i] != lower[i]) return false;
    }
    if (after == end_ ? !eof_ : !is_space(buffer_[after])) return false;
    begin_ = after;
    return true;
  }

  /// Consumes the next token when it is a finite number, which goes to
  /// `value`, and returns true; otherwise consumes nothing. The number is
  /// parsed in place, its characters scanned once.
  bool next_number(double& value) {
    if (!look_ahead()) return false;
    const char* first = buffer_.data() + begin_;
    const char* last = buffer_.data() + end_;
    const char* end = scan_number(first, last, value);
    if (end == nullptr || (end == last ? !eof_ : !is_space(*end))) return false;
    begin_ = static_cast<std::size_t>(end - buffer_.data());
    return true;
  }

  /// The rest of the current line without its blanks at either end (a solid name).
  std::string_view rest_of_line() {
    for (;;) {
      while (begin_ < end_ && (buffer_[begin_] == ' ' || buffer_[begin_] == '\t')) ++begin_;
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
      while (begin_ < end_ && is_space(buffer_[begin_])) {
        if (buffer_[begin_] == '\n') ++line_;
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
      while (i < end_ && !stop(buffer_[i])) ++i;
      if (i < end_) break;
      const std::size_t scanned = i - begin_;
      const bool more = fill();  // moves the partial token to the front
      i = begin_ + scanned;
      if (!more) break;
    }
    const std::string_view token(buffer_.data() + begin_, i - begin_);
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
  std::vector<char> buffer_;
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
    std::string_view token = tokens_.next();
    if (token.empty()) fail("expected 'solid', found only blanks");
    while (!token.empty()) {
      if (!iequals(token, "solid")) fail("expected 'solid' or the end of the file, found " + quoted(token));
      const auto patch = static_cast<std::uint32_t>(mesh.patches.size());
      mesh.patches.push_back(MeshPatch{std::string(tokens_.rest_of_line()), "", "", 0});
      for (;;) {
        token = tokens_.next();
        if (iequals(token, "endsolid")) break;
        if (!iequals(token, "facet")) fail("expected 'facet' or 'endsolid', found " + quoted(token));
        expect("normal");
        for (int k = 0; k < 3; ++k) expect_word("a normal component");  // recomputed, never trusted
        expect("outer");
        expect("loop");
        for (int corner = 0; corner < 3; ++corner) {
          expect("vertex");
          for (int k = 0; k < 3; ++k) {
            double value;
            if (!tokens_.next_number(value)) {  // a long token, or not a number: read as a word
              const std::string_view number = expect_word("a vertex coordinate");
              if (!parse_number(number, value)) fail("vertex coordinate " + quoted(number) + " is not a finite number");
            }
            points.push_back(value);
          }
        }
        expect("endloop");
        expect("endfacet");
        mesh.triangles.push_back({});  // its corners come with the batch
        mesh.triangle_patch.push_back(patch);
        if (points.size() == 9 * batch_facets) weld();
      }
      tokens_.rest_of_line();  // the name repeated after endsolid
      token = tokens_.next();
    }
    weld();
    return mesh;
  }

 private:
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
  return AsciiStlParser(file.get(), name, size, looks_binary ? " (read as ASCII because it begins with 'solid'; " + as_binary + ")" : "").parse();
}

}  // namespace vakhum
