// VRML97 lexical level (ISO/IEC 14772-1:1997, §5.1), and loading of plain
// or gzip-compressed files.
#include "vrml_lexer.h"

#include <algorithm>

#include "vakhum/io/input_file.h"
#include "vakhum/io/gzip.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

bool is_delimiter(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == '{' || c == '}' || c == '[' ||
         c == ']' || c == '"' || c == '#';
}

}  // namespace

std::string load_vrml_text(const std::filesystem::path& path, std::size_t max_bytes) {
  std::string bytes = read_file(path);
  if (is_gzip(bytes)) return gzip_decompress(bytes, max_bytes, path.string());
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
