#include "vakhum/io/atomic_output.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <random>
#include <system_error>

#include "vakhum/io/ascii_case.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace fs = std::filesystem;
namespace {

std::string system_message() { return std::strerror(errno); }

std::string random_suffix() {
  std::random_device random;
  return std::to_string(random());
}

// The folder a destination's name is resolved in ("." for a bare name).
fs::path parent_folder(const fs::path& destination) {
  const fs::path parent = destination.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// The nearest folder at or above `folder` that exists (or a non-folder
// that blocks the path), and whether it is `folder` itself.
fs::path nearest_existing(const fs::path& folder) {
  std::error_code error;
  fs::path probe = folder;
  while (!fs::exists(probe, error)) {
    const fs::path up = probe.parent_path();
    if (up.empty() || up == probe) return ".";
    probe = up;
  }
  return probe;
}

[[noreturn]] void refuse(const fs::path& destination, const std::string& why) {
  throw OutputPathError(destination.string() + ": " + why);
}

void check_writable_folder(const fs::path& destination, const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) refuse(destination, "'" + folder.string() + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    refuse(destination, "cannot write in the folder '" + folder.string() + "': " + system_message());
  }
}

// The staging folder's place for `destination`: its folder, or the nearest
// existing folder above it when the missing ones are to be created.
fs::path staging_home(const fs::path& destination, const OutputRules& rules) {
  const fs::path parent = parent_folder(destination);
  return rules.create_parents ? nearest_existing(parent) : parent;
}

// A folder destination without its trailing '/'.
fs::path without_slash(const fs::path& destination, const OutputRules& rules) {
  return rules.folder && !destination.has_filename() ? destination.parent_path() : destination;
}

// Two names for one file ("a/../b.png", "./b.png") are one destination.
fs::path identity(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::weakly_canonical(fs::absolute(path, error), error);
  if (error) absolute = fs::absolute(path, error).lexically_normal();
  return absolute;
}

}  // namespace

void check_output_path(const fs::path& named, const OutputRules& rules) {
  if (named.empty()) throw OutputPathError("an output path is empty");
  const fs::path destination = without_slash(named, rules);
  try {
    if (archive_location(destination)) {  // guide chapter I: archives are read in place, never written
      refuse(destination, "cannot write into a zip archive: give a plain output path");
    }
  } catch (const ParseError&) {  // "x.zip/../y"
    refuse(destination, "cannot write into a zip archive: give a plain output path");
  }
  std::error_code error;
  const fs::file_status status = fs::status(destination, error);
  if (rules.folder) {
    if (fs::exists(status) && !fs::is_directory(status)) refuse(destination, "exists and is not a folder");
    if (fs::is_directory(status) && !rules.folder_marker.empty() &&
        !fs::exists(destination / rules.folder_marker, error)) {
      refuse(destination, "exists and is not an earlier output (no " + rules.folder_marker +
                              " in it); refusing to replace it");
    }
  } else {
    if (fs::is_directory(status)) refuse(destination, "is a folder: give a file name");
    if (!destination.has_filename()) refuse(destination, "names a folder: give a file name");
  }
  if (!rules.extensions.empty()) {
    const std::string name = ascii_lower(destination.filename().string());
    const bool known = std::any_of(rules.extensions.begin(), rules.extensions.end(), [&](const std::string& e) {
      return name.size() > e.size() && name.ends_with(ascii_lower(e));
    });
    if (!known) {
      std::string list;
      for (const std::string& e : rules.extensions) list += (list.empty() ? "" : ", ") + e;
      const std::string extension = destination.extension().string();
      refuse(destination, (extension.empty() ? std::string("no file extension")
                                             : "unknown output format '" + extension + "'") +
                              ": expected " + list);
    }
  }
  const fs::path parent = parent_folder(destination);
  if (fs::exists(parent, error)) {
    check_writable_folder(destination, parent);
    return;
  }
  if (!rules.create_parents) refuse(destination, "no such folder '" + parent.string() + "'");
  check_writable_folder(destination, nearest_existing(parent));
}

void check_output_folder(const fs::path& folder, bool create_parents) {
  if (folder.empty()) throw OutputPathError("an output folder is empty");
  std::error_code error;
  const fs::path target = folder.has_filename() ? folder : folder.parent_path();
  if (fs::exists(target, error)) {
    if (!fs::is_directory(target, error)) refuse(target, "exists and is not a folder");
    check_writable_folder(target, target);
    return;
  }
  // A folder to be made: the same rules as a file in its parent.
  check_output_path(target, {.create_parents = create_parents, .folder = true});
}

AtomicOutput::AtomicOutput(fs::path destination) : destination_(std::move(destination)) {
  const std::string suffix = random_suffix();
  temporary_ = destination_;
  temporary_ += "." + suffix + ".tmp";
  file_ = std::fopen(temporary_.c_str(), "wbx");
  if (file_ == nullptr) {
    const int error = errno;
    check_output_path(destination_);  // throws, saying why, for a destination that cannot be written
    throw std::runtime_error(destination_.string() + ": cannot create output file: " + std::strerror(error));
  }
  // Small writes are buffered; large ones (the CSV writers' blocks) go
  // straight to the file without a copy.
  std::setvbuf(file_, nullptr, _IOFBF, 64 << 10);
}

AtomicOutput::~AtomicOutput() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicOutput::write(std::string_view bytes) {
  if (file_ == nullptr) throw std::logic_error("AtomicOutput::write after commit");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error(destination_.string() + ": write failed: " + system_message());
  }
}

