// The catalog of a repository tree (guide chapter I): index, incremental
// re-index, problems, check, filters, an interrupted index, readers beside
// a writer. Each test runs on both backends (CatalogOn/sqlite, /postgres:
// a database of its own in the VAKHUM_TEST_POSTGRES cluster). Trees are
// built here from the library's own writers and zipped with Python's
// zipfile (an independent zip writer); hashes are checked against Python's
// hashlib, PostgreSQL's full-text answers against SQLite FTS5's.
#include "vakhum/database/index_repository.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <pqxx/pqxx>
#include <thread>

#include "../imaging/python_check.h"
#include "../test_support/expect_error.h"
#include "../test_support/scratch.h"
#include "../test_support/postgres.h"
#include "../test_support/skip.h"
#include "vakhum/database/read_entry.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {
namespace fs = std::filesystem;

TriMesh corner_tetrahedron() {
  TriMesh mesh;
  mesh.vertices = {{0, 0, 0}, {10, 0, 0}, {0, 20, 0}, {0, 0, 30}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

std::string landmark_table_text() {
  return "N\tB\tAcronym\tX\tY\tZ\n"
         "1\t1\tRIC\t10.0\t20.0\t30.0\n"
         "2\t1\tLIC\t-10.0\t20.0\t30.0\n"
         "3\t2\tRFH\t1.5\t2.5\t3.5\n";
}

// Zips the files of `source` (a folder) into `archive`, deflated, with the
// given modification time for every member (so that rewriting an archive
// keeps its unchanged members' stamps, as a real re-pack does).
void zip_folder(const ScratchDirectory& scratch, const fs::path& source, const fs::path& archive) {
  bool ok = false;
  const std::string out = test::run_python(scratch / "", R"(
import os, sys, zipfile
source, archive = )" + std::string("'") + source.string() + "', '" + archive.string() + R"('
os.makedirs(os.path.dirname(archive), exist_ok=True)
with zipfile.ZipFile(archive, 'w', zipfile.ZIP_DEFLATED) as z:
    for folder, _, files in sorted(os.walk(source)):
        for name in sorted(files):
            path = os.path.join(folder, name)
            info = zipfile.ZipInfo(os.path.relpath(path, source), date_time=(2002, 5, 1, 12, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            with open(path, 'rb') as f:
                z.writestr(info, f.read())
)", ok);
  ASSERT_TRUE(ok) << out;
}

std::string python_sha256(const ScratchDirectory& scratch, const fs::path& file) {
  bool ok = false;
  std::string out = test::run_python(
      scratch / "", "import hashlib; print(hashlib.sha256(open('" + file.string() + "', 'rb').read()).hexdigest())", ok);
  EXPECT_TRUE(ok) << out;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// A small tree laid out as chapter I describes it.
struct FixtureTree {
  ScratchDirectory scratch;
  fs::path root = scratch / "vakhum";
  fs::path staging = scratch / "staging";

  FixtureTree() {
    fs::create_directories(root / "DOC");
    write_file_atomically(root / "DOC" / "VAKHUM-0-How-To-Use.pdf", "%PDF-1.4\n%fake but a PDF by its magic\n");
    fs::create_directories(staging / "stl");
    write_stl(corner_tetrahedron(), staging / "stl" / "femur_r.stl");
    zip_folder(scratch, staging / "stl", root / "DATA/vakhum_stl/subj006_femur_r_full.zip");
    fs::create_directories(staging / "pgd" / "smoothed");
    write_file_atomically(staging / "pgd" / "smoothed" / "vakhum_subj006-025jump.pgd", example_trial_text());
    zip_folder(scratch, staging / "pgd", root / "DATA/vakhum_pgd_register/subj006-025.zip");
    fs::create_directories(staging / "landmarks");
    Alignment alignment;
    alignment.matrix(0, 3) = 12.5;
    write_alignment(alignment, staging / "landmarks" / "vakhum_subj006_alignment.txt");
    write_file_atomically(staging / "landmarks" / "vakhum_subj006_landmarks_right.txt", landmark_table_text());
    zip_folder(scratch, staging / "landmarks", root / "DATA/vakhum_landmarks/subj006.zip");
  }

  void rezip_landmarks() { zip_folder(scratch, staging / "landmarks", root / "DATA/vakhum_landmarks/subj006.zip"); }
};

const CatalogEntry& find(const std::vector<CatalogEntry>& entries, const std::string& path) {
  for (const CatalogEntry& e : entries) {
    if (e.path == path) return e;
  }
  static const CatalogEntry none;
  ADD_FAILURE() << "no entry " << path;
  return none;
}

// The backend of a test: its catalog's location for a tree, and the index
// and open calls on it.
class CatalogOn : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!postgres()) return;
    if (!test::postgres_available()) {
      if (test::skips_fail()) GTEST_FAIL() << "CI=true, so this skip is a failure: " << test::postgres_missing;
      GTEST_SKIP() << test::postgres_missing;
    }
    database_.emplace();
  }
  bool postgres() const { return GetParam() == "postgres"; }
  std::string location(const FixtureTree& tree) const {
    return postgres() ? database_->location() : default_catalog_path(tree.root).string();
  }
  IndexOptions options(const FixtureTree& tree) const {
    IndexOptions options;
    options.catalog = location(tree);
    return options;
  }
  IndexSummary index(const FixtureTree& tree) const { return index_repository(tree.root, options(tree)); }
  std::unique_ptr<Catalog> open(const FixtureTree& tree, bool read_only = true) const {
    return open_catalog(location(tree), read_only);
  }

  std::optional<test::PostgresDatabase> database_;
};

INSTANTIATE_TEST_SUITE_P(Backends, CatalogOn, ::testing::Values("sqlite", "postgres"),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

TEST_P(CatalogOn, a_tree_gets_one_entry_per_loose_file_and_archive_member_with_kind_facts_and_figures) {
  FixtureTree tree;
  const IndexSummary summary = index(tree);
  EXPECT_EQ(summary.entries, 5u);
  EXPECT_EQ(summary.read, 5u);
  EXPECT_TRUE(summary.problems.empty()) << summary.problems.front();
  // The SQLite file in the tree; nothing in the tree for a catalog on a server.
  EXPECT_EQ(fs::exists(tree.root / ".vakhum" / "catalog.sqlite"), !postgres());
  EXPECT_EQ(fs::exists(tree.root / ".vakhum"), !postgres());

  const auto catalog = open(tree);
  const std::vector<CatalogEntry> entries = catalog->entries();
  ASSERT_EQ(entries.size(), 5u);

  const CatalogEntry& doc = find(entries, "DOC/VAKHUM-0-How-To-Use.pdf");
  EXPECT_EQ(doc.kind, "doc");
  EXPECT_EQ(doc.format, "pdf");
  EXPECT_EQ(doc.facts.section, "doc");
  EXPECT_TRUE(doc.archive.empty());

  const CatalogEntry& mesh = find(entries, "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl");
  EXPECT_EQ(mesh.kind, "mesh");
  EXPECT_EQ(mesh.format, "stl");
  EXPECT_EQ(mesh.archive, "DATA/vakhum_stl/subj006_femur_r_full.zip");
  EXPECT_EQ(mesh.facts.subject, "subject006");
  EXPECT_EQ(mesh.facts.bone, "femur");
  EXPECT_EQ(mesh.facts.side, "right");
  EXPECT_EQ(mesh.facts.resolution, "full");
  EXPECT_EQ(mesh.figures["facets"], 4);  // the tetrahedron written above
  EXPECT_EQ(mesh.figures["vertices"], 4);
  EXPECT_EQ(mesh.figures["bounding_box"]["max"], nlohmann::json({10.0, 20.0, 30.0}));
  EXPECT_EQ(mesh.bytes, 84u + 4u * 50u);  // binary STL: header, count, 50 bytes per facet
  EXPECT_EQ(mesh.sha256, python_sha256(tree.scratch, tree.staging / "stl" / "femur_r.stl"));

  const CatalogEntry& pgd =
      find(entries, "DATA/vakhum_pgd_register/subj006-025.zip/smoothed/vakhum_subj006-025jump.pgd");
  EXPECT_EQ(pgd.kind, "pgd");
  EXPECT_EQ(pgd.facts.subject, "subject006");
  EXPECT_EQ(pgd.facts.registered_to, "subject025");
  EXPECT_EQ(pgd.facts.task, "jump");
  EXPECT_EQ(pgd.facts.smoothed, true);
  EXPECT_EQ(pgd.figures["frames"], 174);  // the guide's example: !DOFRTH -3 -2;174; 0.010
  EXPECT_DOUBLE_EQ(pgd.figures["interval"].get<double>(), 0.010);
  EXPECT_DOUBLE_EQ(pgd.figures["rate_hz"].get<double>(), 100.0);

  const CatalogEntry& alignment = find(entries, "DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_alignment.txt");
  EXPECT_EQ(alignment.kind, "alignment");
  EXPECT_EQ(alignment.facts.role, "alignment");
  EXPECT_EQ(alignment.figures["rigid"], true);
  const CatalogEntry& landmarks =
      find(entries, "DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_landmarks_right.txt");
  EXPECT_EQ(landmarks.kind, "landmarks");
  EXPECT_EQ(landmarks.figures["landmarks"], 3);
  EXPECT_EQ(landmarks.facts.side, "right");

  // The JSON object of `db ls --json`: every key present, absent facts null.
  const nlohmann::json j = entry_json(landmarks);
  for (const char* key : {"id", "path", "section", "kind", "format", "subject", "registered_to", "bone", "side",
                          "resolution", "level", "dataset", "sequence", "task", "smoothed", "simulation", "bytes",
                          "sha256", "figures"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["level"].is_null());
  EXPECT_EQ(j["subject"], "subject006");

  // By id, and the subjects with their counts.
  const auto by_id = catalog->entry(mesh.id);
  ASSERT_TRUE(by_id);
  EXPECT_EQ(by_id->path, mesh.path);
  EXPECT_FALSE(catalog->entry(std::int64_t{987654}));
  EXPECT_EQ(catalog->subjects(), (std::map<std::string, std::size_t>{{"subject006", 4}}));
}

// "--bone femur_r" is the right femur: the side in a bone's name filters too.
TEST_P(CatalogOn, a_bone_name_with_a_side_lists_that_side_only) {
  FixtureTree tree;
  write_stl(corner_tetrahedron(), tree.root / "DATA/vakhum_stl/subj006_femur_l_medium.stl");
  index(tree);
  const auto catalog = open(tree);
  const auto paths = [&](const char* bone, std::optional<std::string> side = std::nullopt) {
    EntryFilter filter;
    filter.bone = bone;
    filter.side = side;
    std::vector<std::string> out;
    for (const CatalogEntry& e : catalog->entries(normalised_filter(filter))) out.push_back(e.path);
    return out;
  };
  const std::string right = "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl";
  const std::string left = "DATA/vakhum_stl/subj006_femur_l_medium.stl";
  EXPECT_EQ(paths("femur_r"), std::vector<std::string>{right});
  EXPECT_EQ(paths("LeftFemur"), std::vector<std::string>{left});
  EXPECT_EQ(paths("femur_r", "r"), std::vector<std::string>{right});
  EXPECT_EQ(paths("femur").size(), 2u);
  EntryFilter contradiction;
  contradiction.bone = "femur_r";
  contradiction.side = "left";
  test::expect_input_error([&] { normalised_filter(contradiction); },
                           "--bone 'femur_r' names the right side, --side the left");
}

TEST_P(CatalogOn, the_kind_comes_from_the_content_wherever_the_file_sits) {
  FixtureTree tree;
  fs::create_directories(tree.root / "DATA" / "vakhum_pgd_invivo");
  write_stl(corner_tetrahedron(), tree.root / "DATA" / "vakhum_pgd_invivo" / "subj006_notes.txt", StlEncoding::ascii);
  index(tree);
  const auto entry = open(tree)->entry("DATA/vakhum_pgd_invivo/subj006_notes.txt");
  ASSERT_TRUE(entry);
  EXPECT_EQ(entry->kind, "mesh");
  EXPECT_EQ(entry->format, "stl");
  EXPECT_EQ(entry->figures["facets"], 4);
}

TEST(Catalog, a_catalog_file_given_elsewhere_leaves_the_tree_untouched) {
  FixtureTree tree;
  const fs::path elsewhere = tree.scratch / "catalogs" / "vakhum.sqlite";
  IndexOptions options;
  options.catalog = elsewhere;
  EXPECT_EQ(index_repository(tree.root, options).entries, 5u);
  EXPECT_TRUE(fs::exists(elsewhere));
  EXPECT_FALSE(fs::exists(tree.root / ".vakhum"));
  EXPECT_TRUE(check_repository(tree.root, options).empty());
}

TEST_P(CatalogOn, an_unchanged_re_index_reads_nothing_and_keeps_the_ids) {
  FixtureTree tree;
  index(tree);
  const auto before = open(tree)->entries();
  const IndexSummary again = index(tree);
  EXPECT_EQ(again.read, 0u);
  EXPECT_EQ(again.unchanged, 5u);
  EXPECT_EQ(again.removed, 0u);
  const auto after = open(tree)->entries();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].id, before[i].id);
    EXPECT_EQ(after[i].sha256, before[i].sha256);
  }
}

