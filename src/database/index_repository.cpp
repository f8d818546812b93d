// Indexing and checking a repository tree (see index_repository.h).
#include "vakhum/database/index_repository.h"

#include <sys/stat.h>

#include <algorithm>
#include <unordered_set>

#include "vakhum/database/entry_content.h"
#include "vakhum/io/parallel.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"
#include "vakhum/io/zip_archive.h"

namespace vakhum {
namespace fs = std::filesystem;
namespace {

// A file of the tree as the walk finds it.
struct TreeFile {
  std::string path;  // relative, '/'-separated
  FileStamp stamp;
  bool archive = false;
};

// Every regular file under `root`, but hidden ones and the folder of the
// catalog's file (none for a catalog on a server).
std::vector<TreeFile> walk_tree(const fs::path& root, const fs::path& catalog_file) {
  std::error_code error;
  const fs::path catalog_folder =
      catalog_file.empty() ? fs::path() : fs::weakly_canonical(catalog_file.parent_path(), error);
  std::vector<TreeFile> files;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, error), end;
  if (error) throw InputError(root.string() + ": cannot read the folder: " + error.message());
  for (; it != end; it.increment(error)) {
    if (error) throw InputError(root.string() + ": folder not read to the end: " + error.message());
    const fs::path& path = it->path();
    if (path.filename().string().starts_with(".")) {
      if (it->is_directory(error)) it.disable_recursion_pending();
      continue;
    }
    if (!catalog_folder.empty() && it->is_directory(error) && fs::weakly_canonical(path, error) == catalog_folder) {
      it.disable_recursion_pending();
      continue;
    }
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) continue;
    const auto mtime = static_cast<std::int64_t>(status.st_mtim.tv_sec) * 1000000000 + status.st_mtim.tv_nsec;
    files.push_back({path.lexically_relative(root).generic_string(),
                     {static_cast<std::uint64_t>(status.st_size), mtime},
                     has_zip_extension(path)});
  }
  std::sort(files.begin(), files.end(), [](const TreeFile& a, const TreeFile& b) { return a.path < b.path; });
  return files;
}

// An entry to read: a loose file or a member, with what tells it unchanged.
struct Pending {
  CatalogEntry entry;   // path, archive, bytes, mtime_ns, crc set
  std::string problem;  // set when it must not be read (an unsafe member name, an unreadable archive)
};

// The members of an archive as entries to read; `ok` false when the archive
// itself cannot be read (it then stands as one entry with the problem).
std::vector<Pending> archive_members(const fs::path& root, const TreeFile& file) {
  std::vector<Pending> out;
  std::vector<ZipMember> members;
  try {
    members = list_zip_members(root / file.path);
  } catch (const ParseError& e) {
    Pending whole;
    whole.entry.path = file.path;
    whole.entry.bytes = file.stamp.bytes;
    whole.entry.mtime_ns = file.stamp.mtime_ns;
    whole.problem = std::string("unreadable: ") + e.what();
    out.push_back(std::move(whole));
    return out;
  }
  for (const ZipMember& member : members) {
    if (member.is_folder()) continue;
    Pending pending;
    pending.entry.path = file.path + "/" + member.name;
    pending.entry.archive = file.path;
    pending.entry.bytes = member.size;
    pending.entry.mtime_ns = member.mtime * 1000000000;
    pending.entry.crc = member.crc;
    if (!is_safe_member_name(member.name)) {
      pending.problem = "unreadable: unsafe member name (absolute, or with '..', '\\' or a drive letter)";
    }
    out.push_back(std::move(pending));
  }
  return out;
}

// Reads one entry: its bytes, hash, content and facts.
CatalogEntry read_pending(const fs::path& root, Pending pending) {
  CatalogEntry entry = std::move(pending.entry);
  entry.facts = name_facts(entry.path);
  if (!pending.problem.empty()) {
    entry.problem = pending.problem;
    return entry;
  }
  const fs::path input = root / entry.path;
  std::string bytes;
  try {
    bytes = read_file(input);
  } catch (const std::exception& e) {
    entry.problem = std::string("unreadable: ") + e.what();
    return entry;
  }
  entry.bytes = bytes.size();
  entry.sha256 = sha256_hex(bytes);
  const InputBytesScope once(input, bytes);  // the readers reuse these bytes: one read per entry
  EntryContent content = read_entry_content(input, bytes, entry.facts);
  entry.kind = std::move(content.kind);
  entry.format = std::move(content.format);
  entry.figures = std::move(content.figures);
  entry.problem = std::move(content.problem);
  entry.facts = name_facts(entry.path, entry.kind);  // the kind settles words such as "up"
  if (entry.problem.empty()) entry.problem = name_problem(entry);
  return entry;
}

std::string catalog_of(const fs::path& root, const IndexOptions& options) {
  return options.catalog.empty() ? default_catalog_path(root).string() : options.catalog;
}

bool same(const CatalogEntry& a, const CatalogEntry& b) {
  return a.bytes == b.bytes && a.mtime_ns == b.mtime_ns && a.crc == b.crc;
}

}  // namespace

