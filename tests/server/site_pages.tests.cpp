// The website's pages as functions of the catalog (server/site_pages.h):
// everything from the catalog escaped, and what the subject page lists for
// the synthetic subject's tree as docs/synthetic-subject.md lays it out.
#include "vakhum/server/site_pages.h"

#include <gtest/gtest.h>

#include <regex>

#include "vakhum/server/markdown_html.h"

namespace vakhum::server {
namespace {

CatalogEntry entry(std::int64_t id, std::string path, std::string kind, std::string format, std::uint64_t bytes = 1000) {
  CatalogEntry e;
  e.id = id;
  e.path = std::move(path);
  e.kind = std::move(kind);
  e.format = std::move(format);
  e.facts = name_facts(e.path, e.kind);
  e.bytes = bytes;
  e.sha256 = std::string(64, 'a');
  return e;
}

std::size_t count(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<std::size_t>(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

/// The section of a page from `<section id="ID"` to its `</section>`.
std::string section(const std::string& page, const std::string& id) {
  const std::size_t start = page.find("<section id=\"" + id + "\"");
  if (start == std::string::npos) return {};
  return page.substr(start, page.find("</section>", start) - start);
}

/// The synthetic subject's tree (docs/synthetic-subject.md, "The tree"),
/// with a few slices per CT sequence.
std::vector<CatalogEntry> synthetic_tree() {
  std::vector<CatalogEntry> entries;
  std::int64_t id = 1;
  const auto add = [&](std::string path, std::string kind, std::string format) {
    entries.push_back(entry(id++, std::move(path), std::move(kind), std::move(format)));
  };
  for (int dataset : {1, 2}) {
    for (int sequence : {1, 2, 3}) {
      for (int slice = 1; slice <= 4; ++slice) {
        add("DATA/vakhum_dicom/subj901_dataset" + std::to_string(dataset) + "_sequence" + std::to_string(sequence) +
                ".zip/2.25.1" + std::to_string(dataset * 10 + sequence) + "." + std::to_string(slice) + ".dcm",
            "ct", "dicom");
      }
    }
  }
  for (const char* bone : {"femur_r", "tibia_r", "femur_l", "patella_l"}) {
    for (const char* resolution : {"full", "medium", "small"}) {
      for (const auto& [section, extension, format] :
           {std::tuple{"vakhum_stl", "stl", "stl"}, {"vakhum_surf", "surf", "surf"}, {"vakhum_vrml", "wrl", "vrml"}}) {
        add(std::string("DATA/") + section + "/subj901_" + bone + "_" + resolution + ".zip/" + bone + "." + extension,
            "mesh", format);
      }
    }
  }
  for (int level = 1; level <= 4; ++level) {
    for (const auto& [extension, format] : {std::pair{"neu", "patran"}, {"bdf", "nastran"}, {"cdb", "ansys-cdb"}}) {
      add("DATA/vakhum_fem/subj901_fem.zip/femur_r_level" + std::to_string(level) + "." + extension, "fe", format);
    }
    add("DATA/vakhum_fem/subj901_fem.zip/registered/femur_r_level" + std::to_string(level) + ".bdf", "fe", "nastran");
  }
  add("DATA/vakhum_landmarks/subj901_landmarks.zip/subj901_dataset1_landmarks_right.txt", "landmarks", "text");
  add("DATA/vakhum_landmarks/subj901_landmarks.zip/subj901_alignment.txt", "alignment", "text");
  add("DATA/vakhum_landmarks/subj901_landmarks.zip/subj901_registration.tsv", "registration", "text");
  add("DATA/vakhum_pgd_invivo/subj901_pgd_invivo.zip/vakhum_subj901walking.pgd", "pgd", "pgd");
  add("DATA/vakhum_pgd_invivo/subj901_pgd_invivo.zip/vakhum_subj901sittostand.pgd", "pgd", "pgd");
  add("DATA/vakhum_pgd_register/subj901-902_pgd_register.zip/raw/vakhum_subj901-902walking.pgd", "pgd", "pgd");
  add("DATA/vakhum_pgd_register/subj901-902_pgd_register.zip/smoothed/vakhum_subj901-902walking.pgd", "pgd", "pgd");
  for (const char* name : {"seg", "bon", "seg_sm", "bon_sm"}) {
    add(std::string("DATA/vakhum_simulation/subj901_simulation.zip/HANIMsimulation/vakhum_subj901walking_") + name +
            ".wrl",
        "simulation", "vrml");
  }
  return entries;
}

SubjectView synthetic_view() {
  SubjectView view;
  view.subject = "subject901";
  view.entries = synthetic_tree();
  view.listing.entries = view.entries;
  view.listing.choices = listing_choices(view.entries);
  view.description = {{"Name", "VAKHUM synthetic subject"}, {"License", "CC0-1.0"},
                      {"HowToAcknowledge", "Cite the guide."}, {"DatasetDOI", "doi:10.1234/x"},
                      {"ReferencesAndLinks", {"https://example.org/a"}}};
  return view;
}

TEST(SitePages, every_catalog_text_is_escaped) {
  CatalogEntry evil = entry(7, "DATA/vakhum_stl/<script>alert(1)</script>&\"x.zip/femur_r.stl", "mesh", "stl");
  evil.problem = "<img src=x onerror=alert(2)>";
  evil.figures = {{"facets", 10}, {"<b>", "\"quoted\" & <tag>"}};
  const std::string page = entry_page({.entry = evil, .related = {}, .document_html = {}});
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
  EXPECT_EQ(page.find("<img src=x"), std::string::npos);
  EXPECT_EQ(page.find("<b>"), std::string::npos);
  EXPECT_NE(page.find("&lt;script&gt;alert(1)&lt;/script&gt;&amp;&quot;x.zip"), std::string::npos);
  EXPECT_NE(page.find("&quot;quoted&quot; &amp; &lt;tag&gt;"), std::string::npos);

  Listing listing;
  listing.entries = {evil};
  listing.query = {{"q", "\"><script>alert(3)</script>"}, {"kind", "<x>"}};
  const std::string search = search_page(listing);
  EXPECT_EQ(search.find("<script>alert"), std::string::npos);
  EXPECT_EQ(search.find("<x>"), std::string::npos);
  EXPECT_NE(search.find("value=\"&quot;&gt;&lt;script&gt;alert(3)&lt;/script&gt;\""), std::string::npos);

  SubjectView view = synthetic_view();
  view.subject = "subject<i>901";
  view.description = {{"License", "<a href=javascript:x>CC</a>"}, {"ReferencesAndLinks", {"javascript:alert(4)"}}};
  const std::string subject = subject_page(view);
  EXPECT_EQ(subject.find("<i>901"), std::string::npos);
  EXPECT_EQ(subject.find("<a href=javascript"), std::string::npos);
  EXPECT_EQ(subject.find("href=\"javascript"), std::string::npos);  // a reference that is not http(s) is text
  EXPECT_NE(subject.find("/subjects/subject%3Ci%3E901"), std::string::npos);

  HomeView home;
  home.subjects = {{"s<1>", 3}};
  const std::string home_html = home_page(home);
  EXPECT_EQ(home_html.find("s<1>"), std::string::npos);
  EXPECT_NE(home_html.find("s&lt;1&gt;"), std::string::npos);

  EXPECT_EQ(error_page(404, "Not Found", "<no>").find("<no>"), std::string::npos);
}

TEST(SitePages, the_subject_page_lists_what_exists_for_the_synthetic_subject) {
  const std::string page = subject_page(synthetic_view());
  // CT: datasets 1 and 2, sequences 1-3 each, 4 slices a sequence, one zip link per sequence.
  const std::string ct = section(page, "ct");
  EXPECT_EQ(count(ct, "<tr><td>1 \\(upper, D_up\\)</td><td>[123]</td><td class=\"n\">4</td>"), 3u);
  EXPECT_EQ(count(ct, "<tr><td>2 \\(lower, D_low\\)</td><td>[123]</td><td class=\"n\">4</td>"), 3u);
  EXPECT_EQ(count(ct, "/api/download.zip\\?ids=\\d+,\\d+,\\d+,\\d+\""), 6u);
  // Bones: one row per bone and side, each with STL, SURF and VRML at full, medium and small.
  const std::string bones = section(page, "bones");
  for (const char* row : {"Femur, right", "Tibia, right", "Femur, left", "Patella, left"}) {
    const std::size_t at = bones.find(std::string("<th>") + row + "</th>");
    ASSERT_NE(at, std::string::npos) << row;
    const std::string tr = bones.substr(at, bones.find("</tr>", at) - at);
    EXPECT_EQ(count(tr, "<td>(<a [^>]*>[A-Z]+</a> ?){3}</td>"), 3u) << tr;
  }
  // FE: the right femur at levels 1-4 in three formats, levels 5 and 6 empty.
  const std::string fe = section(page, "fe");
  const std::size_t femur = fe.find("<th>Femur, right</th>");
  ASSERT_NE(femur, std::string::npos);
  const std::string fe_row = fe.substr(femur, fe.find("</tr>", femur) - femur);
  EXPECT_EQ(count(fe_row, ">NASTRAN</a>"), 4u);
  EXPECT_EQ(count(fe_row, ">NASTRAN \\(registered\\)</a>"), 4u);  // the variants in folders of the archive
  EXPECT_EQ(count(fe_row, "<td></td>"), 2u);
  // Trials: in vivo walking and sit-to-stand (raw), and the walking registered to subject902, raw and smoothed.
  const std::string trials = section(page, "trials");
  EXPECT_NE(trials.find("<td>walking</td><td></td><td>in vivo</td><td><a"), std::string::npos);
  EXPECT_NE(trials.find("<td>sit_to_stand</td><td></td><td>in vivo</td><td><a"), std::string::npos);
  EXPECT_EQ(count(trials, "<td>registered to subject902</td><td><a [^>]*>vakhum_subj901-902walking.pgd</a></td>"
                          "<td><a [^>]*>vakhum_subj901-902walking.pgd</a></td>"),
            1u);
  EXPECT_EQ(count(section(page, "simulations"), "<tr><td><a"), 4u);
  EXPECT_EQ(count(section(page, "landmarks"), "<tr><td><a"), 3u);
  // The licence and how to cite, from dataset_description.json.
  const std::string licence = section(page, "licence");
  EXPECT_NE(licence.find("<dd class=\"license\">CC0-1.0</dd>"), std::string::npos);
  EXPECT_NE(licence.find("<dd class=\"cite\">Cite the guide.</dd>"), std::string::npos);
  EXPECT_NE(licence.find("href=\"https://doi.org/10.1234/x\""), std::string::npos);
  // The listing: every entry a row with its size, a download link and its checksum.
  EXPECT_EQ(count(page, "<tr data-id=\"\\d+\">"), synthetic_tree().size());
  EXPECT_EQ(count(page, "href=\"/api/entries/\\d+/file\" class=\"button\" download"), synthetic_tree().size());
  EXPECT_NE(page.find("<span id=\"entry-count\">" + std::to_string(synthetic_tree().size()) + "</span>"),
            std::string::npos);
}

TEST(SitePages, the_listing_offers_the_values_present) {
  const auto choices = listing_choices(synthetic_tree());
  EXPECT_EQ(choices.at("level"), (std::vector<std::string>{"1", "2", "3", "4"}));
  EXPECT_EQ(choices.at("resolution"), (std::vector<std::string>{"full", "medium", "small"}));
  EXPECT_EQ(choices.at("task"), (std::vector<std::string>{"sit_to_stand", "walking"}));
  EXPECT_EQ(choices.at("side"), (std::vector<std::string>{"left", "right"}));
  // One subject: no subject filter to choose; several tasks: a task filter, the chosen one selected.
  SubjectView view = synthetic_view();
  view.listing.query = {{"task", "walking"}};
  const std::string page = subject_page(view);
  EXPECT_EQ(page.find("<select name=\"subject\">"), std::string::npos);
  EXPECT_NE(page.find("<option selected value=\"walking\">walking</option>"), std::string::npos);
}

TEST(SitePages, an_fe_entry_switches_between_its_levels_and_a_trial_to_its_twin) {
  const std::vector<CatalogEntry> tree = synthetic_tree();
  std::vector<CatalogEntry> fe;
  for (const CatalogEntry& e : tree) {
    if (e.kind == "fe") fe.push_back(e);
  }
  const CatalogEntry& level2 = *std::find_if(fe.begin(), fe.end(), [](const CatalogEntry& e) {
    return e.facts.level == 2 && e.format == "nastran";
  });
  const std::string page = entry_page({.entry = level2, .related = fe, .document_html = {}});
  const std::size_t levels = page.find("id=\"levels\"");
  ASSERT_NE(levels, std::string::npos);
  const std::string span = page.substr(levels, page.find("</span>", levels) - levels);
  EXPECT_EQ(count(span, "class=\"level\">[134]</a>"), 3u);  // the same format's other levels in the same folder
  EXPECT_NE(span.find("<strong aria-current=\"page\">2</strong>"), std::string::npos);
  EXPECT_NE(page.find("data-view=\"fe\" data-glb=\"/api/entries/" + std::to_string(level2.id) + "/preview.glb\""),
            std::string::npos);
}

TEST(SitePages, sizes_read_as_browsers_show_them) {
  EXPECT_EQ(size_text(950), "950 B");
  EXPECT_EQ(size_text(1234), "1.2 kB");
  EXPECT_EQ(size_text(532000), "532 kB");
  EXPECT_EQ(size_text(2845445), "2.8 MB");
  EXPECT_EQ(size_text(999999), "1.0 MB");
}

TEST(Markdown, tables_render_and_raw_html_does_not) {
  const std::string html = markdown_html("# T\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n<script>x()</script>\n\n"
                                         "[l](javascript:alert(1))\n");
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("<td>2</td>"), std::string::npos);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_EQ(html.find("javascript:"), std::string::npos);
  EXPECT_EQ(markdown_title("intro\n# The PGD format #\n"), "The PGD format");
  EXPECT_EQ(markdown_title("# Joint angles: `vakhum pgd angles`"), "Joint angles: vakhum pgd angles");
}

}  // namespace
}  // namespace vakhum::server