TEST_P(CatalogOn, a_re_index_after_one_member_changes_reads_only_that_member_and_keeps_its_id) {
  FixtureTree tree;
  index(tree);
  const std::string path = "DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_landmarks_right.txt";
  const auto before = open(tree)->entry(path);
  ASSERT_TRUE(before);
  write_file_atomically(tree.staging / "landmarks" / "vakhum_subj006_landmarks_right.txt",
                        landmark_table_text() + "4\t2\tRLE\t7.0\t8.0\t9.0\n");
  tree.rezip_landmarks();  // the archive changes; its alignment member does not
  const IndexSummary summary = index(tree);
  EXPECT_EQ(summary.read, 1u);
  EXPECT_EQ(summary.unchanged, 4u);
  const auto entry = open(tree)->entry(path);
  ASSERT_TRUE(entry);
  EXPECT_EQ(entry->figures["landmarks"], 4);
  EXPECT_EQ(entry->id, before->id);
}

TEST_P(CatalogOn, a_removed_file_leaves_the_catalog) {
  FixtureTree tree;
  index(tree);
  fs::remove(tree.root / "DATA/vakhum_stl/subj006_femur_r_full.zip");
  const IndexSummary summary = index(tree);
  EXPECT_EQ(summary.removed, 1u);
  EXPECT_EQ(summary.entries, 4u);
  EXPECT_FALSE(open(tree)->entry("DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl"));
  EntryFilter text;
  text.text = "femur";
  EXPECT_TRUE(open(tree)->entries(text).empty());  // nor its words in the full-text index
}

