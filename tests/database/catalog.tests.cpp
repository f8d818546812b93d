// The catalog of a repository tree (guide chapter I): index, incremental
// re-index, problems, check, filters, an interrupted index. Trees are built
// here from the library's own writers and zipped with Python's zipfile (an
// independent zip writer); hashes are checked against Python's hashlib.
#include "vakhum/database/index_repository.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "../imaging/python_check.h"
#include "../surface/scratch_directory.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/surface/stl.h"

namespace vakhum {
namespace {
namespace fs = std::filesystem;

TriMesh tetrahedron() {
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
struct Tree {
  ScratchDirectory scratch;
  fs::path root = scratch / "vakhum";
  fs::path staging = scratch / "staging";

  Tree() {
    fs::create_directories(root / "DOC");
    write_file_atomically(root / "DOC" / "VAKHUM-0-How-To-Use.pdf", "%PDF-1.4\n%fake but a PDF by its magic\n");
    fs::create_directories(staging / "stl");
    write_stl(tetrahedron(), staging / "stl" / "femur_r.stl");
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

TEST(Catalog, a_tree_gets_one_entry_per_loose_file_and_archive_member_with_kind_facts_and_figures) {
  Tree tree;
  const IndexSummary summary = index_repository(tree.root);
  EXPECT_EQ(summary.entries, 5u);
  EXPECT_EQ(summary.read, 5u);
  EXPECT_TRUE(summary.problems.empty()) << summary.problems.front();
  EXPECT_TRUE(fs::exists(tree.root / ".vakhum" / "catalog.sqlite"));

  const Catalog catalog(default_catalog_path(tree.root), true);
  const std::vector<CatalogEntry> entries = catalog.entries();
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
}

TEST(Catalog, the_kind_comes_from_the_content_wherever_the_file_sits) {
  Tree tree;
  fs::create_directories(tree.root / "DATA" / "vakhum_pgd_invivo");
  write_stl(tetrahedron(), tree.root / "DATA" / "vakhum_pgd_invivo" / "subj006_notes.txt", StlEncoding::ascii);
  index_repository(tree.root);
  const Catalog catalog(default_catalog_path(tree.root), true);
  const auto entry = catalog.entry("DATA/vakhum_pgd_invivo/subj006_notes.txt");
  ASSERT_TRUE(entry);
  EXPECT_EQ(entry->kind, "mesh");
  EXPECT_EQ(entry->format, "stl");
  EXPECT_EQ(entry->figures["facets"], 4);
}

TEST(Catalog, a_catalog_given_elsewhere_leaves_the_tree_untouched) {
  Tree tree;
  const fs::path elsewhere = tree.scratch / "catalogs" / "vakhum.sqlite";
  IndexOptions options;
  options.catalog = elsewhere;
  EXPECT_EQ(index_repository(tree.root, options).entries, 5u);
  EXPECT_TRUE(fs::exists(elsewhere));
  EXPECT_FALSE(fs::exists(tree.root / ".vakhum"));
  EXPECT_TRUE(check_repository(tree.root, options).empty());
}

TEST(Catalog, an_unchanged_re_index_reads_nothing_and_keeps_the_ids) {
  Tree tree;
  index_repository(tree.root);
  const auto before = Catalog(default_catalog_path(tree.root), true).entries();
  const IndexSummary again = index_repository(tree.root);
  EXPECT_EQ(again.read, 0u);
  EXPECT_EQ(again.unchanged, 5u);
  EXPECT_EQ(again.removed, 0u);
  const auto after = Catalog(default_catalog_path(tree.root), true).entries();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].id, before[i].id);
    EXPECT_EQ(after[i].sha256, before[i].sha256);
  }
}

TEST(Catalog, a_re_index_after_one_member_changes_reads_only_that_member) {
  Tree tree;
  index_repository(tree.root);
  write_file_atomically(tree.staging / "landmarks" / "vakhum_subj006_landmarks_right.txt",
                        landmark_table_text() + "4\t2\tRLE\t7.0\t8.0\t9.0\n");
  tree.rezip_landmarks();  // the archive changes; its alignment member does not
  const IndexSummary summary = index_repository(tree.root);
  EXPECT_EQ(summary.read, 1u);
  EXPECT_EQ(summary.unchanged, 4u);
  const auto entry =
      Catalog(default_catalog_path(tree.root), true).entry("DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_landmarks_right.txt");
  ASSERT_TRUE(entry);
  EXPECT_EQ(entry->figures["landmarks"], 4);
}

TEST(Catalog, a_removed_file_leaves_the_catalog) {
  Tree tree;
  index_repository(tree.root);
  fs::remove(tree.root / "DATA/vakhum_stl/subj006_femur_r_full.zip");
  const IndexSummary summary = index_repository(tree.root);
  EXPECT_EQ(summary.removed, 1u);
  EXPECT_EQ(summary.entries, 4u);
  EXPECT_FALSE(Catalog(default_catalog_path(tree.root), true).entry("DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl"));
}

TEST(Catalog, an_unreadable_file_is_recorded_as_a_problem_and_the_index_goes_on) {
  Tree tree;
  write_file_atomically(tree.root / "DATA/vakhum_stl/subj006_tibia_r_full.zip", "PK\x03\x04 this archive is cut short");
  write_file_atomically(tree.root / "DATA/vakhum_stl/subj006_patella_r_full.stl", "solid broken\n facet normal 0 0\n");
  const IndexSummary summary = index_repository(tree.root);
  EXPECT_EQ(summary.entries, 7u);
  ASSERT_EQ(summary.problems.size(), 2u);
  const Catalog catalog(default_catalog_path(tree.root), true);
  const auto archive = catalog.entry("DATA/vakhum_stl/subj006_tibia_r_full.zip");
  ASSERT_TRUE(archive);
  EXPECT_NE(archive->problem.find("not a zip archive, or truncated"), std::string::npos) << archive->problem;
  const auto stl = catalog.entry("DATA/vakhum_stl/subj006_patella_r_full.stl");
  ASSERT_TRUE(stl);
  EXPECT_EQ(stl->kind, "mesh");
  EXPECT_EQ(stl->problem.rfind("unreadable: ", 0), 0u) << stl->problem;
}

TEST(Catalog, a_data_file_without_a_subject_is_a_name_not_understood) {
  Tree tree;
  write_stl(tetrahedron(), tree.root / "DATA/vakhum_stl/femur_r.stl");
  const IndexSummary summary = index_repository(tree.root);
  ASSERT_EQ(summary.problems.size(), 1u);
  EXPECT_NE(summary.problems[0].find("DATA/vakhum_stl/femur_r.stl: name not understood: no subject"), std::string::npos)
      << summary.problems[0];
}

TEST(Catalog, check_finds_changed_vanished_and_unindexed_files) {
  Tree tree;
  index_repository(tree.root);
  EXPECT_TRUE(check_repository(tree.root).empty());
  // Same size, other bytes: only the hash can tell.
  write_file_atomically(tree.root / "DOC" / "VAKHUM-0-How-To-Use.pdf", "%PDF-1.4\n%fake but a PDF by its magiC\n");
  write_file_atomically(tree.root / "DOC" / "VAKHUM-1-Data_Collection_Procedure.pdf", "%PDF-1.4\n");
  fs::remove(tree.root / "DATA/vakhum_stl/subj006_femur_r_full.zip");
  const std::vector<CheckProblem> problems = check_repository(tree.root);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].path, "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl");
  EXPECT_EQ(problems[0].what.rfind("unreadable: ", 0), 0u) << problems[0].what;
  EXPECT_EQ(problems[1].path, "DOC/VAKHUM-0-How-To-Use.pdf");
  EXPECT_EQ(problems[1].what.rfind("changed since the index", 0), 0u) << problems[1].what;
  EXPECT_EQ(problems[2].path, "DOC/VAKHUM-1-Data_Collection_Procedure.pdf");
  EXPECT_EQ(problems[2].what, "not in the catalog: run `vakhum db index`");
}

