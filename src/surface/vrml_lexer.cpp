// VRML97 lexical level (ISO/IEC 14772-1:1997, §5.1), and gzip loading
// (RFC 1952, through zlib).
#include "vrml_lexer.h"

#include <zlib.h>

#include <algorithm>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// Inflates every gzip member of `compressed` (gzip allows concatenated
// members), appending at most 1 MiB at a time so that the size limit is
// checked before memory is taken.
std::string gunzip(std::string_view compressed, const std::string& name, std::size_t max_bytes) {
  constexpr std::size_t chunk = std::size_t{1} << 20;
  z_stream stream{};
  if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK) throw ParseError(name, 0, "cannot initialise zlib");
  struct End {
    z_stream& s;
    ~End() { inflateEnd(&s); }
  } end_guard{stream};

  std::string out;
  std::size_t consumed = 0;
  int status = Z_OK;
  while (true) {
    const std::size_t input_left = compressed.size() - consumed;
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data() + consumed));
    stream.avail_in = static_cast<uInt>(std::min<std::size_t>(input_left, chunk));
    const uInt given = stream.avail_in;
    const std::size_t old_size = out.size();
    if (old_size >= max_bytes) {
      throw ParseError(name, 0, "gzip content inflates to more than " + std::to_string(max_bytes >> 20) +
                                    " MiB; refused as a decompression bomb");
    }
    const std::size_t room = std::min(chunk, max_bytes - old_size);
    out.resize(old_size + room);
    stream.next_out = reinterpret_cast<Bytef*>(out.data() + old_size);
    stream.avail_out = static_cast<uInt>(room);
    status = inflate(&stream, Z_NO_FLUSH);
    consumed += given - stream.avail_in;
    out.resize(old_size + (room - stream.avail_out));
    if (status == Z_STREAM_END) {
      // Another member may follow; trailing zero padding is tolerated.
      const std::string_view rest = compressed.substr(consumed);
      if (rest.find_first_not_of('\0') == std::string_view::npos) return out;
      if (!is_gzip(rest)) {
        throw ParseError(name, 0, "byte " + std::to_string(consumed) + ": unexpected data after the gzip stream");
      }
      inflateReset(&stream);
      continue;
    }
    if (status == Z_BUF_ERROR && consumed == compressed.size() && stream.avail_out != 0) {
      throw ParseError(name, 0, "gzip stream is truncated (ends before its end marker)");
    }
    if (status != Z_OK && status != Z_BUF_ERROR) {
      throw ParseError(name, 0, "byte " + std::to_string(consumed) + ": damaged gzip stream: " +
                                    (stream.msg != nullptr ? stream.msg : "zlib error " + std::to_string(status)));
    }
  }
}

bool is_delimiter(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == '{' || c == '}' || c == '[' ||
         c == ']' || c == '"' || c == '#';
}

}  // namespace

std::string load_vrml_text(const std::filesystem::path& path, std::size_t max_bytes) {
  std::string bytes = read_file(path);
  if (is_gzip(bytes)) return gunzip(bytes, path.string(), max_bytes);
  return bytes;
}

VrmlLexer::VrmlLexer(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {
  current_ = scan();
}

VrmlToken VrmlLexer::next() {
  VrmlToken token = current_;
  current_ = scan();
  return token;
}

VrmlToken VrmlLexer::scan() {
  // Whitespace, commas and comments.
  while (position_ < text_.size()) {
    const char c = text_[position_];
    if (c == '\n') {
      ++line_;
      ++position_;
    } else if (c == '\r') {
      ++position_;
      if (position_ >= text_.size() || text_[position_] != '\n') ++line_;  // lone CR ends a line too
    } else if (c == ' ' || c == '\t' || c == ',') {
      ++position_;
    } else if (c == '#') {
      while (position_ < text_.size() && text_[position_] != '\n' && text_[position_] != '\r') ++position_;
    } else {
      break;
    }
  }
  VrmlToken token;
  token.line = line_;
  if (position_ >= text_.size()) return token;

  const char c = text_[position_];
  const std::size_t begin = position_;
  switch (c) {
    case '{': token.kind = VrmlTokenKind::open_brace; break;
    case '}': token.kind = VrmlTokenKind::close_brace; break;
    case '[': token.kind = VrmlTokenKind::open_bracket; break;
    case ']': token.kind = VrmlTokenKind::close_bracket; break;
    case '"': {
      ++position_;
      while (position_ < text_.size() && text_[position_] != '"') {
        if (text_[position_] == '\\' && position_ + 1 < text_.size()) ++position_;
        if (text_[position_] == '\n') ++line_;
        ++position_;
      }
      if (position_ >= text_.size()) throw ParseError(name_, token.line, "string opened here is never closed (expected '\"')");
      token.kind = VrmlTokenKind::string;
      token.text = text_.substr(begin + 1, position_ - begin - 1);
      ++position_;
      return token;
    }
    default:
      while (position_ < text_.size() && !is_delimiter(text_[position_])) ++position_;
      token.kind = VrmlTokenKind::word;
      token.text = text_.substr(begin, position_ - begin);
      return token;
  }
  token.text = text_.substr(begin, 1);
  ++position_;
  return token;
}

std::string unescape_vrml_string(std::string_view raw) {
  std::string value;
  value.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '\\' && i + 1 < raw.size()) ++i;
    value += raw[i];
  }
  return value;
}

}  // namespace vakhum