TEST_P(CatalogOn, an_unreadable_file_is_recorded_as_a_problem_and_the_index_goes_on) {
  FixtureTree tree;
  write_file_atomically(tree.root / "DATA/vakhum_stl/subj006_tibia_r_full.zip", "PK\x03\x04 this archive is cut short");
  write_file_atomically(tree.root / "DATA/vakhum_stl/subj006_patella_r_full.stl", "solid broken\n facet normal 0 0\n");
  const IndexSummary summary = index(tree);
  EXPECT_EQ(summary.entries, 7u);
  ASSERT_EQ(summary.problems.size(), 2u);
  EXPECT_EQ(summary.sections.at("vakhum_stl").problems, 2u);
  const auto catalog = open(tree);
  const auto archive = catalog->entry("DATA/vakhum_stl/subj006_tibia_r_full.zip");
  ASSERT_TRUE(archive);
  EXPECT_NE(archive->problem.find("not a zip archive, or truncated"), std::string::npos) << archive->problem;
  const auto stl = catalog->entry("DATA/vakhum_stl/subj006_patella_r_full.stl");
  ASSERT_TRUE(stl);
  EXPECT_EQ(stl->kind, "mesh");
  EXPECT_EQ(stl->problem.rfind("unreadable: ", 0), 0u) << stl->problem;
}

