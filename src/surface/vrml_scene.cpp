// VRML97 syntax (ISO/IEC 14772-1:1997, Annex A): a generic node tree.
//
// Field values are read without knowing the field's type: after a field
// name comes either a list "[ ... ]", a node ("DEF n T { }", "USE n",
// "NULL", "T { }"), or a run of numbers, TRUE/FALSE and strings that ends
// at the next word that is neither (the next field name) or at '}'.
// Unknown node types are therefore read, and skipped by the caller, like
// any other; their DEFs stay usable.
#include "vrml_scene.h"

#include <algorithm>
#include <charconv>
#include <map>

#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum {

std::size_t VrmlField::line_of_number(std::size_t index) const {
  const auto after = std::upper_bound(number_lines.begin(), number_lines.end(), index,
                                      [](std::size_t i, const auto& entry) { return i < entry.first; });
  return after == number_lines.begin() ? line : std::prev(after)->second;
}

const VrmlField* VrmlNode::field(std::string_view name) const {
  for (const VrmlField& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

namespace {

// SFInt32 may be hexadecimal (§5.3.4): 0x1F, -0x1f.
bool parse_vrml_number(std::string_view token, double& value) {
  if (parse_number(token, value)) return true;
  const bool negative = !token.empty() && token.front() == '-';
  std::string_view digits = negative ? token.substr(1) : token;
  if (digits.size() < 3 || digits[0] != '0' || (digits[1] != 'x' && digits[1] != 'X')) return false;
  digits.remove_prefix(2);
  std::uint32_t hex = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), hex, 16);
  if (error != std::errc() || end != digits.data() + digits.size()) return false;
  value = negative ? -static_cast<double>(hex) : static_cast<double>(hex);
  return true;
}

// 'text' (built by appending: GCC 12 warns falsely, -Wrestrict, on "'" + string).
std::string quoted_token(std::string_view text) {
  std::string out(1, '\'');
  out += text;
  out += '\'';
  return out;
}

std::string describe(const VrmlToken& token) {
  switch (token.kind) {
    case VrmlTokenKind::end: return "the end of the file";
    case VrmlTokenKind::string: return "a string";
    default: return quoted_token(token.text);
  }
}

class SceneParser {
 public:
  SceneParser(std::string_view text, const std::string& name) : lexer_(text, name) {}

  std::vector<VrmlNodePtr> parse(std::vector<VrmlField::NodeSite>* sites) {
    std::vector<VrmlNodePtr> roots;
    while (lexer_.peek().kind != VrmlTokenKind::end) {
      const VrmlToken token = lexer_.next();
      if (token.kind == VrmlTokenKind::word && skip_declaration(token)) continue;
      if (token.kind != VrmlTokenKind::word) {
        fail(token.line, "expected a node, PROTO or ROUTE, found " + describe(token));
      }
      if (VrmlNodePtr node = parse_node_statement(token, 0)) {
        roots.push_back(std::move(node));
        if (sites != nullptr) sites->push_back({token.line, token.text == "USE"});
      }
    }
    return roots;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw ParseError(lexer_.name(), line, what);
  }

  VrmlToken expect_word(const char* what) {
    const VrmlToken token = lexer_.next();
    if (token.kind != VrmlTokenKind::word) fail(token.line, std::string("expected ") + what + ", found " + describe(token));
    return token;
  }

  // Skips a bracketed group whose opening token was just read; strings are
  // single tokens, so brackets inside them do not count.
  void skip_balanced(const VrmlToken& open) {
    std::size_t depth = 1;
    while (depth > 0) {
      const VrmlToken token = lexer_.next();
      switch (token.kind) {
        case VrmlTokenKind::open_brace:
        case VrmlTokenKind::open_bracket: ++depth; break;
        case VrmlTokenKind::close_brace:
        case VrmlTokenKind::close_bracket: --depth; break;
        case VrmlTokenKind::end:
          fail(open.line, quoted_token(open.text) + " opened here is never closed (end of file reached)");
        default: break;
      }
    }
  }

  void expect_and_skip(VrmlTokenKind kind, const char* what, const char* context) {
    const VrmlToken token = lexer_.next();
    if (token.kind != kind) fail(token.line, std::string("expected ") + what + " in " + context + ", found " + describe(token));
    skip_balanced(token);
  }

  // PROTO, EXTERNPROTO and ROUTE: declarations that draw nothing. True if
  // `keyword` was one of them (and it has been skipped).
  bool skip_declaration(const VrmlToken& keyword) {
    if (keyword.text == "PROTO") {
      expect_word("a PROTO name");
      expect_and_skip(VrmlTokenKind::open_bracket, "'['", "PROTO");
      expect_and_skip(VrmlTokenKind::open_brace, "'{'", "PROTO");
      return true;
    }
    if (keyword.text == "EXTERNPROTO") {
      expect_word("an EXTERNPROTO name");
      expect_and_skip(VrmlTokenKind::open_bracket, "'['", "EXTERNPROTO");
      const VrmlToken url = lexer_.next();  // a string or a list of strings
      if (url.kind == VrmlTokenKind::open_bracket) {
        skip_balanced(url);
      } else if (url.kind != VrmlTokenKind::string) {
        fail(url.line, "expected the EXTERNPROTO url, found " + describe(url));
      }
      return true;
    }
    if (keyword.text == "ROUTE") {  // ROUTE a.out TO b.in
      expect_word("'node.eventOut' after ROUTE");
      const VrmlToken to = expect_word("TO");
      if (to.text != "TO") fail(to.line, "expected TO in ROUTE, found " + describe(to));
      expect_word("'node.eventIn' after TO");
      return true;
    }
    return false;
  }

  // A node statement whose first word was just read: DEF n T { }, USE n,
  // NULL (nullptr), or T { }.
  VrmlNodePtr parse_node_statement(const VrmlToken& first, std::size_t depth) {
    if (first.text == "NULL") return nullptr;
    if (first.text == "USE") {
      const VrmlToken name = expect_word("a DEF name after USE");
      const auto found = defs_.find(name.text);
      if (found == defs_.end()) fail(name.line, "USE of undefined name '" + std::string(name.text) + "' (no DEF before it)");
      return found->second;
    }
    std::string_view def_name;
    VrmlToken type = first;
    if (first.text == "DEF") {
      def_name = expect_word("a name after DEF").text;
      type = expect_word("a node type after DEF name");
    }
    VrmlNodePtr node = parse_node(type, def_name, depth);
    if (!def_name.empty()) defs_[def_name] = node;  // a later DEF of the same name replaces it
    return node;
  }

  VrmlNodePtr parse_node(const VrmlToken& type, std::string_view def_name, std::size_t depth) {
    if (depth >= vrml_max_nesting) {
      fail(type.line, "nodes nested deeper than " + std::to_string(vrml_max_nesting) + " levels");
    }
    const VrmlToken open = lexer_.next();
    if (open.kind != VrmlTokenKind::open_brace) {
      fail(open.line, "expected '{' after node type '" + std::string(type.text) + "', found " + describe(open));
    }
    auto node = std::make_shared<VrmlNode>();
    node->type = type.text;
    node->def_name = def_name;
    node->line = type.line;
    while (true) {
      const VrmlToken token = lexer_.next();
      if (token.kind == VrmlTokenKind::close_brace) break;
      if (token.kind == VrmlTokenKind::end) {
        fail(type.line, "node " + std::string(type.text) + " opened here is never closed (end of file reached, expected '}')");
      }
      if (token.kind != VrmlTokenKind::word) {
        fail(token.line, "expected a field name or '}' in " + std::string(type.text) + ", found " + describe(token));
      }
      if (skip_declaration(token)) continue;
      VrmlToken field_name = token;
      // Script interface (§6.40): eventIn/eventOut type name; field type name value.
      if (token.text == "eventIn" || token.text == "eventOut") {
        expect_word("a field type");
        expect_word("an event name");
        continue;
      }
      if (token.text == "field" || token.text == "exposedField") {
        expect_word("a field type");
        field_name = expect_word("a field name");
      }
      node->fields.push_back(parse_value(field_name, depth));
    }
    return node;
  }

  // Consumes the next token into `field` if it is a number, TRUE/FALSE or a
  // string; false (nothing consumed) otherwise.
  bool take_scalar(VrmlField& field) {
    const VrmlToken& next = lexer_.peek();
    if (next.kind == VrmlTokenKind::string) {
      field.strings.push_back(unescape_vrml_string(lexer_.next().text));
      return true;
    }
    if (next.kind != VrmlTokenKind::word) return false;
    double number = 0.0;
    if (parse_vrml_number(next.text, number)) {
      if (field.number_lines.empty() || field.number_lines.back().second != next.line) {
        field.number_lines.emplace_back(field.numbers.size(), next.line);
      }
      field.numbers.push_back(number);
      lexer_.next();
      return true;
    }
    if (next.text == "TRUE" || next.text == "FALSE") {
      field.words.push_back(lexer_.next().text);
      return true;
    }
    return false;
  }

  // Consumes a node statement (or a PROTO body's "IS name") into `field`.
  void take_node(VrmlField& field, std::size_t depth) {
    const VrmlToken word = lexer_.next();
    if (word.kind != VrmlTokenKind::word) {
      fail(word.line, "field '" + std::string(field.name) + "': expected a value, found " + describe(word));
    }
    if (word.text == "IS") {
      expect_word("an interface name after IS");
      return;
    }
    if (word.text != "NULL" && word.text != "USE" && word.text != "DEF" &&
        lexer_.peek().kind != VrmlTokenKind::open_brace) {
      fail(word.line, "field '" + std::string(field.name) + "': expected a value, found " + describe(word));
    }
    if (VrmlNodePtr node = parse_node_statement(word, depth + 1)) {
      field.nodes.push_back(std::move(node));
      field.node_sites.push_back({word.line, word.text == "USE"});
    }
  }

  // A field's value: "[ elements ]", a run of scalars, or one node.
  VrmlField parse_value(const VrmlToken& name, std::size_t depth) {
    VrmlField field;
    field.name = name.text;
    field.line = name.line;
    if (lexer_.peek().kind == VrmlTokenKind::open_bracket) {
      const VrmlToken open = lexer_.next();
      while (lexer_.peek().kind != VrmlTokenKind::close_bracket) {
        if (lexer_.peek().kind == VrmlTokenKind::end) {
          fail(open.line, "list of field '" + std::string(name.text) + "' opened here is never closed (expected ']')");
        }
        if (!take_scalar(field)) take_node(field, depth);
      }
      lexer_.next();
    } else if (take_scalar(field)) {
      while (take_scalar(field)) {
      }
    } else {
      take_node(field, depth);
    }
    return field;
  }

  VrmlLexer lexer_;
  std::map<std::string_view, VrmlNodePtr, std::less<>> defs_;
};

}  // namespace

std::vector<VrmlNodePtr> parse_vrml_scene(std::string_view text, const std::string& name,
                                          std::vector<VrmlField::NodeSite>* root_sites) {
  std::string_view body = text;
  if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);  // UTF-8 byte order mark
  if (body.substr(0, 10) == "#VRML V1.0") {
    throw ParseError(name, 1, "VRML 1.0 is not supported: expected a VRML97 file ('#VRML V2.0 utf8')");
  }
  if (body.substr(0, 10) != "#VRML V2.0") {
    throw ParseError(name, 1, "expected the VRML97 header '#VRML V2.0 utf8' on the first line");
  }
  return SceneParser(body, name).parse(root_sites);
}

}  // namespace vakhum
