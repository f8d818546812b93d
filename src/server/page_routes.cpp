// The website's HTML pages (server/site_pages.h), served from the catalog:
// the route handlers gather what each page shows and render it.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"
#include "vakhum/io/xml_text.h"
#include "vakhum/server/markdown_html.h"
#include "vakhum/server/routes.h"
#include "vakhum/server/site_pages.h"

namespace vakhum::server {
namespace {

namespace fs = std::filesystem;

/// A tree DOC file larger than this is offered for download, not shown.
constexpr std::size_t max_shown_document = std::size_t{4} << 20;

Response html_response(std::string html, unsigned status = 200) {
  Response response;
  response.status = status;
  response.content_type = "text/html; charset=utf-8";
  response.body = std::move(html);
  response.compressible = true;
  if (status == 200) response.etag = sha256_hex(response.body);  // the catalog may change: revalidated
  response.headers.emplace_back("Cache-Control", "no-cache");
  return response;
}

Response page_not_found(const std::string& what) {
  return html_response(error_page(404, "Not Found", "There is no " + what + " here."), 404);
}

/// docs/*.md of the site's docs folder, by name; the URL's name is only
/// compared with this list, never joined to a path.
std::map<std::string, fs::path> project_doc_files(const Site& site) {
  std::map<std::string, fs::path> docs;
  std::error_code error;
  for (fs::directory_iterator it(site.options().docs, error), end; !error && it != end; it.increment(error)) {
    if (it->path().extension() == ".md" && it->is_regular_file(error)) docs[it->path().stem().string()] = it->path();
  }
  return docs;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The first heading of a markdown file, from its first 4 kB.
std::string doc_title(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return markdown_title(head);
}

/// The tree's DOC/dataset_description.json, parsed; null when absent or not JSON.
nlohmann::json dataset_description(Site& site) {
  const auto entry = site.catalog().entry("DOC/dataset_description.json");
  if (!entry) return nullptr;
  const auto bytes = site.file_bytes(*entry);
  if (!bytes) return nullptr;
  nlohmann::json parsed = nlohmann::json::parse(bytes->bytes, nullptr, false);
  return parsed.is_discarded() ? nlohmann::json(nullptr) : parsed;
}

Listing listing_of(Site& site, const Request& request, const std::vector<CatalogEntry>& unfiltered) {
  Listing listing;
  listing.entries = site.catalog().entries(entry_filter(request));
  for (const auto& [key, value] : request.query) {
    if (!value.empty()) listing.query[key] = value;
  }
  listing.choices = listing_choices(unfiltered);
  return listing;
}

/// A DOC entry's text as HTML: markdown rendered, other text preformatted.
std::string document_html(Site& site, const CatalogEntry& entry) {
  if (entry.kind != "doc" || entry.format != "text" || entry.bytes > max_shown_document) return {};
  const auto bytes = site.file_bytes(entry);
  if (!bytes) return {};
  if (entry.path.ends_with(".md") || entry.path.ends_with(".markdown")) return markdown_html(bytes->bytes);
  return "<pre>" + xml_escaped(bytes->bytes) + "</pre>\n";
}

/// What an entry's preview may switch to: the same bone's FE meshes, a trial's raw/smoothed twin.
std::vector<CatalogEntry> related_entries(Site& site, const CatalogEntry& entry) {
  if (!entry.facts.subject) return {};
  EntryFilter filter;
  filter.subject = entry.facts.subject;
  filter.kind = entry.kind;
  if (entry.kind == "fe") {
    filter.bone = entry.facts.bone;
    filter.side = entry.facts.side;
    return site.catalog().entries(filter);
  }
  if (entry.kind == "pgd") {
    std::vector<CatalogEntry> twins;
    const std::string name = entry.path.substr(entry.path.find_last_of('/') + 1);
    for (CatalogEntry& e : site.catalog().entries(filter)) {
      if (e.id != entry.id && e.facts.registered_to == entry.facts.registered_to &&
          e.path.substr(e.path.find_last_of('/') + 1) == name) {
        twins.push_back(std::move(e));
      }
    }
    return twins;
  }
  return {};
}

}  // namespace

Response page_home(Site& site, const Request&, const Captures&) {
  HomeView view;
  for (const auto& [name, file] : project_doc_files(site)) view.project_docs.push_back({name, doc_title(file)});
  EntryFilter doc;
  doc.section = "doc";
  view.doc_entries = site.catalog().entries(doc);
  view.subjects = site.catalog().subjects();
  view.kind_counts = site.catalog().kind_counts();
  return html_response(home_page(view));
}

Response page_subject(Site& site, const Request& request, const Captures& captures) {
  EntryFilter filter;
  filter.subject = captures[0];
  SubjectView view;
  try {
    view.entries = site.catalog().entries(normalised_filter(filter));
  } catch (const InputError&) {  // not a subject's name
  }
  if (view.entries.empty()) return page_not_found("subject " + captures[0]);
  view.subject = *view.entries.front().facts.subject;
  Request narrowed = request;
  narrowed.query["subject"] = view.subject;
  view.listing = listing_of(site, narrowed, view.entries);
  view.listing.query.erase("subject");
  view.description = dataset_description(site);
  return html_response(subject_page(view));
}

Response page_search(Site& site, const Request& request, const Captures&) {
  return html_response(search_page(listing_of(site, request, site.catalog().entries())));
}

Response page_entry(Site& site, const Request&, const Captures& captures) {
  const auto entry = site.entry(captures[0]);
  if (!entry) return page_not_found("entry " + captures[0]);
  return html_response(
      entry_page({.entry = *entry, .related = related_entries(site, *entry), .document_html = document_html(site, *entry)}));
}

Response page_doc(Site& site, const Request&, const Captures& captures) {
  std::string name = captures[0];
  if (name.ends_with(".md")) name.resize(name.size() - 3);
  const auto docs = project_doc_files(site);
  const auto file = docs.find(name);
  if (file == docs.end()) return page_not_found("document " + captures[0]);
  const std::string markdown = read_text(file->second);
  const std::string title = markdown_title(markdown);
  return html_response(doc_page(title.empty() ? name : title, markdown_html(markdown)));
}

}  // namespace vakhum::server