TEST_P(CatalogOn, a_data_file_without_a_subject_is_a_name_not_understood) {
  FixtureTree tree;
  write_stl(corner_tetrahedron(), tree.root / "DATA/vakhum_stl/femur_r.stl");
  const IndexSummary summary = index(tree);
  ASSERT_EQ(summary.problems.size(), 1u);
  EXPECT_NE(summary.problems[0].find("DATA/vakhum_stl/femur_r.stl: name not understood: no subject"), std::string::npos)
      << summary.problems[0];
}

TEST_P(CatalogOn, check_finds_changed_vanished_and_unindexed_files) {
  FixtureTree tree;
  index(tree);
  EXPECT_TRUE(check_repository(tree.root, options(tree)).empty());
  // Same size, other bytes: only the hash can tell.
  write_file_atomically(tree.root / "DOC" / "VAKHUM-0-How-To-Use.pdf", "%PDF-1.4\n%fake but a PDF by its magiC\n");
  write_file_atomically(tree.root / "DOC" / "VAKHUM-1-Data_Collection_Procedure.pdf", "%PDF-1.4\n");
  fs::remove(tree.root / "DATA/vakhum_stl/subj006_femur_r_full.zip");
  const std::vector<CheckProblem> problems = check_repository(tree.root, options(tree));
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].path, "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl");
  EXPECT_EQ(problems[0].what.rfind("unreadable: ", 0), 0u) << problems[0].what;
  EXPECT_EQ(problems[1].path, "DOC/VAKHUM-0-How-To-Use.pdf");
  EXPECT_EQ(problems[1].what.rfind("changed since the index", 0), 0u) << problems[1].what;
  EXPECT_EQ(problems[2].path, "DOC/VAKHUM-1-Data_Collection_Procedure.pdf");
  EXPECT_EQ(problems[2].what, "not in the catalog: run `vakhum db index`");
}

