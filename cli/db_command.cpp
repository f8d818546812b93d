// vakhum db index|ls|show|get|check: the catalog of a VAKHUM repository tree
// (guide chapter I), a thin layer over database/index_repository.h.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "vakhum/database/index_repository.h"
#include "vakhum/database/read_entry.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"

namespace vakhum::cli {
namespace {

struct DbOptions {
  std::string root, catalog, path, output;
  bool json = false;
  EntryFilter filter;
};

// The catalog's location: --catalog (a file, or a PostgreSQL URL or
// connection string), else ROOT/.vakhum/catalog.sqlite.
std::string catalog_location(const DbOptions& o) {
  return o.catalog.empty() ? default_catalog_path(o.root).string() : o.catalog;
}

IndexOptions index_options(const DbOptions& o, const Globals& globals, const char* label) {
  return {catalog_location(o), 0, progress_reporter(globals, label)};
}

// The catalog file that ls, show, get and check read: a missing one is a
// command-line mistake (a mistyped --catalog, or a tree never indexed). A
// PostgreSQL catalog says itself when it is not one (exit 4).
void check_catalog_exists(const DbOptions& o) {
  if (is_postgres_location(o.catalog)) return;
  const std::filesystem::path path = catalog_location(o);
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) return;
  throw CLI::ValidationError("--catalog",
                             "no catalog " + path.string() + " (run `vakhum db index " + o.root +
                                 (o.catalog.empty() ? "" : " --catalog " + o.catalog) + "` first)");
}

// The catalog file that index writes: an explicit --catalog in an existing
// folder; the default one in ROOT/.vakhum/, made if needed.
void check_catalog_output(const DbOptions& o) {
  if (is_postgres_location(o.catalog)) return;
  if (o.catalog.empty()) {
    check_output(default_catalog_path(o.root), {.create_parents = true});
  } else {
    check_output(o.catalog);
  }
}

void print_index(const DbOptions& o, const Globals& globals) {
  check_catalog_output(o);
  const IndexSummary s = index_repository(o.root, index_options(o, globals, "reading"));
  if (o.json) {
    nlohmann::json sections = nlohmann::json::object();
    for (const auto& [name, section] : s.sections) {
      sections[name.empty() ? "(none)" : name] = {
          {"entries", section.entries}, {"kinds", section.kinds}, {"problems", section.problems}};
    }
    std::cout << nlohmann::json{{"root", o.root},       {"catalog", s.catalog},
                                {"entries", s.entries}, {"read", s.read},
                                {"unchanged", s.unchanged}, {"removed", s.removed},
                                {"sections", sections}, {"problems", s.problems}}
                     .dump(2)
              << '\n';
    return;
  }
  std::cout << std::left << std::setw(22) << "section" << std::right << std::setw(8) << "entries" << std::setw(10)
            << "problems" << "  kinds\n";
  for (const auto& [name, section] : s.sections) {
    std::string kinds;
    for (const auto& [kind, count] : section.kinds) kinds += (kinds.empty() ? "" : ", ") + kind + " " + std::to_string(count);
    std::cout << std::left << std::setw(22) << (name.empty() ? "(none)" : name) << std::right << std::setw(8)
              << section.entries << std::setw(10) << section.problems << "  " << kinds << '\n';
  }
  std::cout << s.entries << " entries in " << s.catalog << ": " << s.read << " read, " << s.unchanged
            << " unchanged, " << s.removed << " removed, " << s.problems.size() << " with problems\n";
  for (const std::string& problem : s.problems) std::cout << "  " << problem << '\n';
}

std::string facts_text(const nlohmann::json& e) {
  std::string out;
  for (const char* key : {"subject", "registered_to", "bone", "side", "resolution", "level", "dataset", "sequence",
                          "task", "trial", "smoothed", "simulation", "role"}) {
    const nlohmann::json& v = e[key];
    if (v.is_null()) continue;
    out += (out.empty() ? "" : " ") + std::string(key) + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  }
  return out;
}

void print_list(const DbOptions& o) {
  const EntryFilter filter = option_value("", [&] { return normalised_filter(o.filter); });
  check_catalog_exists(o);
  const std::unique_ptr<const Catalog> catalog = open_catalog(catalog_location(o), true);
  const std::vector<CatalogEntry> entries = catalog->entries(filter);
  if (o.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const CatalogEntry& e : entries) out.push_back(entry_json(e));
    std::cout << out.dump() << '\n';
    return;
  }
  for (const CatalogEntry& e : entries) {
    const nlohmann::json j = entry_json(e);
    std::cout << std::left << std::setw(12) << e.kind << std::setw(9) << (e.format.empty() ? "-" : e.format)
              << std::right << std::setw(11) << e.bytes << "  " << e.path;
    const std::string facts = facts_text(j);
    if (!facts.empty()) std::cout << "  [" << facts << "]";
    if (!e.problem.empty()) std::cout << "  PROBLEM: " << e.problem;
    std::cout << '\n';
  }
}

