#pragma once
// The catalog's full-text search on PostgreSQL, made to answer as SQLite's
// FTS5 does (catalog.h's EntryFilter::text; docs/deployment.md says what
// differs). The SQLite catalog keeps FTS5 itself; the PostgreSQL catalog
// stores each entry's words as a tsvector built here and matches a tsquery
// translated here from the FTS5 query, so that neither depends on
// PostgreSQL's own parser and dictionaries.
//
// Sources: the SQLite FTS5 manual (https://sqlite.org/fts5.html: §3 the
// query syntax, §4.3.1 the unicode61 tokenizer) and the PostgreSQL manual
// (§8.11 tsvector and tsquery, §12 full-text search); the precedences below
// were checked against SQLite 3.40's FTS5 (tests/database/text_search.tests.cpp).

#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// The tokens of `text` as FTS5's default tokenizer (unicode61) makes them
/// for ASCII text: runs of ASCII letters and digits, lower-cased; anything
/// else (`_`, `-`, `.`, `/`, spaces) separates them. A byte of 0x80 and
/// above belongs to a token (UTF-8 letters stay whole; unlike unicode61,
/// they are neither case-folded nor stripped of diacritics, and non-ASCII
/// punctuation does not separate). "vakhum_subj006-025jump.pgd" ->
/// vakhum, subj006, 025jump, pgd.
std::vector<std::string> search_tokens(std::string_view text);

/// A PostgreSQL tsvector literal of an entry's path and words (FTS5's two
/// columns): each token at its position, the words starting two positions
/// after the path's last token so that no phrase spans the two.
std::string search_vector(std::string_view path, std::string_view words);

/// An FTS5 query as a PostgreSQL tsquery literal, with FTS5's meaning:
/// - a bareword (letters, digits, `_`, bytes >= 0x80) or a "quoted string"
///   ("" for a quote) is a phrase of its tokens: `femur_r` = "femur r";
///   `+` joins phrases into one; a `*` after one makes its last token a
///   prefix (`femu*` -> 'femu':*);
/// - adjacent phrases must all match (implicit AND, the tightest);
/// - NOT (binary: `a NOT b`), then AND, then OR (the loosest), all
///   left-associative, upper case only; parentheses group;
/// - an empty phrase (`""`, `_`) matches nothing, and is dropped from a
///   sequence of phrases.
/// Returns "" for a query that matches nothing. Throws InputError naming the
/// query for a syntax error, and for what only FTS5 has: NEAR, column
/// filters (`path:`, `-path:`, `{...}`) and `^`.
std::string tsquery_of_fts5(std::string_view query);

}  // namespace vakhum