TEST(Catalog, read_entry_gives_a_members_bytes_and_refuses_a_file_changed_since_the_index) {
  FixtureTree tree;
  index_repository(tree.root);
  const auto catalog = open_catalog(default_catalog_path(tree.root).string(), true);
  const auto member = catalog->entry("DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_landmarks_right.txt");
  ASSERT_TRUE(member);
  EXPECT_EQ(read_entry(tree.root, *member), landmark_table_text());  // the bytes written before zipping
  const auto pdf = catalog->entry("DOC/VAKHUM-0-How-To-Use.pdf");
  ASSERT_TRUE(pdf);
  // Same size, other bytes: only the hash can tell.
  write_file_atomically(tree.root / "DOC" / "VAKHUM-0-How-To-Use.pdf", "%PDF-1.4\n%fake but a PDF by its magiC\n");
  try {
    read_entry(tree.root, *pdf);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("DOC/VAKHUM-0-How-To-Use.pdf: changed since the index (sha256 differs)", 0), 0u)
        << error.what();
  }
}

// The paths of the entries a full-text query finds.
std::vector<std::string> found(const Catalog& catalog, const std::string& query) {
  EntryFilter filter;
  filter.text = query;
  std::vector<std::string> paths;
  for (const CatalogEntry& e : catalog.entries(filter)) paths.push_back(e.path);
  return paths;
}