TEST(Catalog, filters_take_the_spellings_of_names_and_the_full_text_search_finds_a_task) {
  Tree tree;
  index_repository(tree.root);
  const Catalog catalog(default_catalog_path(tree.root), true);
  EntryFilter filter;
  filter.subject = "subj006";
  filter.kind = "mesh";
  filter.side = "r";
  const auto meshes = catalog.entries(normalised_filter(filter));
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].path, "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl");
  EntryFilter bone;
  bone.bone = "RightFemur";
  EXPECT_EQ(catalog.entries(normalised_filter(bone)).size(), 1u);
  EntryFilter text;
  text.text = "jump";
  const auto jumps = catalog.entries(text);
  ASSERT_EQ(jumps.size(), 1u);
  EXPECT_EQ(jumps[0].facts.task, "jump");
  EntryFilter left;
  left.side = "left";
  EXPECT_TRUE(catalog.entries(normalised_filter(left)).empty());
  EntryFilter bad;
  bad.side = "up";
  EXPECT_THROW(normalised_filter(bad), InputError);
}

TEST(Catalog, a_catalog_of_a_newer_schema_or_not_a_catalog_is_refused) {
  ScratchDirectory scratch;
  const fs::path file = scratch / "newer.sqlite";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  try {
    Catalog catalog(file, false);
    FAIL() << "a newer catalog was opened";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99 is newer"), std::string::npos) << e.what();
  }
  const fs::path empty = scratch / "empty.sqlite";
  ASSERT_EQ(sqlite3_open(empty.c_str(), &db), SQLITE_OK);
  sqlite3_close(db);
  EXPECT_THROW(Catalog(empty, true), InputError);
}

// SIGKILL while the index writes its transaction: the next open rolls the
// journal back, and the catalog is the previous one, whole.
TEST(Catalog, an_index_killed_midway_leaves_the_previous_catalog_intact) {
  Tree tree;
  index_repository(tree.root);
  const std::size_t before = Catalog(default_catalog_path(tree.root), true).entries().size();
  // Enough new files that writing them takes a while.
  for (int i = 0; i < 15000; ++i) {
    const fs::path folder = tree.root / "DATA" / "vakhum_landmarks" / ("subject" + std::to_string(100 + i / 1000));
    if (i % 1000 == 0) fs::create_directories(folder);
    write_file_atomically(folder / ("note" + std::to_string(i) + ".txt"), "a note " + std::to_string(i) + "\n");
  }
  const fs::path journal = tree.root / ".vakhum" / "catalog.sqlite-journal";
  bool killed_in_transaction = false;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(VAKHUM_CLI, VAKHUM_CLI, "db", "index", tree.root.c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(journal)) {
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
  {
    const Catalog reopened(default_catalog_path(tree.root), false);  // rolls the hot journal back
    EXPECT_EQ(reopened.entries().size(), before);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(default_catalog_path(tree.root).c_str(), &db), SQLITE_OK);
  sqlite3_stmt* check = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &check, nullptr);
  ASSERT_EQ(sqlite3_step(check), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(check, 0)), "ok");
  sqlite3_finalize(check);
  sqlite3_close(db);
  // And the next index completes.
  EXPECT_EQ(index_repository(tree.root).entries, before + 15000);
}

}  // namespace
}  // namespace vakhum