CatalogEntry find_entry(const DbOptions& o) {
  check_catalog_exists(o);
  const std::unique_ptr<const Catalog> catalog = open_catalog(catalog_location(o), true);
  std::optional<CatalogEntry> entry = catalog->entry(std::filesystem::path(o.path).generic_string());
  if (!entry) throw InputError(o.root + ": no catalog entry '" + o.path + "' (see `vakhum db ls " + o.root + "`)");
  return *entry;
}

void print_show(const DbOptions& o) {
  const nlohmann::json j = entry_json(find_entry(o));
  if (o.json) {
    std::cout << j.dump(2) << '\n';
    return;
  }
  for (const auto& [key, value] : j.items()) {
    if (value.is_null()) continue;
    std::cout << std::left << std::setw(14) << key << (value.is_string() ? value.get<std::string>() : value.dump())
              << '\n';
  }
}

void get_member(const DbOptions& o, const Globals& globals) {
  check_output(o.output);  // before any input is read
  const std::string bytes = read_entry(o.root, find_entry(o));
  write_file_atomically(o.output, bytes);
  note(globals, "wrote " + o.output + " (" + std::to_string(bytes.size()) + " bytes)");
}

void run_check(const DbOptions& o, const Globals& globals) {
  check_catalog_exists(o);
  const std::vector<CheckProblem> problems = check_repository(o.root, index_options(o, globals, "checking"));
  if (o.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const CheckProblem& p : problems) out.push_back({{"path", p.path}, {"problem", p.what}});
    std::cout << out.dump(2) << '\n';
  } else {
    for (const CheckProblem& p : problems) std::cout << p.path << ": " << p.what << '\n';
  }
  if (!problems.empty()) {
    throw InputError(o.root + ": " + std::to_string(problems.size()) + " problem" + (problems.size() == 1 ? "" : "s") +
                     " in the catalog");
  }
  note(globals, o.root + ": every entry read back and matches its sha256");
}

// The tree and its catalog, as every db command takes them.
void add_root_options(CLI::App* command, DbOptions& o) {
  command->add_option("root", o.root, "The repository tree (the folder holding DOC/ and DATA/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--catalog", o.catalog,
                      "The catalog: an SQLite file (default ROOT/.vakhum/catalog.sqlite), or a PostgreSQL URL\n"
                      "(postgresql://user@host/db) or libpq connection string (docs/deployment.md)");
}

void add_index_command(CLI::App& db, const Globals& globals, Action& run) {
  auto o = std::make_shared<DbOptions>();
  CLI::App* index = db.add_subcommand(
      "index",
      "Builds or updates the catalog: one entry per file and archive member, its kind and figures from its\n"
      "content, its facts from its name (docs/database-layout.md). Unchanged files are not read again. A file\n"
      "that cannot be read is recorded as a problem; the command still succeeds.\n"
      "Example: vakhum db index vakhum/");
  add_root_options(index, *o);
  index->add_flag("--json", o->json, "Print the summary as JSON");
  index->callback([o, &globals, &run] { run = [o, &globals] { print_index(*o, globals); }; });
}