TEST_P(CatalogOn, filters_take_the_spellings_of_names_and_the_full_text_search_finds_a_task) {
  FixtureTree tree;
  index(tree);
  const auto catalog = open(tree);
  EntryFilter filter;
  filter.subject = "subj006";
  filter.kind = "mesh";
  filter.side = "r";
  const auto meshes = catalog->entries(normalised_filter(filter));
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].path, "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl");
  EntryFilter bone;
  bone.bone = "RightFemur";
  EXPECT_EQ(catalog->entries(normalised_filter(bone)).size(), 1u);
  EntryFilter smoothed;
  smoothed.smoothed = true;
  smoothed.registered_to = "subj025";
  EXPECT_EQ(catalog->entries(normalised_filter(smoothed)).size(), 1u);
  EntryFilter text;
  text.text = "jump";
  const auto jumps = catalog->entries(text);
  ASSERT_EQ(jumps.size(), 1u);
  EXPECT_EQ(jumps[0].facts.task, "jump");
  EXPECT_EQ(jumps[0].path, "DATA/vakhum_pgd_register/subj006-025.zip/smoothed/vakhum_subj006-025jump.pgd");
  // The common cases, the same on both backends: a prefix, words (AND), OR,
  // a phrase, a filter and a query together.
  const std::string femur = "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl";
  EXPECT_EQ(found(*catalog, "femu*"), std::vector<std::string>{femur});
  EXPECT_EQ(found(*catalog, "femur right"), std::vector<std::string>{femur});
  EXPECT_EQ(found(*catalog, "Femur AND full"), std::vector<std::string>{femur});
  EXPECT_TRUE(found(*catalog, "femur left").empty());
  EXPECT_EQ(found(*catalog, "femur OR jump"), (std::vector<std::string>{jumps[0].path, femur}));  // by path
  EXPECT_EQ(found(*catalog, "\"femur r\""), std::vector<std::string>{femur});
  EXPECT_EQ(found(*catalog, "subject006 NOT mesh").size(), 3u);
  text.kind = "pgd";
  text.text = "subject006";
  EXPECT_EQ(catalog->entries(text).size(), 1u);
  EXPECT_THROW(found(*catalog, "femur AND"), InputError);
  EntryFilter left;
  left.side = "left";
  EXPECT_TRUE(catalog->entries(normalised_filter(left)).empty());
  EntryFilter bad;
  bad.side = "up";
  EXPECT_THROW(normalised_filter(bad), InputError);
}

TEST(CatalogPostgres, the_full_text_search_finds_what_sqlite_fts5_finds) {
  if (!test::postgres_available()) VAKHUM_SKIP_OR_FAIL(test::postgres_missing);
  FixtureTree tree;
  write_stl(corner_tetrahedron(), tree.root / "DATA/vakhum_stl/subj006_tibia_l_medium.stl");
  const test::PostgresDatabase database;
  IndexOptions postgres;
  postgres.catalog = database.location();
  index_repository(tree.root);
  index_repository(tree.root, postgres);
  const auto sqlite = open_catalog(default_catalog_path(tree.root).string(), true);
  const auto server = open_catalog(database.location(), true);
  for (const char* query : {"jump", "femu*", "femur right", "femur AND right", "femur OR tibia", "tibia NOT left",
                            "\"femur r\"", "femur_r", "subj006", "subject006 mesh NOT medium", "025*", "vakhum_stl",
                            "(femur OR tibia) AND medium", "mesh OR pgd NOT smoothed", "STL", "\"subj006-025\"",
                            "smoothed + vakhum", "pdf OR alignment OR landmarks", "\"\" OR jump", "doc \"\""}) {
    EXPECT_EQ(found(*server, query), found(*sqlite, query)) << query;
  }
}