void AtomicOutput::commit() {
  if (file_ == nullptr) throw std::logic_error("AtomicOutput::commit called twice");
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code error;
  if (!flushed || !closed) {
    fs::remove(temporary_, error);
    throw std::runtime_error(destination_.string() + ": write failed: " + system_message());
  }
  fs::rename(temporary_, destination_, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
    throw std::runtime_error(destination_.string() + ": cannot rename output into place: " + error.message());
  }
}

void write_file_atomically(const fs::path& destination, std::string_view bytes) {
  AtomicOutput out(destination);
  out.write(bytes);
  out.commit();
}

// --- OutputSet ---------------------------------------------------------------

OutputSet::~OutputSet() {
  for (const auto& [home, staging] : staging_) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
  }
}

fs::path OutputSet::add(const fs::path& named, const OutputRules& rules) {
  if (committed_) throw std::logic_error("OutputSet::add after commit");
  check_output_path(named, rules);
  const fs::path destination = without_slash(named, rules);
  const fs::path id = identity(destination);
  for (const Entry& entry : entries_) {
    if (identity(entry.destination) == id) {
      refuse(destination, "given twice as an output (also as " + entry.destination.string() + ")");
    }
  }
  const fs::path home = staging_home(destination, rules);
  auto found = staging_.find(home);
  if (found == staging_.end()) {
    const std::string suffix = random_suffix();
    const fs::path staging = home / (".vakhum-" + suffix + ".tmp");
    std::error_code error;
    if (!fs::create_directory(staging, error)) {
      throw std::runtime_error(staging.string() + ": cannot create a staging folder for " + destination.string() +
                               ": " + (error ? error.message() : "it exists"));
    }
    found = staging_.emplace(home, staging).first;
  }
  const fs::path slot = found->second / std::to_string(entries_.size());
  std::error_code error;
  fs::create_directory(slot, error);
  if (error) throw std::runtime_error(slot.string() + ": cannot create folder: " + error.message());
  entries_.push_back({destination, slot / destination.filename(), slot.string() + ".old", rules.folder});
  return entries_.back().staged;
}

void OutputSet::commit() {
  if (committed_) throw std::logic_error("OutputSet::commit called twice");
  committed_ = true;
  std::vector<fs::path> created;  // folders made here, deepest last
  struct Done {
    const Entry* entry;
    bool had_old;      // the old destination waits at entry->backup
    bool old_linked;   // ... as a hard link (a file renamed over), not moved aside
  };
  std::vector<Done> done;
  const auto roll_back = [&] {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      std::error_code ignored;
      const Entry& e = *it->entry;
      if (!it->had_old) {
        fs::rename(e.destination, e.staged, ignored);
      } else if (it->old_linked) {
        fs::rename(e.backup, e.destination, ignored);  // the old file over the new one
      } else {
        fs::rename(e.destination, e.staged, ignored);
        fs::rename(e.backup, e.destination, ignored);
      }
    }
    for (auto it = created.rbegin(); it != created.rend(); ++it) {
      std::error_code ignored;
      fs::remove(*it, ignored);  // only if still empty
    }
  };
  const auto fail = [&](const Entry& e, const std::string& what, const std::error_code& error) {
    roll_back();
    throw std::runtime_error(e.destination.string() + ": " + what + ": " + error.message() +
                             "; no output of this run was kept");
  };

  for (const Entry& e : entries_) {
    std::error_code error;
    if (!fs::exists(fs::symlink_status(e.staged, error))) continue;  // never written
    // 1. The folders above it.
    const fs::path parent = parent_folder(e.destination);
    if (!fs::exists(parent, error)) {
      std::vector<fs::path> missing;
      for (fs::path p = parent; !p.empty() && !fs::exists(p, error); p = p.parent_path()) missing.push_back(p);
      for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (!fs::create_directory(*it, error) && error) fail(e, "cannot create folder " + it->string(), error);
        created.push_back(*it);
      }
    }
    // 2. The old destination kept aside, then the new one into place.
    Done step{&e, false, false};
    const fs::file_status old = fs::symlink_status(e.destination, error);
    if (fs::exists(old)) {
      // What was checked at add() may have changed since: never replace a
      // folder by a file, or a file by a folder.
      if (e.folder != fs::is_directory(old)) {
        fail(e, "cannot replace it", std::make_error_code(e.folder ? std::errc::not_a_directory : std::errc::is_a_directory));
      }
      step.had_old = true;
      if (!e.folder) {
        fs::create_hard_link(e.destination, e.backup, error);
        step.old_linked = !error;
      }
      if (!step.old_linked) {
        fs::rename(e.destination, e.backup, error);
        if (error) fail(e, "cannot move the earlier output aside", error);
      }
    }
    fs::rename(e.staged, e.destination, error);
    if (error) {
      if (step.had_old && !step.old_linked) {
        std::error_code ignored;
        fs::rename(e.backup, e.destination, ignored);
      }
      fail(e, "cannot rename the output into place", error);
    }
    done.push_back(step);
  }
  // 3. Everything is in place: the old versions go with the staging folders.
  for (const auto& [home, staging] : staging_) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
  }
  staging_.clear();
}

std::vector<fs::path> OutputSet::destinations() const {
  std::vector<fs::path> result;
  for (const Entry& e : entries_) result.push_back(e.destination);
  return result;
}

}  // namespace vakhum
