#pragma once
// The website's HTML pages (guide chapter I: "the VAKHUM website" with its
// DOC section and its DATA section of .zip archives), rendered on the server
// from the catalog (database/catalog.h); the previews are small ES modules
// (web/modules/) that the pages load and that fetch the JSON API
// (docs/api.md). Every text from the catalog, the tree or the URL is
// HTML-escaped. The pages and what each shows are in docs/website.md.
//
//   /                    home_page     the DOC section (the project's docs, the tree's DOC files),
//                                      the DATA section (its folders), the subjects, a search box
//   /subjects/{subject}  subject_page  what exists for the subject (CT datasets and sequences,
//                                      bones by resolution, FE levels, trials by task raw/smoothed
//                                      and registered, simulations, landmark files), its licence
//                                      and how to cite it, its skeleton, and a filtered listing
//   /search              search_page   the filtered listing over the whole tree
//   /entries/{id}        entry_page    one entry: its facts and figures, download, its preview
//   /docs/{name}         doc_page      a markdown document rendered (server/markdown_html.h)

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "vakhum/database/catalog.h"
#include "vakhum/database/catalog_entry.h"

namespace vakhum::server {

/// The keys of a listing's filter form, in the order it shows them; the
/// same names as /api/entries' query parameters (routes.h entry_filter
/// turns the query into the catalog's filter).
inline constexpr std::string_view listing_keys[] = {"subject", "section", "kind", "bone", "side",
                                                    "resolution", "level", "task"};

/// A filtered listing: the entries that passed, with the filter's values as
/// the URL gave them (listing_keys and "q", the full-text search).
struct Listing {
  std::vector<CatalogEntry> entries;
  std::map<std::string, std::string> query;
  /// What each filter may choose from: the values of the unfiltered set, by key.
  std::map<std::string, std::vector<std::string>> choices;
  std::size_t limit = 500;  ///< at most this many rows are shown (the count says how many passed)
};

/// The filter's choices of a set of entries: every value each listing key takes.
std::map<std::string, std::vector<std::string>> listing_choices(const std::vector<CatalogEntry>& entries);

/// A project document (docs/NAME.md) as the home page links it.
struct DocLink {
  std::string name;   ///< "pgd-format"
  std::string title;  ///< its first heading, or empty
};

struct HomeView {
  std::vector<DocLink> project_docs;      ///< the project's documentation
  std::vector<CatalogEntry> doc_entries;  ///< the tree's DOC section
  std::map<std::string, std::size_t> subjects;  ///< with their entry counts
  std::vector<Catalog::KindCount> kind_counts;  ///< the DATA section's folders
};
std::string home_page(const HomeView& view);

struct SubjectView {
  std::string subject;                ///< "subject901"
  std::vector<CatalogEntry> entries;  ///< every entry of the subject
  Listing listing;                    ///< the listing under the filter of the URL
  /// The tree's DOC/dataset_description.json (BIDS-shaped: Name, License,
  /// Authors, HowToAcknowledge, ReferencesAndLinks, DatasetDOI); null when
  /// the tree has none.
  nlohmann::json description;
};
std::string subject_page(const SubjectView& view);

std::string search_page(const Listing& listing);

struct EntryView {
  CatalogEntry entry;
  /// The same subject's entries the preview may switch to or draw with:
  /// the other FE levels of the same bone, the raw/smoothed twin of a trial.
  std::vector<CatalogEntry> related;
  /// A DOC entry's text rendered (markdown, else preformatted), or empty.
  std::string document_html;
};
std::string entry_page(const EntryView& view);

/// A rendered markdown document: `body_html` is trusted (markdown_html's output).
std::string doc_page(std::string_view title, std::string_view body_html);

/// A page saying what went wrong: "404 Not Found", with `message` escaped.
std::string error_page(int status, std::string_view reason, std::string_view message);

/// "1.2 MB", "532 kB", "950 B" (SI units, as browsers show sizes).
std::string size_text(std::uint64_t bytes);

}  // namespace vakhum::server