TEST_P(CatalogOn, a_catalog_of_a_newer_schema_or_not_a_catalog_is_refused) {
  ScratchDirectory scratch;
  std::string newer, empty;
  if (postgres()) {
    newer = database_->location();
    pqxx::connection c(newer);
    pqxx::work tx(c);
    tx.exec("CREATE TABLE meta(key text PRIMARY KEY, value text NOT NULL)");
    tx.exec("INSERT INTO meta VALUES ('schema_version', '99')");
    tx.commit();
    const test::PostgresDatabase blank;
    try {
      open_catalog(blank.location(), true);
      FAIL() << "an empty database was opened as a catalog";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a vakhum catalog"), std::string::npos) << e.what();
    }
  } else {
    newer = (scratch / "newer.sqlite").string();
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(newer.c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    empty = (scratch / "empty.sqlite").string();
    ASSERT_EQ(sqlite3_open(empty.c_str(), &db), SQLITE_OK);
    sqlite3_close(db);
    EXPECT_THROW(open_catalog(empty, true), InputError);
  }
  try {
    open_catalog(newer, false);
    FAIL() << "a newer catalog was opened";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99 is newer"), std::string::npos) << e.what();
  }
}

// Readers on the threads of one process beside a writer: every read sees
// the catalog before the index run or after it, never between.
TEST_P(CatalogOn, readers_on_many_threads_see_the_catalog_before_or_after_a_write) {
  FixtureTree tree;
  index(tree);
  for (int i = 0; i < 300; ++i) {
    write_file_atomically(tree.root / "DOC" / ("note" + std::to_string(i) + ".txt"), "a note\n");
  }
  const auto catalog = open(tree);
  std::atomic<bool> writing = true;
  std::atomic<int> reads = 0, torn = 0;
  std::vector<std::thread> readers;
  for (int t = 0; t < 6; ++t) {
    readers.emplace_back([&] {
      do {
        const std::size_t n = catalog->entries().size();
        const auto counts = catalog->kind_counts();
        if (n != 5 && n != 305) ++torn;
        if (counts.empty()) ++torn;
        ++reads;
      } while (writing);
    });
  }
  const IndexSummary summary = index(tree);
  writing = false;
  for (std::thread& reader : readers) reader.join();
  EXPECT_EQ(summary.entries, 305u);
  EXPECT_EQ(torn, 0);
  EXPECT_GE(reads, 6);
  EXPECT_EQ(catalog->entries().size(), 305u);
}

// Has the index child process opened its writing transaction? SQLite: its
// hot journal exists. PostgreSQL: its connection is inserting the entries.
bool writing_now(const std::string& location, bool postgres) {
  if (!postgres) return fs::exists(location + "-journal");
  pqxx::connection c(location);
  pqxx::nontransaction tx(c);
  return tx.exec("SELECT 1 FROM pg_stat_activity WHERE datname = current_database() AND state = 'active' "
                 "AND query LIKE 'INSERT INTO entries%'")
             .size() > 0;
}

// SIGKILL while the index writes its transaction: the transaction is rolled
// back (SQLite: the hot journal, at the next open; PostgreSQL: the server,
// when the connection drops), and the catalog is the previous one, whole.
TEST_P(CatalogOn, an_index_killed_midway_leaves_the_previous_catalog_intact) {
  FixtureTree tree;
  index(tree);
  const std::size_t before = open(tree)->entries().size();
  // Enough new files that writing them takes a while.
  for (int i = 0; i < 15000; ++i) {
    const fs::path folder = tree.root / "DATA" / "vakhum_landmarks" / ("subject" + std::to_string(100 + i / 1000));
    if (i % 1000 == 0) fs::create_directories(folder);
    write_file_atomically(folder / ("note" + std::to_string(i) + ".txt"), "a note " + std::to_string(i) + "\n");
  }
  const std::string location = this->location(tree);
  bool killed_in_transaction = false;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(VAKHUM_CLI, VAKHUM_CLI, "db", "index", tree.root.c_str(), "--catalog", location.c_str(), "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (writing_now(location, postgres())) {
      kill(child, SIGKILL);
      killed_in_transaction = true;
      break;
    }
    if (waitpid(child, &status, WNOHANG) == child) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  if (killed_in_transaction) waitpid(child, &status, 0);
  ASSERT_TRUE(killed_in_transaction) << "the index ended before its transaction could be interrupted";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(open(tree, false)->entries().size(), before);  // SQLite: opening for writing rolls the journal back
  if (!postgres()) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(location.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* check = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &check, nullptr);
    ASSERT_EQ(sqlite3_step(check), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(check, 0)), "ok");
    sqlite3_finalize(check);
    sqlite3_close(db);
  }
  // And the next index completes.
  EXPECT_EQ(index(tree).entries, before + 15000);
}