void add_ls_command(CLI::App& db, Action& run) {
  auto o = std::make_shared<DbOptions>();
  CLI::App* ls = db.add_subcommand(
      "ls",
      "Lists the catalog's entries, filtered by the facts of their names and the kinds of their content.\n"
      "Values are spelled as in names: --subject subj006, --side r, --bone femur_r.\n"
      "Example: vakhum db ls vakhum/ --subject subj006 --kind mesh --resolution full --json");
  add_root_options(ls, *o);
  ls->add_option("--subject", o->filter.subject, "subject006, subj006, ...");
  ls->add_option("--registered-to", o->filter.registered_to, "The subject a PGD was registered to");
  ls->add_option("--kind", o->filter.kind, "doc, ct, landmarks, alignment, registration, mesh, fe, pgd, simulation, other")
      ->check(CLI::IsMember({"doc", "ct", "landmarks", "alignment", "registration", "mesh", "fe", "pgd", "simulation",
                             "other"}));
  ls->add_option("--format", o->filter.format, "dicom, stl, surf, vrml, obj, ply, pgd, nastran, neutral, ansys, ...");
  ls->add_option("--bone", o->filter.bone,
                 "femur, tibia, ... (any spelling of the bone names; a side in it, femur_r, filters by that side too)");
  ls->add_option("--side", o->filter.side, "right, left, r, l");
  ls->add_option("--resolution", o->filter.resolution, "full, medium, small (Table 2)")
      ->check(CLI::IsMember({"full", "medium", "small"}));
  ls->add_option("--level", o->filter.level, "FE refinement level 1-6")->check(CLI::Range(1, 6));
  ls->add_option("--dataset", o->filter.dataset, "CT dataset: 1 (up) or 2 (low)")->check(CLI::Range(1, 2));
  ls->add_option("--task", o->filter.task, "walking, jump, cycling, stair_climbing, sit_to_stand, ...");
  ls->add_option("--section", o->filter.section, "doc, vakhum_stl, vakhum_pgd_register, ...");
  ls->add_option("--query", o->filter.text, "Full-text search over paths and facts, SQLite FTS5's syntax: jump, femu*, 'femur right'");
  ls->add_flag("--json", o->json, "Print a JSON array of entry objects");
  ls->callback([o, &run] { run = [o] { print_list(*o); }; });
}

void add_show_command(CLI::App& db, Action& run) {
  auto o = std::make_shared<DbOptions>();
  CLI::App* show = db.add_subcommand(
      "show", "One entry of the catalog.\nExample: vakhum db show vakhum/ DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl");
  add_root_options(show, *o);
  show->add_option("path", o->path, "The entry's path, relative to ROOT")->required();
  show->add_flag("--json", o->json, "Print the entry object as JSON");
  show->callback([o, &run] { run = [o] { print_show(*o); }; });
}

void add_get_command(CLI::App& db, const Globals& globals, Action& run) {
  auto o = std::make_shared<DbOptions>();
  CLI::App* get = db.add_subcommand(
      "get",
      "Writes one entry (a loose file or an archive member) to a plain file, after checking its sha256.\n"
      "Example: vakhum db get vakhum/ DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl -o femur_r.stl");
  add_root_options(get, *o);
  get->add_option("path", o->path, "The entry's path, relative to ROOT")->required();
  get->add_option("-o,--output", o->output, "Output file (never into an archive)")->required();
  get->callback([o, &globals, &run] { run = [o, &globals] { get_member(*o, globals); }; });
}

void add_check_command(CLI::App& db, const Globals& globals, Action& run) {
  auto o = std::make_shared<DbOptions>();
  CLI::App* check = db.add_subcommand(
      "check",
      "Re-reads every entry completely and checks its sha256. Lists every problem (unreadable, changed since\n"
      "the index, not indexed, name not understood) and exits 4 if there is any.\n"
      "Example: vakhum db check vakhum/");
  add_root_options(check, *o);
  check->add_flag("--json", o->json, "Print the problems as a JSON array");
  check->callback([o, &globals, &run] { run = [o, &globals] { run_check(*o, globals); }; });
}

}  // namespace

void add_db_commands(CLI::App& app, const Globals& globals, Action& run) {
  CLI::App* db = app.add_subcommand(
      "db", "The catalog of a VAKHUM repository tree: DOC and DATA, .zip members included (guide chapter I)");
  db->require_subcommand(1);
  db->fallthrough();
  add_index_command(*db, globals, run);
  add_ls_command(*db, run);
  add_show_command(*db, run);
  add_get_command(*db, globals, run);
  add_check_command(*db, globals, run);
}

}  // namespace vakhum::cli
