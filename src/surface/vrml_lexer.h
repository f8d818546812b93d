#pragma once
// VRML97 lexical level (ISO/IEC 14772-1:1997, §5.1 and Annex A): the file
// loaded (plain or gzip), split into tokens. Comments ('#' to the end of
// the line, outside strings) and commas are whitespace. Shared by the
// VRML mesh reader and the H-Anim reader.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace vakhum {

/// Upper bound on the decompressed size of a gzip VRML file: beyond it the
/// input is refused as a decompression bomb.
constexpr std::size_t vrml_max_decompressed_bytes = std::size_t{4} << 30;  // 4 GiB

/// The text of a VRML file; gzip content (magic 1f 8b, whatever the
/// extension) is inflated in 1 MiB chunks up to `max_bytes`. Throws
/// ParseError naming the file on a damaged or oversized gzip stream.
std::string load_vrml_text(const std::filesystem::path& path, std::size_t max_bytes = vrml_max_decompressed_bytes);

enum class VrmlTokenKind {
  end,           ///< end of the text
  open_brace,    ///< {
  close_brace,   ///< }
  open_bracket,  ///< [
  close_bracket, ///< ]
  string,        ///< "...", text without the quotes, escapes still in place
  word,          ///< an identifier, a keyword or a number
};

struct VrmlToken {
  VrmlTokenKind kind = VrmlTokenKind::end;
  std::string_view text;  ///< view into the lexer's text
  std::size_t line = 0;   ///< 1-based line where the token starts
};

/// Splits VRML text into tokens, one look-ahead token.
class VrmlLexer {
 public:
  /// @param text  the whole file; must outlive the lexer and its tokens
  /// @param name  the file's name for error messages
  VrmlLexer(std::string_view text, std::string name);

  /// The next token without consuming it.
  const VrmlToken& peek() const { return current_; }
  /// Consumes and returns the next token. Throws ParseError on a string
  /// left open at the end of the file.
  VrmlToken next();

  const std::string& name() const { return name_; }

 private:
  VrmlToken scan();

  std::string_view text_;
  std::string name_;
  std::size_t position_ = 0;
  std::size_t line_ = 1;
  VrmlToken current_;
};

/// The value of a string token: \" and \\ unescaped (§5.9).
std::string unescape_vrml_string(std::string_view raw);

}  // namespace vakhum