TEST(Catalog, a_location_is_a_postgresql_url_or_connection_string_or_else_a_file) {
  EXPECT_TRUE(is_postgres_location("postgresql://vakhum@db.example.org/vakhum"));
  EXPECT_TRUE(is_postgres_location("postgres://localhost"));
  EXPECT_TRUE(is_postgres_location("host=/tmp dbname=vakhum"));
  EXPECT_TRUE(is_postgres_location("  dbname = vakhum"));
  EXPECT_TRUE(is_postgres_location("service=vakhum"));
  EXPECT_FALSE(is_postgres_location("vakhum/.vakhum/catalog.sqlite"));
  EXPECT_FALSE(is_postgres_location("hosts=1.sqlite"));
  EXPECT_FALSE(is_postgres_location("/data/host=1/catalog.sqlite"));
  EXPECT_FALSE(is_postgres_location("postgresql.sqlite"));
  EXPECT_FALSE(is_postgres_location(""));
}

// A FixtureTree indexed into a database of its own.
struct IndexedOnPostgres {
  FixtureTree tree;
  test::PostgresDatabase database;
  IndexedOnPostgres() {
    IndexOptions options;
    options.catalog = database.location();
    index_repository(tree.root, options);
  }
};

TEST(CatalogPostgres, messages_hide_the_password_and_a_read_only_catalog_refuses_to_write) {
  if (!test::postgres_available()) VAKHUM_SKIP_OR_FAIL(test::postgres_missing);
  const IndexedOnPostgres indexed;
  const test::PostgresDatabase& database = indexed.database;
  // The test cluster trusts its socket's users: any password is accepted.
  const std::string url = database.location();
  ASSERT_TRUE(url.starts_with("postgresql://postgres@")) << url << " (scripts/postgres_cluster.sh's form)";
  const std::string with_password = "postgresql://postgres:s3cret@" + url.substr(url.find('@') + 1);
  const auto catalog = open_catalog(with_password, true);
  EXPECT_EQ(catalog->location().find("s3cret"), std::string::npos) << catalog->location();
  EXPECT_NE(catalog->location().find("postgres:***@"), std::string::npos) << catalog->location();
  EXPECT_EQ(catalog->entries().size(), 5u);
  try {
    catalog->apply({});
    FAIL() << "a read-only catalog was written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("opened read-only"), std::string::npos) << e.what();
  }
  try {
    open_catalog("host=/nonexistent-folder password='a b' dbname=none", true);
    FAIL() << "a catalog on no server was opened";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find("a b"), std::string::npos) << message;
    EXPECT_NE(message.find("password=***"), std::string::npos) << message;
    EXPECT_NE(message.find("cannot reach the PostgreSQL catalog"), std::string::npos) << message;
  }
}

// A pooled connection that the server ended (a restart, an administrator)
// is replaced: the next call succeeds on a new connection.
TEST(CatalogPostgres, a_connection_the_server_ended_is_replaced) {
  if (!test::postgres_available()) VAKHUM_SKIP_OR_FAIL(test::postgres_missing);
  const IndexedOnPostgres indexed;
  const test::PostgresDatabase& database = indexed.database;
  const auto catalog = open_catalog(database.location(), true);
  ASSERT_EQ(catalog->entries().size(), 5u);
  pqxx::connection admin(test::postgres_cluster());
  const pqxx::result ended = pqxx::nontransaction(admin).exec(
      "SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE datname = '" + database.name() + "'");
  ASSERT_GE(ended.size(), 1u);  // the catalog's pooled connection (and the index's, if not gone yet)
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(catalog->entries().size(), 5u);
}

}  // namespace
}  // namespace vakhum
