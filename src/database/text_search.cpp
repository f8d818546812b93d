// FTS5 tokens, tsvectors and queries for the PostgreSQL catalog (see text_search.h).
#include "vakhum/database/text_search.h"

#include <map>
#include <optional>

#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

bool token_byte(unsigned char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c >= 0x80;
}

// A bareword of the FTS5 query syntax: token bytes, '_' and U+001A.
bool bareword_byte(unsigned char c) { return token_byte(c) || c == '_' || c == 0x1a; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// A tsquery phrase: tokens in order, each maybe a prefix.
struct Phrase {
  std::vector<std::string> tokens;
  std::vector<bool> prefix;
};

// A translated expression; nullopt matches nothing.
using Expression = std::optional<std::string>;

class Translator {
 public:
  explicit Translator(std::string_view query) : query_(query) {}

  Expression translate() {
    Expression e = parse_or();
    skip_space();
    if (at_ < query_.size()) fail_near();
    return e;
  }

 private:
  Expression parse_or() {
    Expression left = parse_and();
    while (take_operator("OR")) {
      Expression right = parse_and();
      if (!left) left = right;
      else if (right) left = "(" + *left + " | " + *right + ")";
    }
    return left;
  }

  Expression parse_and() {
    Expression left = parse_not();
    while (take_operator("AND")) {
      Expression right = parse_not();
      left = (left && right) ? Expression("(" + *left + " & " + *right + ")") : std::nullopt;
    }
    return left;
  }

  Expression parse_not() {
    Expression left = parse_primary();
    while (take_operator("NOT")) {
      Expression right = parse_primary();
      if (left && right) left = "(" + *left + " & !" + *right + ")";
    }
    return left;
  }

  // "(" or ")" | one or more phrases (implicit AND).
  Expression parse_primary() {
    skip_space();
    if (at_ < query_.size() && query_[at_] == '(') {
      ++at_;
      Expression inner = parse_or();
      skip_space();
      if (at_ >= query_.size() || query_[at_] != ')') fail_near();
      ++at_;
      return inner;
    }
    if (!phrase_ahead()) fail_near();
    std::vector<std::string> phrases;
    bool any = false;
    while (phrase_ahead()) {
      const Phrase phrase = parse_phrase();
      any = true;
      if (!phrase.tokens.empty()) phrases.push_back(phrase_text(phrase));
    }
    if (!any || phrases.empty()) return std::nullopt;
    std::string out = phrases[0];
    for (std::size_t i = 1; i < phrases.size(); ++i) out = "(" + out + " & " + phrases[i] + ")";
    return out;
  }

  // item ("+" item)*, item = (bareword | string) ["*"]
  Phrase parse_phrase() {
    Phrase phrase;
    for (;;) {
      const std::string text = parse_item();
      const std::vector<std::string> tokens = search_tokens(text);
      skip_space();
      const bool star = at_ < query_.size() && query_[at_] == '*';
      if (star) ++at_;
      for (std::size_t i = 0; i < tokens.size(); ++i) {
        phrase.tokens.push_back(tokens[i]);
        phrase.prefix.push_back(star && i + 1 == tokens.size());
      }
      skip_space();
      if (at_ >= query_.size() || query_[at_] != '+') return phrase;
      ++at_;
      skip_space();
      if (!item_ahead()) fail_near();
    }
  }

  std::string parse_item() {
    skip_space();
    if (query_[at_] == '"') {
      std::string text;
      for (++at_;; ++at_) {
        if (at_ >= query_.size()) fail("unterminated string");
        if (query_[at_] == '"') {
          if (at_ + 1 < query_.size() && query_[at_ + 1] == '"') {
            text += '"';
            ++at_;
            continue;
          }
          ++at_;
          return text;
        }
        text += query_[at_];
      }
    }
    const std::size_t start = at_;
    while (at_ < query_.size() && bareword_byte(static_cast<unsigned char>(query_[at_]))) ++at_;
    return std::string(query_.substr(start, at_ - start));
  }

  static std::string phrase_text(const Phrase& phrase) {
    std::string out;
    for (std::size_t i = 0; i < phrase.tokens.size(); ++i) {
      out += (i ? " <-> '" : "'") + phrase.tokens[i] + "'" + (phrase.prefix[i] ? ":*" : "");
    }
    return out;
  }

  void skip_space() {
    while (at_ < query_.size() && (query_[at_] == ' ' || query_[at_] == '\t' || query_[at_] == '\n' ||
                                   query_[at_] == '\r' || query_[at_] == '\f' || query_[at_] == '\v')) {
      ++at_;
    }
  }

  std::string_view bareword_at(std::size_t at) const {
    std::size_t end = at;
    while (end < query_.size() && bareword_byte(static_cast<unsigned char>(query_[end]))) ++end;
    return query_.substr(at, end - at);
  }

  bool item_ahead() {
    skip_space();
    if (at_ >= query_.size()) return false;
    refuse_fts5_only();
    return query_[at_] == '"' || bareword_byte(static_cast<unsigned char>(query_[at_]));
  }

  // A phrase starts here: a string, or a bareword that is not an operator.
  bool phrase_ahead() {
    if (!item_ahead()) return false;
    if (query_[at_] == '"') return true;
    const std::string_view word = bareword_at(at_);
    return word != "AND" && word != "OR" && word != "NOT";
  }

  bool take_operator(std::string_view op) {
    skip_space();
    if (bareword_at(at_) != op) return false;
    at_ += op.size();
    return true;
  }

  // What FTS5 has and this translation does not take.
  void refuse_fts5_only() {
    const char c = query_[at_];
    const std::string_view word = bareword_at(at_);
    std::size_t after = at_ + word.size();
    while (after < query_.size() && query_[after] == ' ') ++after;
    const char next = after < query_.size() ? query_[after] : '\0';
    if (word == "NEAR" && next == '(') fail("NEAR(...) is SQLite FTS5 only");
    if ((!word.empty() && next == ':') || c == '-' || c == '{') fail("column filters (path:...) are SQLite FTS5 only");
    if (c == '^') fail("^ (a phrase at a column's start) is SQLite FTS5 only");
  }

  [[noreturn]] void fail_near() {
    if (at_ < query_.size()) refuse_fts5_only();
    fail("syntax error near \"" + std::string(at_ < query_.size() ? bareword_or_char() : "") + "\"");
  }

  std::string bareword_or_char() const {
    const std::string_view word = bareword_at(at_);
    return word.empty() ? std::string(1, query_[at_]) : std::string(word);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("full-text query '" + std::string(query_) + "': " + what);
  }

  std::string_view query_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<std::string> search_tokens(std::string_view text) {
  std::vector<std::string> tokens;
  std::string token;
  for (const char c : text) {
    if (token_byte(static_cast<unsigned char>(c))) {
      token += lower(c);
    } else if (!token.empty()) {
      tokens.push_back(std::move(token));
      token.clear();
    }
  }
  if (!token.empty()) tokens.push_back(std::move(token));
  return tokens;
}

std::string search_vector(std::string_view path, std::string_view words) {
  std::map<std::string, std::vector<std::size_t>> positions;
  std::size_t position = 0;
  for (const std::string& token : search_tokens(path)) positions[token].push_back(++position);
  ++position;  // the gap between the columns
  for (const std::string& token : search_tokens(words)) positions[token].push_back(++position);
  std::string out;
  for (const auto& [token, at] : positions) {
    out += out.empty() ? "'" : " '";
    out += token + "':";
    for (std::size_t i = 0; i < at.size(); ++i) {
      if (i > 0) out += ',';
      out += std::to_string(at[i]);
    }
  }
  return out;
}

std::string tsquery_of_fts5(std::string_view query) { return Translator(query).translate().value_or(""); }

}  // namespace vakhum
