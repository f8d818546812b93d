#pragma once
// Output files that never exist half-written, and commands whose outputs
// appear together or not at all.
//
// One file: data goes to a temporary file next to the destination; commit()
// flushes it and renames it over the destination. If commit() is never
// reached (an exception, an early return) the temporary file is removed and
// the destination is left untouched.
//
//   AtomicOutput out("poses.csv");
//   out.write("frame,time\n");
//   out.commit();
//
// Several files (a PNG and its SVG, a folder of bones): every destination is
// checked before any work, each is written under a staging name, and
// commit() moves them all into place; a failure anywhere leaves every
// destination as it was.
//
//   OutputSet outputs;
//   const auto png = outputs.add("slice.png", {.extensions = {".png"}});  // checked now
//   const auto svg = outputs.add("slice.svg", {.extensions = {".svg"}});
//   ... read the inputs, then write_png(png, ...), write_svg(svg, ...) ...
//   outputs.commit();                                                    // both, or neither

#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// A destination that cannot be written as it is named: its folder is
/// missing, is not a folder or is read-only, it lies inside a zip archive
/// (archives are read in place, never written), its name gives no format
/// the writer knows, it names a folder where a file is expected, or it is
/// given twice. A mistake of the command line (the CLI exits 2), found
/// before any input is read. The message begins with the destination.
class OutputPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a destination may be.
struct OutputRules {
  /// Accepted endings of the file name, e.g. {".png"} or {".nii", ".nii.gz"}
  /// (compared without regard to case); empty: any name.
  std::vector<std::string> extensions = {};
  /// Create the missing folders above the destination (the CLI's --mkdir).
  /// OutputSet creates them at commit(), so that a failed run leaves none.
  bool create_parents = false;
  /// The destination is a folder written whole (a VTK series), replaced
  /// whole at commit().
  bool folder = false;
  /// For a folder: an existing folder is replaced only if it holds this
  /// file (an earlier output of the same command); empty: any folder.
  std::string folder_marker = {};
};

/// Checks that `destination` can be written under `rules`; throws
/// OutputPathError saying why not. Writes nothing.
void check_output_path(const std::filesystem::path& destination, const OutputRules& rules = {});

/// Checks a folder that a command writes its files into: an existing,
/// writable folder, or one that can be made (its parent exists and is
/// writable; with create_parents, the nearest existing folder above it).
/// Throws OutputPathError saying why not. Creates nothing: the files are
/// added to an OutputSet with create_parents, which makes it at commit().
void check_output_folder(const std::filesystem::path& folder, bool create_parents = false);

class AtomicOutput {
 public:
  /// Creates the temporary file; throws OutputPathError (check_output_path)
  /// for a destination that cannot be written, std::runtime_error naming
  /// the path for any other failure.
  explicit AtomicOutput(std::filesystem::path destination);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Appends bytes; throws std::runtime_error on a write error (disk full).
  void write(std::string_view bytes);
  /// Flushes, closes and renames onto the destination.
  void commit();

  const std::filesystem::path& destination() const { return destination_; }

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
};

/// Writes a whole file atomically.
void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes);

/// The outputs of one command, committed together.
///
/// add() checks a destination (check_output_path, and that no other output
/// of the set has the same path) and returns the path to write it at: the
/// same file name in a hidden staging folder (".vakhum-N.tmp/K/NAME") made
/// in the destination's folder, or with create_parents in the nearest
/// folder above it that exists, so that the final renames stay on one file
/// system. Any writer works on that path unchanged (its own atomic writes,
/// a format taken from the extension, a folder it fills). Nothing appears
/// under a destination's name before commit().
///
/// commit() creates the missing parent folders, then moves each written
/// output onto its destination: a file by rename over the old one (kept as
/// a hard link until the end), a folder by moving the old one aside first.
/// If any step fails, every destination is put back as it was, the folders
/// it created are removed, and std::runtime_error names the destination.
/// An output that was added but never written is skipped (an optional part
/// that the work had nothing for).
///
/// Without commit() (an exception, an early return) the destructor removes
/// the staging folders and all they hold.
class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Throws OutputPathError for a destination that cannot be written.
  std::filesystem::path add(const std::filesystem::path& destination, const OutputRules& rules = {});

  /// Moves every written output into place, all or none; once.
  void commit();

  /// The destinations added, in order.
  std::vector<std::filesystem::path> destinations() const;

 private:
  struct Entry {
    std::filesystem::path destination;
    std::filesystem::path staged;
    std::filesystem::path backup;  // where the old destination waits during commit()
    bool folder = false;
  };
  std::vector<Entry> entries_;
  std::map<std::filesystem::path, std::filesystem::path> staging_;  // folder -> its staging folder
  bool committed_ = false;
};

}  // namespace vakhum
