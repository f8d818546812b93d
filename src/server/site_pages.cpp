// The website's HTML pages (server/site_pages.h; docs/website.md).
#include "vakhum/server/site_pages.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <set>
#include <tuple>

#include "vakhum/io/xml_text.h"

namespace vakhum::server {
namespace {

using json = nlohmann::json;

std::string esc(std::string_view text) { return xml_escaped(text); }

/// A URL query value or path segment, percent-encoded (RFC 3986 unreserved kept).
std::string url_encoded(std::string_view text) {
  static const char hex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
        c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

/// The import map of the vendored packages (web/node_modules, served as /vendor/).
constexpr std::string_view import_map =
    R"({"imports":{"three":"/vendor/three/build/three.module.js","three/addons/":"/vendor/three/examples/jsm/",)"
    R"("uplot":"/vendor/uplot/dist/uPlot.esm.js"}})";

/// The whole page around `body`; `modules` are web/modules/ files the page runs.
std::string layout(std::string_view title, std::string_view body, const std::vector<std::string>& modules = {},
                   std::string_view query = {}) {
  std::string html;
  html.reserve(body.size() + 2048);
  html += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>";
  html += esc(title);
  html += " · VAKHUM</title>\n<link rel=\"icon\" href=\"data:,\">\n"
          "<link rel=\"stylesheet\" href=\"/static/style.css\">\n";
  if (!modules.empty()) {
    html += "<link rel=\"stylesheet\" href=\"/vendor/uplot/dist/uPlot.min.css\">\n<script type=\"importmap\">";
    html += import_map;
    html += "</script>\n";
  }
  html += "</head>\n<body>\n<header class=\"site\"><a class=\"brand\" href=\"/\">VAKHUM</a>"
          "<nav><a href=\"/#doc\">DOC</a><a href=\"/#data\">DATA</a><a href=\"/search\">Search</a></nav>"
          "<form class=\"search\" action=\"/search\" method=\"get\" role=\"search\">"
          "<input type=\"search\" name=\"q\" placeholder=\"Search names and facts\" aria-label=\"Search\" value=\"";
  html += esc(query);
  html += "\"></form></header>\n<main>\n";
  html += body;
  html += "</main>\n<footer>vakhum serve: the VAKHUM repository, read-only. Guide: <em>How to use the VAKHUM "
          "database?</em> (2002).</footer>\n";
  for (const std::string& module : modules) {
    html += "<script type=\"module\" src=\"/static/modules/" + esc(module) + "\"></script>\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

std::string entry_href(const CatalogEntry& entry) { return "/entries/" + std::to_string(entry.id); }
std::string file_href(const CatalogEntry& entry) { return "/api/entries/" + std::to_string(entry.id) + "/file"; }
std::string subject_href(std::string_view subject) { return "/subjects/" + url_encoded(subject); }

std::string link(std::string_view href, std::string_view text, std::string_view attributes = {}) {
  std::string html = "<a href=\"" + esc(href) + "\"";
  if (!attributes.empty()) html += " " + std::string(attributes);
  return html + ">" + esc(text) + "</a>";
}

/// The last path component: "femur_r.stl" of "DATA/.../x.zip/femur_r.stl".
std::string file_name(std::string_view path) {
  const std::size_t slash = path.rfind('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

std::string download_zip_href(const std::vector<std::int64_t>& ids) {
  std::string href = "/api/download.zip?ids=";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) href += ',';
    href += std::to_string(ids[i]);
  }
  return href;
}

/// The facts of an entry in a few words: "femur right full", "walking, smoothed, registered to subject902".
std::string facts_text(const CatalogEntry& entry) {
  const NameFacts& f = entry.facts;
  std::vector<std::string> words;
  if (f.bone) words.push_back(f.table2_bone ? *f.table2_bone : *f.bone);
  else if (f.table2_bone) words.push_back(*f.table2_bone);
  if (f.side) words.push_back(*f.side);
  if (f.resolution) words.push_back(*f.resolution);
  if (f.level) words.push_back("level " + std::to_string(*f.level));
  if (f.dataset) words.push_back("dataset " + std::to_string(*f.dataset));
  if (f.sequence) words.push_back("sequence " + std::to_string(*f.sequence));
  if (f.task) words.push_back(*f.task + (f.direction ? " " + *f.direction : ""));
  if (f.trial) words.push_back("trial " + std::to_string(*f.trial));
  if (f.simulation) words.push_back(*f.simulation);
  if (f.smoothed) words.push_back(*f.smoothed ? "smoothed" : "raw");
  if (f.registered_to) words.push_back("registered to " + *f.registered_to);
  if (f.role && *f.role != entry.kind) words.push_back(*f.role);
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

/// The value of a listing key for an entry, as the filter spells it, if any.
std::optional<std::string> key_value(const CatalogEntry& entry, std::string_view key) {
  const NameFacts& f = entry.facts;
  if (key == "section") return f.section;
  if (key == "subject") return f.subject;
  if (key == "kind") return entry.kind;
  if (key == "bone") return f.bone;
  if (key == "side") return f.side;
  if (key == "resolution") return f.resolution;
  if (key == "level") return f.level ? std::optional(std::to_string(*f.level)) : std::nullopt;
  if (key == "task") return f.task;
  return std::nullopt;
}

/// A JSON figure as text: strings bare, numbers as JSON prints them, arrays and objects compact.
std::string figure_text(const json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

std::string figures_table(const json& figures) {
  if (!figures.is_object() || figures.empty()) return {};
  std::string html = "<table class=\"figures\"><tbody>\n";
  for (const auto& [key, value] : figures.items()) {
    html += "<tr><th>" + esc(key) + "</th><td>" + esc(figure_text(value)) + "</td></tr>\n";
  }
  return html + "</tbody></table>\n";
}

// ---- listing ---------------------------------------------------------------

std::string listing_html(const Listing& listing, std::string_view action) {
  std::string html = "<section id=\"listing\" class=\"listing\">\n<h2>Files</h2>\n";
  html += "<form class=\"filters\" method=\"get\" action=\"" + esc(action) + "\">\n";
  for (std::string_view key : listing_keys) {
    const auto chosen = listing.query.find(std::string(key));
    const std::string value = chosen == listing.query.end() ? "" : chosen->second;
    const auto choices = listing.choices.find(std::string(key));
    const std::size_t count = choices == listing.choices.end() ? 0 : choices->second.size();
    if (count < 2 && value.empty()) continue;  // nothing to choose between
    html += "<label>" + esc(key) + " <select name=\"" + esc(key) + "\"><option value=\"\">any</option>";
    bool listed = false;
    if (choices != listing.choices.end()) {
      for (const std::string& choice : choices->second) {
        listed = listed || choice == value;
        html += "<option" + std::string(choice == value ? " selected" : "") + " value=\"" + esc(choice) + "\">" +
                esc(choice) + "</option>";
      }
    }
    if (!listed && !value.empty()) html += "<option selected value=\"" + esc(value) + "\">" + esc(value) + "</option>";
    html += "</select></label>\n";
  }
  const auto q = listing.query.find("q");
  html += "<label>search <input type=\"search\" name=\"q\" placeholder=\"jump, femur_r, level3\" value=\"" +
          esc(q == listing.query.end() ? "" : q->second) + "\"></label>\n";
  html += "<button type=\"submit\">Filter</button> " + link(action, "Clear") + "\n</form>\n";

  const std::size_t shown = std::min(listing.entries.size(), listing.limit);
  std::uint64_t total = 0;
  for (const CatalogEntry& e : listing.entries) total += e.bytes;
  html += "<p class=\"count\"><span id=\"entry-count\">" + std::to_string(listing.entries.size()) + "</span> " +
          (listing.entries.size() == 1 ? "entry" : "entries") + ", " + size_text(total);
  if (shown < listing.entries.size()) {
    html += "; the first " + std::to_string(shown) + " are shown: narrow the list with the filters";
  }
  html += ".</p>\n";
  if (shown == 0) return html + "</section>\n";
  html += "<p class=\"subset\"><button type=\"button\" id=\"download-selected\" disabled>Download the selected "
          "(.zip)</button> <span id=\"selected-count\">0 selected</span></p>\n";
  html += "<table class=\"entries\"><thead><tr><th><input type=\"checkbox\" id=\"select-all\" aria-label=\"Select "
          "all\"></th><th>File</th><th>Kind</th><th>Format</th><th>Facts</th><th class=\"n\">Size</th>"
          "<th>SHA-256</th><th></th></tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < shown; ++i) {
    const CatalogEntry& e = listing.entries[i];
    const std::string id = std::to_string(e.id);
    html += "<tr data-id=\"" + id + "\"><td><input type=\"checkbox\" class=\"pick\" value=\"" + id +
            "\" aria-label=\"Select\"></td><td class=\"path\">" + link(entry_href(e), e.path) + "</td><td>" +
            esc(e.kind) + "</td><td>" + esc(e.format) + "</td><td>" + esc(facts_text(e)) + "</td><td class=\"n\">" +
            size_text(e.bytes) + "</td><td><code class=\"sha\" title=\"" + esc(e.sha256) + "\">" +
            esc(e.sha256.substr(0, 12)) + "</code></td><td>" +
            link(file_href(e), "Download", "class=\"button\" download") + "</td></tr>\n";
  }
  return html + "</tbody></table>\n</section>\n";
}

// ---- subject page ----------------------------------------------------------

std::string description_html(const json& d) {
  std::string html = "<section id=\"licence\" class=\"licence\">\n<h2>Licence and how to cite</h2>\n";
  if (!d.is_object()) {
    return html + "<p>The tree has no <code>DOC/dataset_description.json</code>: ask its authors for the "
                  "licence.</p>\n</section>\n";
  }
  const auto text = [&](const char* key) -> std::string {
    const auto it = d.find(key);
    return it == d.end() || it->is_null() ? "" : figure_text(*it);
  };
  const auto list = [&](const char* key) {
    std::vector<std::string> items;
    const auto it = d.find(key);
    if (it == d.end()) return items;
    if (it->is_array()) {
      for (const json& v : *it) items.push_back(figure_text(v));
    } else if (!it->is_null()) {
      items.push_back(figure_text(*it));
    }
    return items;
  };
  html += "<dl>\n";
  if (const std::string name = text("Name"); !name.empty()) html += "<dt>Dataset</dt><dd>" + esc(name) + "</dd>\n";
  const std::string licence = text("License");
  html += "<dt>Licence</dt><dd class=\"license\">" + esc(licence.empty() ? "not stated" : licence) + "</dd>\n";
  if (const auto authors = list("Authors"); !authors.empty()) {
    std::string joined;
    for (const std::string& a : authors) joined += (joined.empty() ? "" : "; ") + a;
    html += "<dt>Authors</dt><dd>" + esc(joined) + "</dd>\n";
  }
  if (const std::string how = text("HowToAcknowledge"); !how.empty()) {
    html += "<dt>How to cite</dt><dd class=\"cite\">" + esc(how) + "</dd>\n";
  }
  if (const std::string doi = text("DatasetDOI"); !doi.empty()) {
    const std::string href = doi.starts_with("doi:") ? "https://doi.org/" + doi.substr(4)
                             : doi.starts_with("http") ? doi
                                                       : "https://doi.org/" + doi;
    html += "<dt>DOI</dt><dd>" + link(href, doi) + "</dd>\n";
  }
  if (const auto refs = list("ReferencesAndLinks"); !refs.empty()) {
    html += "<dt>References</dt><dd><ul>";
    for (const std::string& r : refs) {
      html += "<li>" + (r.starts_with("http://") || r.starts_with("https://") ? link(r, r) : esc(r)) + "</li>";
    }
    html += "</ul></dd>\n";
  }
  return html + "</dl>\n</section>\n";
}

std::vector<const CatalogEntry*> of_kind(const std::vector<CatalogEntry>& entries, std::string_view kind) {
  std::vector<const CatalogEntry*> out;
  for (const CatalogEntry& e : entries) {
    if (e.kind == kind) out.push_back(&e);
  }
  return out;
}

std::string bone_label(const CatalogEntry& e) {
  std::string label = e.facts.table2_bone ? *e.facts.table2_bone : e.facts.bone.value_or("(bone not named)");
  if (e.facts.side) label += ", " + *e.facts.side;
  return label;
}

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

std::string ct_html(const std::vector<CatalogEntry>& entries) {
  struct Sequence {
    std::vector<const CatalogEntry*> slices;
    std::uint64_t bytes = 0;
  };
  std::map<std::pair<int, int>, Sequence> sequences;
  for (const CatalogEntry* e : of_kind(entries, "ct")) {
    Sequence& s = sequences[{e->facts.dataset.value_or(0), e->facts.sequence.value_or(0)}];
    s.slices.push_back(e);
    s.bytes += e->bytes;
  }
  std::string html = "<section id=\"ct\"><h3>CT datasets and sequences</h3>\n";
  if (sequences.empty()) return html + "<p class=\"none\">No CT data.</p></section>\n";
  html += "<table><thead><tr><th>Dataset</th><th>Sequence</th><th class=\"n\">Slices</th><th>Matrix</th>"
          "<th>Pixel (mm)</th><th>Thickness (mm)</th><th class=\"n\">Size</th><th></th></tr></thead><tbody>\n";
  for (const auto& [key, s] : sequences) {
    const CatalogEntry& first = **std::min_element(s.slices.begin(), s.slices.end(), [](auto* a, auto* b) {
      return std::tuple(a->figures.value("instance_number", 0), a->path) <
             std::tuple(b->figures.value("instance_number", 0), b->path);
    });
    const json& f = first.figures;
    const std::string dataset = key.first == 1   ? "1 (upper, D_up)"
                                : key.first == 2 ? "2 (lower, D_low)"
                                : key.first == 0 ? "?"
                                                 : std::to_string(key.first);
    std::vector<std::int64_t> ids;
    for (const CatalogEntry* e : s.slices) ids.push_back(e->id);
    html += "<tr><td>" + esc(dataset) + "</td><td>" + (key.second ? std::to_string(key.second) : "?") +
            "</td><td class=\"n\">" + std::to_string(s.slices.size()) + "</td><td>" +
            esc(f.contains("size") ? figure_text(f["size"]) : "") + "</td><td>" +
            esc(f.contains("pixel_spacing") ? figure_text(f["pixel_spacing"]) : "") + "</td><td>" +
            esc(f.contains("thickness") ? figure_text(f["thickness"]) : "") + "</td><td class=\"n\">" +
            size_text(s.bytes) + "</td><td>" + link(entry_href(first), "Slice viewer") + " · " +
            link(download_zip_href(ids), "Download (.zip)") + "</td></tr>\n";
  }
  return html + "</tbody></table></section>\n";
}

/// Rows (bone and side) against columns (resolutions or levels), each cell the formats' links.
template <class Column>
std::string grid_html(const std::vector<const CatalogEntry*>& entries, const std::vector<Column>& columns,
                      const std::vector<std::string>& headers, std::optional<Column> (*column_of)(const CatalogEntry&)) {
  std::map<std::string, std::map<Column, std::vector<const CatalogEntry*>>> rows;
  for (const CatalogEntry* e : entries) {
    if (const std::optional<Column> c = column_of(*e)) rows[bone_label(*e)][*c].push_back(e);
  }
  std::string html = "<table class=\"grid\"><thead><tr><th>Bone</th>";
  for (const std::string& h : headers) html += "<th>" + esc(h) + "</th>";
  html += "</tr></thead><tbody>\n";
  for (const auto& [bone, cells] : rows) {
    html += "<tr><th>" + esc(bone) + "</th>";
    for (const Column& c : columns) {
      html += "<td>";
      const auto cell = cells.find(c);
      if (cell != cells.end()) {
        // A folder inside the archive names a variant: "NASTRAN (registered)".
        const auto variant = [](const CatalogEntry& e) {
          const std::size_t archive = e.path.find(".zip/");
          const std::size_t name = e.path.rfind('/');
          if (archive == std::string::npos || name <= archive + 4) return std::string();
          std::string folder = e.path.substr(archive + 5, name - archive - 5);
          std::replace(folder.begin(), folder.end(), '_', ' ');
          return folder;
        };
        std::vector<const CatalogEntry*> sorted = cell->second;
        std::sort(sorted.begin(), sorted.end(), [&](auto* a, auto* b) {
          return std::pair(variant(*a), a->format) < std::pair(variant(*b), b->format);
        });
        for (std::size_t i = 0; i < sorted.size(); ++i) {
          if (i) html += ' ';
          const CatalogEntry& e = *sorted[i];
          const std::string folder = variant(e);
          const std::string text =
              upper(e.format.empty() ? "file" : e.format) + (folder.empty() ? "" : " (" + folder + ")");
          html += link(entry_href(e), text, "title=\"" + esc(e.path) + "\"");
        }
      }
      html += "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</tbody></table>\n";
}

std::optional<std::string> resolution_of(const CatalogEntry& e) { return e.facts.resolution.value_or("unknown"); }
std::optional<int> level_of(const CatalogEntry& e) { return e.facts.level.value_or(0); }

std::string bones_html(const std::vector<CatalogEntry>& entries) {
  const auto meshes = of_kind(entries, "mesh");
  std::string html = "<section id=\"bones\"><h3>Bones by resolution</h3>\n";
  if (meshes.empty()) return html + "<p class=\"none\">No bone models.</p></section>\n";
  std::vector<std::string> columns = {"full", "medium", "small"};
  std::vector<std::string> headers = {"Full", "Medium", "Small"};
  if (std::any_of(meshes.begin(), meshes.end(), [](auto* e) { return !e->facts.resolution; })) {
    columns.push_back("unknown");
    headers.push_back("Resolution not named");
  }
  return html + grid_html<std::string>(meshes, columns, headers, &resolution_of) + "</section>\n";
}

std::string fe_html(const std::vector<CatalogEntry>& entries) {
  const auto meshes = of_kind(entries, "fe");
  std::string html = "<section id=\"fe\"><h3>FE meshes by level</h3>\n";
  if (meshes.empty()) return html + "<p class=\"none\">No FE meshes.</p></section>\n";
  std::set<int> present;
  for (const CatalogEntry* e : meshes) present.insert(e->facts.level.value_or(0));
  std::vector<int> columns;
  std::vector<std::string> headers;
  for (int level = 1; level <= 6; ++level) {
    columns.push_back(level);
    headers.push_back("Level " + std::to_string(level));
  }
  if (present.count(0)) {
    columns.push_back(0);
    headers.push_back("Level not named");
  }
  return html + grid_html<int>(meshes, columns, headers, &level_of) + "</section>\n";
}

std::string trials_html(const std::vector<CatalogEntry>& entries) {
  const auto trials = of_kind(entries, "pgd");
  std::string html = "<section id=\"trials\"><h3>Trials by task</h3>\n";
  if (trials.empty()) return html + "<p class=\"none\">No PGD trials.</p></section>\n";
  // One row per (task, direction, trial, registered_to); raw and smoothed side by side: a registered pair.
  using Key = std::tuple<std::string, std::string, int, std::string>;
  std::map<Key, std::pair<std::vector<const CatalogEntry*>, std::vector<const CatalogEntry*>>> rows;
  for (const CatalogEntry* e : trials) {
    const Key key{e->facts.task.value_or("(task not named)"), e->facts.direction.value_or(""), e->facts.trial.value_or(0),
                  e->facts.registered_to.value_or("")};
    auto& [raw, smoothed] = rows[key];
    (e->facts.smoothed.value_or(false) ? smoothed : raw).push_back(e);
  }
  html += "<table><thead><tr><th>Task</th><th>Trial</th><th>Kinematics of</th><th>Raw</th><th>Smoothed</th>"
          "</tr></thead><tbody>\n";
  const auto cell = [](const std::vector<const CatalogEntry*>& list) {
    std::string c;
    for (const CatalogEntry* e : list) {
      c += (c.empty() ? "" : "<br>") + link(entry_href(*e), file_name(e->path), "title=\"" + esc(e->path) + "\"");
    }
    return c.empty() ? std::string("–") : c;
  };
  for (const auto& [key, pair] : rows) {
    const auto& [task, direction, trial, registered] = key;
    html += "<tr><td>" + esc(task + (direction.empty() ? "" : " " + direction)) + "</td><td>" +
            (trial ? std::to_string(trial) : "") + "</td><td>" +
            esc(registered.empty() ? "in vivo" : "registered to " + registered) + "</td><td>" + cell(pair.first) +
            "</td><td>" + cell(pair.second) + "</td></tr>\n";
  }
  return html + "</tbody></table></section>\n";
}

std::string simple_table(std::string_view id, std::string_view title, const std::vector<const CatalogEntry*>& list,
                         std::string_view none) {
  std::string html = "<section id=\"" + esc(id) + "\"><h3>" + esc(title) + "</h3>\n";
  if (list.empty()) return html + "<p class=\"none\">" + esc(none) + "</p></section>\n";
  html += "<table><thead><tr><th>File</th><th>Kind</th><th>Facts</th><th class=\"n\">Size</th></tr></thead><tbody>\n";
  for (const CatalogEntry* e : list) {
    html += "<tr><td>" + link(entry_href(*e), file_name(e->path), "title=\"" + esc(e->path) + "\"") + "</td><td>" +
            esc(e->kind) + "</td><td>" + esc(facts_text(*e)) + "</td><td class=\"n\">" + size_text(e->bytes) +
            "</td></tr>\n";
  }
  return html + "</tbody></table></section>\n";
}

// ---- entry page ------------------------------------------------------------

std::string preview_html(const EntryView& view) {
  const CatalogEntry& e = view.entry;
  const std::string id = std::to_string(e.id);
  if (e.kind == "mesh") {
    return "<section class=\"preview\" id=\"preview\" data-view=\"mesh\" data-glb=\"/api/entries/" + id +
           "/preview.glb\">\n<div class=\"stage\"></div>\n<p class=\"controls\"><label><input type=\"checkbox\" "
           "id=\"wireframe\"> Wireframe</label> <button type=\"button\" id=\"reset-view\">Reset view</button> "
           "<span class=\"hint\">Drag to orbit, scroll to zoom.</span></p>\n</section>\n";
  }
  if (e.kind == "fe") {
    std::string html = "<section class=\"preview\" id=\"preview\" data-view=\"fe\" data-glb=\"/api/entries/" + id +
                       "/preview.glb\">\n<div class=\"stage\"><div class=\"colour-bar\" id=\"colour-bar\" "
                       "hidden></div></div>\n<p class=\"controls\"><label>Colour <select id=\"colour\">"
                       "<option value=\"E\">Young's modulus E</option><option value=\"material\">Material</option>"
                       "</select></label> <label><input type=\"checkbox\" id=\"wireframe\"> Wireframe</label>";
    // The other levels of the same bone in the same folder and format: the
    // registered meshes and those without materials (chapter IV) are
    // folders of their own.
    const auto folder = [](const std::string& path) { return path.substr(0, path.rfind('/') + 1); };
    std::vector<const CatalogEntry*> levels;
    for (const CatalogEntry& r : view.related) {
      if (r.kind == "fe" && r.format == e.format && r.facts.level && folder(r.path) == folder(e.path)) {
        levels.push_back(&r);
      }
    }
    if (e.facts.level && std::none_of(levels.begin(), levels.end(), [&](auto* r) { return r->id == e.id; })) {
      levels.push_back(&e);
    }
    std::sort(levels.begin(), levels.end(), [](auto* a, auto* b) { return *a->facts.level < *b->facts.level; });
    if (!levels.empty()) {
      html += " <span class=\"levels\" id=\"levels\">Level";
      for (const CatalogEntry* r : levels) {
        const std::string text = std::to_string(*r->facts.level);
        html += " " + (r->id == e.id ? "<strong aria-current=\"page\">" + text + "</strong>"
                                     : link(entry_href(*r), text, "class=\"level\""));
      }
      html += "</span>";
    }
    return html + "</p>\n</section>\n";
  }
  if (e.kind == "ct") {
    return "<section class=\"preview\" id=\"preview\" data-view=\"ct\" data-id=\"" + id +
           "\">\n<p class=\"controls\"><label>Plane <select id=\"plane\"><option value=\"axial\">axial</option>"
           "<option value=\"coronal\">coronal (frontal)</option><option value=\"sagittal\">sagittal</option>"
           "</select></label> <label>Position <input type=\"range\" id=\"position\"> <output id=\"position-mm\">"
           "</output> mm</label> <label>Window <select id=\"window\"><option value=\"bone\">bone</option>"
           "<option value=\"soft\">soft tissue</option><option value=\"lung\">lung</option></select></label> "
           "<label>Bone contour <select id=\"overlay\"><option value=\"\">none</option></select></label></p>\n"
           "<div class=\"slice\"><img id=\"slice\" alt=\"CT slice\"></div>\n</section>\n";
  }
  if (e.kind == "pgd") {
    std::string twin;
    for (const CatalogEntry& r : view.related) {
      if (r.kind == "pgd" && r.facts.smoothed != e.facts.smoothed) {
        twin = " · " + link(entry_href(r), r.facts.smoothed.value_or(false) ? "the smoothed trial" : "the raw trial");
      }
    }
    return "<section class=\"preview\" id=\"preview\" data-view=\"trial\" data-id=\"" + id + "\" data-rate=\"" +
           esc(e.figures.contains("rate_hz") ? figure_text(e.figures["rate_hz"]) : "") +
           "\">\n<div class=\"stage\"></div>\n<p class=\"controls\"><button type=\"button\" id=\"play\">Pause"
           "</button> <input type=\"range\" id=\"scrubber\" min=\"0\" max=\"1000\" value=\"0\" step=\"1\" "
           "aria-label=\"Time\"> <output id=\"time\">0.00 s</output> <label>Show <select id=\"style\">"
           "<option value=\"0\">segments</option><option value=\"1\">bones</option></select></label> "
           "<label><input type=\"checkbox\" id=\"smoothed\"> Smoothed (6 Hz)</label>" +
           twin + "</p>\n<h3>Joint angles (Grood &amp; Suntay)</h3>\n<div class=\"angles\" id=\"angles\"></div>\n"
           "</section>\n";
  }
  if (e.kind == "landmarks") {
    return "<section class=\"preview\" id=\"preview\" data-view=\"landmarks\" data-json=\"/api/entries/" + id +
           "/landmarks.json\">\n<div class=\"stage\"></div>\n<p class=\"controls\"><span class=\"hint\">Points: "
           "the landmarks; red, green, blue: the anatomical frames' x, y, z axes.</span></p>\n</section>\n";
  }
  if (!view.document_html.empty()) return "<section class=\"document\">\n" + view.document_html + "</section>\n";
  return {};
}

std::vector<std::string> preview_modules(const CatalogEntry& e) {
  if (e.kind == "mesh") return {"mesh_view.js"};
  if (e.kind == "fe") return {"fe_view.js"};
  if (e.kind == "ct") return {"ct_view.js"};
  if (e.kind == "pgd") return {"trial_view.js"};
  if (e.kind == "landmarks") return {"landmarks_view.js"};
  return {};
}

}  // namespace

std::string size_text(std::uint64_t bytes) {
  if (bytes < 1000) return std::to_string(bytes) + " B";
  static const char* units[] = {"kB", "MB", "GB", "TB"};
  double value = static_cast<double>(bytes) / 1000.0;
  std::size_t unit = 0;
  while (value >= 999.95 && unit + 1 < std::size(units)) {
    value /= 1000.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, value < 99.95 ? "%.1f %s" : "%.0f %s", value, units[unit]);
  return text;
}

std::map<std::string, std::vector<std::string>> listing_choices(const std::vector<CatalogEntry>& entries) {
  std::map<std::string, std::set<std::string>> values;
  for (const CatalogEntry& e : entries) {
    for (std::string_view key : listing_keys) {
      if (const auto v = key_value(e, key)) values[std::string(key)].insert(*v);
    }
  }
  std::map<std::string, std::vector<std::string>> choices;
  for (auto& [key, set] : values) {
    std::vector<std::string> list(set.begin(), set.end());
    if (key == "level") {
      std::sort(list.begin(), list.end(), [](const std::string& a, const std::string& b) {
        return std::stoi(a) < std::stoi(b);
      });
    }
    choices[key] = std::move(list);
  }
  return choices;
}

std::string home_page(const HomeView& view) {
  std::string body = "<h1>The VAKHUM database</h1>\n<p class=\"lead\">Virtual Animation of the Kinematics of the "
                     "Human: CT datasets, bone surface models, finite-element meshes, anatomical landmarks and gait "
                     "kinematics of the lower limb. Look at any file in the browser before downloading it.</p>\n";
  body += "<section id=\"doc\"><h2>DOC</h2>\n<h3>The project's documentation</h3>\n<ul class=\"docs\">\n";
  for (const DocLink& doc : view.project_docs) {
    body += "<li>" + link("/docs/" + url_encoded(doc.name), doc.title.empty() ? doc.name : doc.title) + "</li>\n";
  }
  body += "</ul>\n<h3>The tree's DOC section</h3>\n";
  if (view.doc_entries.empty()) {
    body += "<p class=\"none\">The tree has no DOC files.</p>\n";
  } else {
    body += "<ul class=\"docs\">\n";
    for (const CatalogEntry& e : view.doc_entries) {
      body += "<li>" + link(entry_href(e), e.path) + " <span class=\"size\">" + size_text(e.bytes) + "</span></li>\n";
    }
    body += "</ul>\n";
  }
  body += "</section>\n<section id=\"data\"><h2>DATA</h2>\n<h3>Subjects</h3>\n";
  if (view.subjects.empty()) {
    body += "<p class=\"none\">No subject in the catalog.</p>\n";
  } else {
    body += "<ul class=\"subjects\">\n";
    for (const auto& [subject, count] : view.subjects) {
      body += "<li>" + link(subject_href(subject), subject, "class=\"subject\"") + " <span class=\"count\">" +
              std::to_string(count) + " entries</span></li>\n";
    }
    body += "</ul>\n";
  }
  std::map<std::string, std::pair<std::size_t, std::string>> sections;
  for (const Catalog::KindCount& k : view.kind_counts) {
    if (k.section.empty() || k.section == "doc") continue;
    auto& [count, kinds] = sections[k.section];
    count += k.entries;
    kinds += (kinds.empty() ? "" : ", ") + k.kind + " " + std::to_string(k.entries);
  }
  body += "<h3>Folders</h3>\n<table class=\"sections\"><thead><tr><th>Folder</th><th class=\"n\">Entries</th>"
          "<th>Kinds</th></tr></thead><tbody>\n";
  for (const auto& [section, row] : sections) {
    body += "<tr><td>" + link("/search?section=" + url_encoded(section), section) + "</td><td class=\"n\">" +
            std::to_string(row.first) + "</td><td>" + esc(row.second) + "</td></tr>\n";
  }
  body += "</tbody></table>\n</section>\n";
  return layout("Home", body);
}

std::string subject_page(const SubjectView& view) {
  std::uint64_t bytes = 0;
  for (const CatalogEntry& e : view.entries) bytes += e.bytes;
  std::string body = "<p class=\"crumbs\">" + link("/", "Home") + " › " + esc(view.subject) + "</p>\n<h1>" +
                     esc(view.subject) + "</h1>\n<p class=\"lead\">" + std::to_string(view.entries.size()) +
                     " entries, " + size_text(bytes) + ".</p>\n";
  body += description_html(view.description);
  body += "<section id=\"exists\" class=\"exists\"><h2>What exists</h2>\n";
  body += ct_html(view.entries) + bones_html(view.entries) + fe_html(view.entries) + trials_html(view.entries);
  body += simple_table("simulations", "Simulations (H-Anim)", of_kind(view.entries, "simulation"), "No simulations.");
  std::vector<const CatalogEntry*> landmark_files;
  for (const CatalogEntry& e : view.entries) {
    if (e.kind == "landmarks" || e.kind == "alignment" || e.kind == "registration") landmark_files.push_back(&e);
  }
  body += simple_table("landmarks", "Landmarks, alignment, registration", landmark_files, "No landmark files.");
  body += "</section>\n";
  body += "<section class=\"preview\" id=\"skeleton\" data-view=\"skeleton\" data-glb=\"/api/subjects/" +
          esc(url_encoded(view.subject)) +
          "/skeleton.glb\">\n<h2>Skeleton</h2>\n<p>The full skeleton, the lower dataset's bones brought into the upper "
          "one's frame (chapter V).</p>\n<p class=\"controls\"><button type=\"button\" id=\"show-skeleton\">Show the "
          "skeleton</button></p>\n<div class=\"stage\" hidden></div>\n</section>\n";
  body += listing_html(view.listing, subject_href(view.subject) + "#listing");
  const auto q = view.listing.query.find("q");
  return layout(view.subject, body, {"listing.js", "skeleton_view.js"},
                q == view.listing.query.end() ? "" : q->second);
}

std::string search_page(const Listing& listing) {
  const auto q = listing.query.find("q");
  const std::string text = q == listing.query.end() ? "" : q->second;
  std::string body = "<p class=\"crumbs\">" + link("/", "Home") + " › Search</p>\n<h1>" +
                     (text.empty() ? std::string("The catalog") : "Search: " + esc(text)) + "</h1>\n";
  body += listing_html(listing, "/search");
  return layout(text.empty() ? "Search" : "Search: " + text, body, {"listing.js"}, text);
}

std::string entry_page(const EntryView& view) {
  const CatalogEntry& e = view.entry;
  std::string body = "<p class=\"crumbs\">" + link("/", "Home") + " › ";
  if (e.facts.subject) body += link(subject_href(*e.facts.subject), *e.facts.subject) + " › ";
  body += esc(file_name(e.path)) + "</p>\n<h1>" + esc(file_name(e.path)) + "</h1>\n<p class=\"path\"><code>" +
          esc(e.path) + "</code></p>\n";
  if (!e.problem.empty()) body += "<p class=\"problem\">" + esc(e.problem) + "</p>\n";
  body += "<p class=\"download\">" + link(file_href(e), "Download " + file_name(e.path), "class=\"button\" download") +
          " <span class=\"size\">" + size_text(e.bytes) + " (" + std::to_string(e.bytes) +
          " bytes)</span></p>\n<p class=\"sha\">SHA-256 <code id=\"sha256\">" + esc(e.sha256) + "</code></p>\n";
  body += preview_html(view);
  body += "<section class=\"facts\"><h2>Facts</h2>\n<table class=\"figures\"><tbody>\n";
  body += "<tr><th>kind</th><td>" + esc(e.kind) + "</td></tr>\n<tr><th>format</th><td>" +
          esc(e.format.empty() ? "unknown" : e.format) + "</td></tr>\n";
  const json facts = entry_json(e);
  for (const char* key : {"section", "subject", "registered_to", "bone", "table2_bone", "side", "resolution", "level",
                          "dataset", "sequence", "task", "direction", "trial", "smoothed", "simulation", "role",
                          "archive"}) {
    const auto it = facts.find(key);
    if (it != facts.end() && !it->is_null()) {
      body += "<tr><th>" + esc(key) + "</th><td>" + esc(figure_text(*it)) + "</td></tr>\n";
    }
  }
  body += "</tbody></table>\n";
  if (!e.figures.empty()) body += "<h2>Figures</h2>\n" + figures_table(e.figures);
  body += "<p>" + link("/api/entries/" + std::to_string(e.id), "This entry as JSON") + "</p>\n</section>\n";
  return layout(file_name(e.path), body, preview_modules(e));
}

std::string doc_page(std::string_view title, std::string_view body_html) {
  std::string body = "<p class=\"crumbs\">" + link("/", "Home") + " › " + link("/#doc", "DOC") + " › " + esc(title) +
                     "</p>\n<article class=\"document\">\n";
  body += body_html;
  body += "</article>\n";
  return layout(title, body);
}

std::string error_page(int status, std::string_view reason, std::string_view message) {
  const std::string title = std::to_string(status) + " " + std::string(reason);
  return layout(title, "<h1>" + esc(title) + "</h1>\n<p>" + esc(message) + "</p>\n<p>" + link("/", "Home") + "</p>\n");
}

}  // namespace vakhum::server
