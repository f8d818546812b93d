// Chapter I: the catalog of a VAKHUM repository tree (docs/database-layout.md):
// indexing, the entries with their kind, figures and name facts, the filters
// and full-text search of `vakhum db ls`, the name grammar, an entry's bytes.
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "vakhum/database/catalog.h"
#include "vakhum/database/catalog_entry.h"
#include "vakhum/database/index_repository.h"
#include "vakhum/database/name_facts.h"
#include "vakhum/database/read_entry.h"
#include "vakhum/database/subject_inputs.h"

namespace vakhum::python {
namespace {

template <class T>
py::object optional_value(const std::optional<T>& value) {
  return value ? py::cast(*value) : py::object(py::none());
}

py::object text_or_none(const std::string& text) { return text.empty() ? py::object(py::none()) : py::str(text); }

// Every fact of NameFacts, None where the name gives none.
py::dict facts_dict(const NameFacts& f) {
  py::dict d;
  d["section"] = optional_value(f.section);
  d["subject"] = optional_value(f.subject);
  d["registered_to"] = optional_value(f.registered_to);
  d["task"] = optional_value(f.task);
  d["direction"] = optional_value(f.direction);
  d["trial"] = optional_value(f.trial);
  d["bone"] = optional_value(f.bone);
  d["table2_bone"] = optional_value(f.table2_bone);
  d["side"] = optional_value(f.side);
  d["resolution"] = optional_value(f.resolution);
  d["level"] = optional_value(f.level);
  d["dataset"] = optional_value(f.dataset);
  d["sequence"] = optional_value(f.sequence);
  d["smoothed"] = optional_value(f.smoothed);
  d["simulation"] = optional_value(f.simulation);
  d["role"] = optional_value(f.role);
  d["document"] = optional_value(f.document);
  d["unknown_words"] = py::cast(f.unknown_words);
  return d;
}

// catalog: a file (str or os.PathLike) or a PostgreSQL location (str); None: the default.
IndexOptions index_options(const std::optional<std::filesystem::path>& catalog, std::size_t threads) {
  IndexOptions options;
  if (catalog) options.catalog = catalog->string();
  options.threads = threads;
  return options;
}

// The summary as `vakhum db index --json` prints it.
py::dict summary_dict(const std::filesystem::path& root, const IndexSummary& s) {
  py::dict sections;
  for (const auto& [name, section] : s.sections) {
    py::dict one;
    one["entries"] = section.entries;
    one["kinds"] = section.kinds;
    one["problems"] = section.problems;
    sections[py::str(name.empty() ? "(none)" : name)] = one;
  }
  py::dict d;
  d["root"] = root.string();
  d["catalog"] = s.catalog;
  d["entries"] = s.entries;
  d["read"] = s.read;
  d["unchanged"] = s.unchanged;
  d["removed"] = s.removed;
  d["sections"] = sections;
  d["problems"] = s.problems;
  return d;
}

template <class Class, class T>
void def_fact(Class& cls, const char* name, std::optional<T> NameFacts::*member, const char* doc) {
  cls.def_property_readonly(
      name, [member](const CatalogEntry& e) { return optional_value(e.facts.*member); }, doc);
}

}  // namespace

void bind_database(py::module_& m) {
  py::class_<CatalogEntry> entry(
      m, "CatalogEntry",
      "One entry of a repository catalog (guide chapter I; docs/database-layout.md): a loose file or a\n"
      "member 'ARCHIVE.zip/MEMBER', its kind and format from its content, its figures, and the facts of\n"
      "its name (None where the name gives none).");
  entry.def_readonly("id", &CatalogEntry::id, "The catalog's row id (stable while the entry is unchanged).")
      .def_readonly("path", &CatalogEntry::path, "Relative to the tree's root, '/'-separated; a member is ARCHIVE.zip/MEMBER.")
      .def_property_readonly("archive", [](const CatalogEntry& e) { return text_or_none(e.archive); },
                             "The archive of a member, None for a loose file.")
      .def_readonly("kind", &CatalogEntry::kind,
                    "From the content: doc, ct, landmarks, alignment, registration, mesh, fe, pgd, simulation, other.")
      .def_property_readonly("format", [](const CatalogEntry& e) { return text_or_none(e.format); },
                             "dicom, stl, surf, vrml, obj, ply, pgd, nastran, ..., text, pdf; None when unknown.")
      .def_readonly("bytes", &CatalogEntry::bytes, "The size in bytes (a member's uncompressed size).")
      .def_readonly("sha256", &CatalogEntry::sha256, "The SHA-256 of the bytes, 64 hex digits.")
      .def_readonly("mtime_ns", &CatalogEntry::mtime_ns, "Modification time (a member's DOS time), ns since 1970.")
      .def_readonly("crc", &CatalogEntry::crc, "A member's CRC-32 from the central directory; 0 for a loose file.")
      .def_property_readonly("problem", [](const CatalogEntry& e) { return text_or_none(e.problem); },
                             "Why the entry could not be read or its name not understood; None when fine.")
      .def_property_readonly("figures", [](const CatalogEntry& e) { return to_python(e.figures); },
                             "The reader's figures as a dict, under the keys of the kind's `info --json`: vertices,\n"
                             "facets, bounding_box (mesh); frames, interval, rate_hz, segments (pgd); ...")
      .def_property_readonly("facts", [](const CatalogEntry& e) { return facts_dict(e.facts); },
                             "Every fact of the name (name_facts of the path), None where it gives none.");
  def_fact(entry, "section", &NameFacts::section, "The DOC/DATA section: 'doc', 'vakhum_stl', ... (§1.2).");
  def_fact(entry, "subject", &NameFacts::subject, "The subject, normalised: 'subject006'.");
  def_fact(entry, "registered_to", &NameFacts::registered_to, "The subject a trial was registered to (§6.4).");
  def_fact(entry, "task", &NameFacts::task, "'walking', 'jump', 'cycling', 'stair_climbing', ...");
  def_fact(entry, "trial", &NameFacts::trial, "The repetition of the task ('walking3' -> 3).");
  def_fact(entry, "bone", &NameFacts::bone, "The canonical bone: 'femur', 'tibia', 'iliac', ...");
  def_fact(entry, "side", &NameFacts::side, "'right' or 'left'.");
  def_fact(entry, "resolution", &NameFacts::resolution, "Surface model resolution: 'full', 'medium', 'small' (§3.3).");
  def_fact(entry, "level", &NameFacts::level, "FE refinement level 1-6 (chapter IV).");
  def_fact(entry, "dataset", &NameFacts::dataset, "CT dataset: 1 (up) or 2 (low) (Table 1).");
  def_fact(entry, "sequence", &NameFacts::sequence, "CT sequence (Table 1).");
  def_fact(entry, "smoothed", &NameFacts::smoothed, "True for smoothed kinematics, False for raw.");
  entry
      .def("to_dict", [](const CatalogEntry& e) { return to_python(entry_json(e)); },
           "Guide chapter I (the catalog): "
           "The entry object of `vakhum db ls --json` / `db show --json` (docs/database-layout.md): every key\n"
           "present, a fact the name does not give None.")
      .def("__repr__", [](const CatalogEntry& e) { return "<vakhum.CatalogEntry " + e.kind + " " + e.path + ">"; });

  py::class_<Catalog, std::unique_ptr<Catalog>>(
      m, "Catalog",
      "An open repository catalog (guide chapter I): SQLite (ROOT/.vakhum/catalog.sqlite by default) or\n"
      "PostgreSQL (docs/deployment.md). Its queries release the GIL and may run in several threads.")
      .def_property_readonly("location", &Catalog::location, "The catalog as messages name it (no password).")
      .def_property_readonly(
          "file", [](const Catalog& c) -> py::object { return c.file().empty() ? py::object(py::none()) : py::cast(c.file()); },
          "The SQLite file, None for a catalog on a server.")
      .def(
          "entries",
          [](const Catalog& c, std::optional<std::string> section, std::optional<std::string> subject,
             std::optional<std::string> registered_to, std::optional<std::string> kind,
             std::optional<std::string> format, std::optional<std::string> bone, std::optional<std::string> side,
             std::optional<std::string> resolution, std::optional<std::string> task,
             std::optional<std::string> simulation, std::optional<int> level, std::optional<int> dataset,
             std::optional<int> sequence, std::optional<bool> smoothed, std::string query) {
            EntryFilter filter{std::move(section), std::move(subject), std::move(registered_to), std::move(kind),
                               std::move(format),  std::move(bone),    std::move(side),          std::move(resolution),
                               std::move(task),    std::move(simulation), level, dataset, sequence, smoothed,
                               std::move(query)};
            py::gil_scoped_release release;
            return c.entries(normalised_filter(std::move(filter)));
          },
          py::kw_only(), py::arg("section") = py::none(), py::arg("subject") = py::none(),
          py::arg("registered_to") = py::none(), py::arg("kind") = py::none(), py::arg("format") = py::none(),
          py::arg("bone") = py::none(), py::arg("side") = py::none(), py::arg("resolution") = py::none(),
          py::arg("task") = py::none(), py::arg("simulation") = py::none(), py::arg("level") = py::none(),
          py::arg("dataset") = py::none(), py::arg("sequence") = py::none(), py::arg("smoothed") = py::none(),
          py::arg("query") = "",
          "Guide chapter I (the catalog): "
          "The entries that pass every filter given, by path: the options of `vakhum db ls`, spelled as in\n"
          "names (subject='subj006', side='r', bone='femur_r'); query is the full-text search (`db ls\n"
          "--query`, SQLite FTS5 syntax: 'jump', 'femu*', 'femur right', 'femur OR tibia').\n"
          "InputError for a value that names nothing.")
      .def(
          "entry",
          [](const Catalog& c, const std::string& path) {
            py::gil_scoped_release release;
            return c.entry(path);
          },
          py::arg("path"), "Guide chapter I (the catalog): "
                           "The entry at `path` (relative to the root, '/'-separated), or None.")
      .def(
          "entry",
          [](const Catalog& c, std::int64_t id) {
            py::gil_scoped_release release;
            return c.entry(id);
          },
          py::arg("id"), "The entry with the row id `id`, or None.")
      .def("subjects", &Catalog::subjects, py::call_guard<py::gil_scoped_release>(),
           "Guide chapter I (the catalog): "
           "The subjects with their entry counts: {'subject006': 42, ...}.")
      .def(
          "kind_counts",
          [](const Catalog& c) {
            std::vector<Catalog::KindCount> counts;
            {
              py::gil_scoped_release release;
              counts = c.kind_counts();
            }
            py::list out;
            for (const auto& k : counts) {
              py::dict d;
              d["section"] = text_or_none(k.section);
              d["kind"] = k.kind;
              d["entries"] = k.entries;
              d["problems"] = k.problems;
              out.append(d);
            }
            return out;
          },
          "Guide chapter I (the catalog): "
          "Entry counts per section and kind: [{'section', 'kind', 'entries', 'problems'}, ...].")
      .def("problems", &Catalog::problems, py::call_guard<py::gil_scoped_release>(),
           "Guide chapter I (the catalog): "
           "'PATH: problem' of every entry that has one, by path.")
      .def("__repr__", [](const Catalog& c) { return "<vakhum.Catalog " + c.location() + ">"; });

  m.def(
      "open_catalog",
      [](const std::filesystem::path& location, bool read_only) {
        py::gil_scoped_release release;
        return open_catalog(location.string(), read_only);
      },
      py::arg("location"), py::arg("read_only") = true,
      "Opens a catalog (guide chapter I): an SQLite file (ROOT/.vakhum/catalog.sqlite after\n"
      "index_repository(ROOT)) or a PostgreSQL URL / connection string. read_only=False creates or\n"
      "migrates it. InputError for a file that is not a catalog or a newer schema.");
  m.def("default_catalog_path", &default_catalog_path, py::arg("root"),
        "Guide chapter I (the repository): "
        "The default catalog of a tree: ROOT/.vakhum/catalog.sqlite.");
  m.def(
      "index_repository",
      [](const std::filesystem::path& root, const std::optional<std::filesystem::path>& catalog, std::size_t threads) {
        IndexSummary summary;
        {
          py::gil_scoped_release release;
          summary = index_repository(root, index_options(catalog, threads));
        }
        return summary_dict(root, summary);
      },
      py::arg("root"), py::arg("catalog") = py::none(), py::arg("threads") = 0,
      "Builds or updates the catalog of the tree `root` (DOC/, DATA/; guide chapter I), as `vakhum db index`:\n"
      "one entry per file and .zip member, incremental (unchanged files are not read again). catalog: a\n"
      "file or PostgreSQL location, default ROOT/.vakhum/catalog.sqlite; threads 0: all cores. Returns the\n"
      "summary of `db index --json`: root, catalog, entries, read, unchanged, removed, sections, problems.");
  m.def(
      "check_repository",
      [](const std::filesystem::path& root, const std::optional<std::filesystem::path>& catalog, std::size_t threads) {
        std::vector<CheckProblem> problems;
        {
          py::gil_scoped_release release;
          problems = check_repository(root, index_options(catalog, threads));
        }
        py::list out;
        for (const CheckProblem& p : problems) {
          py::dict d;
          d["path"] = p.path;
          d["problem"] = p.what;
          out.append(d);
        }
        return out;
      },
      py::arg("root"), py::arg("catalog") = py::none(), py::arg("threads") = 0,
      "Guide chapter I (the repository): "
      "Re-reads every entry and checks its size and sha256, as `vakhum db check --json`: a list of\n"
      "{'path', 'problem'} (unreadable, changed since the index, not in the catalog, name not understood).");
  m.def(
      "name_facts", [](std::string_view path, std::string_view kind) { return facts_dict(name_facts(path, kind)); },
      py::arg("path"), py::arg("kind") = "",
      "The facts a VAKHUM name carries (guide chapter I §1.2 and §6.4; the grammar is docs/database-layout.md):\n"
      "a dict section, subject, registered_to, task, direction, trial, bone, table2_bone, side, resolution,\n"
      "level, dataset, sequence, smoothed, simulation, role, document (None where the name gives none) and\n"
      "unknown_words. name_facts('vakhum_subj006-025jump.pgd')['registered_to'] == 'subject025'. kind\n"
      "('ct', 'pgd', 'fe', 'landmarks', ...) chooses between readings of a word.");
  m.def("entry_input", &entry_input, py::arg("root"), py::arg("entry"),
        "Guide chapter I (the repository): "
        "The path that every reader of vakhum takes for an entry of the tree at `root`: ROOT/PATH, archive\n"
        "members as ROOT/ARCHIVE.zip/MEMBER (read in place), e.g. read_pgd(entry_input(root, e)).");
  m.def(
      "read_entry",
      [](const std::filesystem::path& root, const CatalogEntry& e) {
        std::string bytes;
        {
          py::gil_scoped_release release;
          bytes = read_entry(root, e);
        }
        return py::bytes(bytes);
      },
      py::arg("root"), py::arg("entry"),
      "Guide chapter I (the repository): "
      "The bytes of an entry (a loose file or an archive member), as `vakhum db get` writes them; InputError\n"
      "when they no longer have the entry's sha256 (the tree changed since the index).");
}

}  // namespace vakhum::python