std::string name_problem(const CatalogEntry& entry) {
  if (entry.kind == "doc" || entry.kind == "other" || entry.facts.section == "doc") return {};
  if (!entry.facts.subject) return "name not understood: no subject (subjNNN or subjectNNN) in the path";
  if (entry.kind == "mesh" && !entry.facts.bone && !entry.facts.table2_bone) {
    return "name not understood: no bone name (femur_r, tibia_l, ...) in the path";
  }
  if (entry.facts.section == "vakhum_pgd_register" && !entry.facts.registered_to) {
    return "name not understood: no registered pair (subjNNN-NNN) in the path";
  }
  return {};
}

IndexSummary index_repository(const fs::path& root, const IndexOptions& options) {
  std::error_code error;
  if (!fs::is_directory(root, error)) throw InputError(root.string() + ": not a folder");
  const std::unique_ptr<Catalog> catalog = open_catalog(catalog_of(root, options), false);
  const std::map<std::string, FileStamp> previous_files = catalog->file_stamps();

  // 1. What changed since the last run. A file (archive or loose) with the
  // stamp of the last run keeps its entries unread; in a changed archive,
  // each member is compared with its own entry.
  Catalog::Update update;
  update.root = fs::absolute(root).lexically_normal().string();
  std::vector<Pending> pending;
  for (const TreeFile& file : walk_tree(root, catalog->file())) {
    update.files[file.path] = file.stamp;
    const auto before = previous_files.find(file.path);
    const bool unchanged = before != previous_files.end() && before->second.bytes == file.stamp.bytes &&
                           before->second.mtime_ns == file.stamp.mtime_ns;
    if (unchanged) {
      update.keep_paths.push_back(file.path);  // a loose file, or an unreadable archive standing as one entry
      if (file.archive) update.keep_archives.push_back(file.path);
      continue;
    }
    if (!file.archive) {
      Pending loose;
      loose.entry.path = file.path;
      loose.entry.bytes = file.stamp.bytes;
      loose.entry.mtime_ns = file.stamp.mtime_ns;
      pending.push_back(std::move(loose));
      continue;
    }
    const std::map<std::string, CatalogEntry> members_before = catalog->member_stamps(file.path);
    for (Pending& member : archive_members(root, file)) {
      const auto it = members_before.find(member.entry.path);
      if (member.problem.empty() && it != members_before.end() && same(it->second, member.entry)) {
        update.keep_paths.push_back(member.entry.path);
      } else {
        pending.push_back(std::move(member));
      }
    }
  }

  // 2. Read what changed, on every core.
  update.changed.resize(pending.size());
  parallel_for(
      pending.size(), options.threads,
      [&](std::size_t i, std::size_t) { update.changed[i] = read_pending(root, std::move(pending[i])); },
      options.progress);

  // 3. One transaction.
  IndexSummary summary;
  summary.catalog = catalog->location();
  summary.removed = catalog->apply(update);
  for (const Catalog::KindCount& count : catalog->kind_counts()) {
    SectionSummary& section = summary.sections[count.section];
    section.entries += count.entries;
    section.kinds[count.kind] += count.entries;
    section.problems += count.problems;
    summary.entries += count.entries;
  }
  summary.problems = catalog->problems();
  summary.read = update.changed.size();
  summary.unchanged = summary.entries - update.changed.size();
  return summary;
}

std::vector<CheckProblem> check_repository(const fs::path& root, const IndexOptions& options) {
  const std::unique_ptr<const Catalog> catalog = open_catalog(catalog_of(root, options), true);
  const std::vector<CatalogEntry> entries = catalog->entries();
  std::vector<std::vector<CheckProblem>> found(entries.size());
  parallel_for(
      entries.size(), options.threads,
      [&](std::size_t i, std::size_t) {
        const CatalogEntry& e = entries[i];
        if (!e.problem.empty()) found[i].push_back({e.path, e.problem});
        if (e.sha256.empty()) return;  // never read: its problem says why
        try {
          const std::string bytes = read_file(root / e.path);
          const std::string sha = sha256_hex(bytes);
          if (bytes.size() != e.bytes || sha != e.sha256) {
            found[i].push_back({e.path, "changed since the index: " + std::to_string(bytes.size()) +
                                            " bytes, sha256 " + sha + " (indexed: " + std::to_string(e.bytes) +
                                            " bytes, sha256 " + e.sha256 + ")"});
          }
        } catch (const std::exception& ex) {
          found[i].push_back({e.path, std::string("unreadable: ") + ex.what()});
        }
      },
      options.progress);
  std::vector<CheckProblem> problems;
  for (auto& list : found) problems.insert(problems.end(), list.begin(), list.end());

  // Files and members that the index has not seen.
  std::unordered_set<std::string> known;
  for (const CatalogEntry& e : entries) known.insert(e.path);
  for (const TreeFile& file : walk_tree(root, catalog->file())) {
    if (!file.archive) {
      if (known.count(file.path) == 0) problems.push_back({file.path, "not in the catalog: run `vakhum db index`"});
      continue;
    }
    if (known.count(file.path) != 0) continue;  // an unreadable archive, already listed
    for (const Pending& member : archive_members(root, file)) {
      if (known.count(member.entry.path) == 0) {
        problems.push_back({member.entry.path, "not in the catalog: run `vakhum db index`"});
      }
    }
  }
  std::sort(problems.begin(), problems.end(),
            [](const CheckProblem& a, const CheckProblem& b) { return a.path < b.path; });
  return problems;
}

}  // namespace vakhum
