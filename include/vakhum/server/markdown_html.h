#pragma once
// Markdown as HTML for the website's DOC pages (guide chapter I: the DOC
// section), with cmark-gfm (GitHub Flavored Markdown: tables, strikethrough,
// autolinks). Raw HTML in the markdown is not passed through (cmark's safe
// default: "<!-- raw HTML omitted -->"), nor are javascript:, vbscript:,
// file: and data: links (other than images), so a tree's DOC file cannot
// script the page it is shown on.

#include <string>
#include <string_view>

namespace vakhum::server {

/// The HTML of `markdown` (a fragment: no <html> or <body>).
std::string markdown_html(std::string_view markdown);

/// The text of the first ATX heading ("# Title") of `markdown`, without
/// inline-code backticks, or empty.
std::string markdown_title(std::string_view markdown);

}  // namespace vakhum::server
