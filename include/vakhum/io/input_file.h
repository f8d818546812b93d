#pragma once
// Input paths, plain or through a zip archive (guide chapter I: the DATA
// section is distributed as .zip files). Every reader opens its input here,
// so that any file argument may name an archive member:
//
//   DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl
//
// and any folder argument may name an archive, or a folder inside one:
//
//   DATA/vakhum_dicom/subject006_dataset1.zip            (read as a folder)
//   DATA/vakhum_dicom/subject006_dataset1.zip/sequence2  (a folder inside it)
//
// A path is first taken as it is on the file system; only when it does not
// exist there is it split at its first component that is a zip archive. The
// rest, '/'-joined, is the member (zip_archive.h reads it, with its limits).
// Member names are never turned into file-system paths: a name with ".." is
// refused before any lookup. Archives inside archives are not opened (the
// inner .zip is an ordinary member).

#include <cstdio>
#include <filesystem>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace vakhum {

/// An input inside a zip archive.
struct ArchiveLocation {
  std::filesystem::path archive;  ///< the .zip file on the file system
  std::string member;             ///< '/'-separated; empty for the archive's root folder
};

/// Where `path` lies inside an archive, or nullopt for a plain path (one that
/// exists on the file system as given, or that crosses no zip archive).
/// Throws ParseError naming the archive when the member part holds "." or
/// ".." components.
std::optional<ArchiveLocation> archive_location(const std::filesystem::path& path);

/// Whether `path` is a readable input file: a regular file, or an archive member.
bool is_input_file(const std::filesystem::path& path);

/// Whether `path` is a folder to read: a folder, a zip archive, or a folder
/// inside an archive (a member prefix ending in '/').
bool is_input_folder(const std::filesystem::path& path);

/// The error of an input that the operating system cannot open, from errno:
/// a std::system_error whose message is "PATH: cannot open file: REASON" and
/// whose code() says why (ENOENT, EACCES, ...), so that callers (the Python
/// module: FileNotFoundError, PermissionError) can tell the reasons apart.
std::system_error cannot_open_error(const std::filesystem::path& path);

/// Reads a whole input file; throws cannot_open_error if it cannot be
/// opened, std::runtime_error naming the file if it cannot be read,
/// ParseError for a bad archive or member.
std::string read_file(const std::filesystem::path& path);

/// The first `bytes` bytes of an input file (fewer if it is shorter), or an
/// empty string if it cannot be read: for sniffing formats.
std::string read_file_head(const std::filesystem::path& path, std::size_t bytes);

/// The size in bytes of an input file (an archive member's as its archive
/// declares it), or nullopt if it cannot be known.
std::optional<std::uintmax_t> input_file_size(const std::filesystem::path& path);

/// The input as a C stream for readers that read in chunks: the file itself,
/// or the member's bytes (owned by the returned object) through fmemopen.
class InputFile {
 public:
  /// Throws as read_file does.
  explicit InputFile(const std::filesystem::path& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  std::FILE* get() const { return file_; }

 private:
  std::string bytes_;  // an archive member's bytes
  std::FILE* file_ = nullptr;
};

/// The input as a seekable C++ stream (GDCM reads from one): an ifstream, or
/// a string stream over the member's bytes. Throws as read_file does.
std::unique_ptr<std::istream> open_input_stream(const std::filesystem::path& path);

/// While it lives, the inputs of `path` opened on this thread (read_file,
/// read_file_head, input_file_size, InputFile, open_input_stream) read
/// `bytes` instead of the file: a reader given bytes already in memory, so
/// that the catalog inflates each archive member once for its hash and its
/// reader. `bytes` must outlive the scope; scopes do not nest.
class InputBytesScope {
 public:
  InputBytesScope(const std::filesystem::path& path, std::string_view bytes);
  ~InputBytesScope();
  InputBytesScope(const InputBytesScope&) = delete;
  InputBytesScope& operator=(const InputBytesScope&) = delete;

  /// The bytes of this thread's live scope if it is for `path`, else nullptr.
  static const std::string_view* bytes_for(const std::filesystem::path& path);

 private:
  std::filesystem::path path_;
  std::string_view bytes_;
};

/// The files under an input folder.
struct InputListing {
  std::vector<std::filesystem::path> files;  ///< sorted; members as "ARCHIVE.zip/MEMBER"
  std::vector<std::string> problems;         ///< "PATH: why it was left out"
};

/// Every regular file under `path`, recursively. A zip archive met in a
/// folder is read as a folder too (its members are listed, not the .zip
/// itself). `path` may be one file, which is then the only one listed. A
/// member with an unsafe name is left out and listed as a problem, as is an
/// archive that cannot be opened. Throws InputError if `path` is neither a
/// file nor a folder.
InputListing list_input_files(const std::filesystem::path& path);

}  // namespace vakhum
