#pragma once
// The bytes of one catalog entry (guide chapter I), a loose file or an
// archive member (read in place, io/input_file.h), checked against what the
// index recorded: what `vakhum db get` writes out and what a script hands to
// the chapters' readers.

#include <filesystem>
#include <string>

#include "vakhum/database/catalog_entry.h"

namespace vakhum {

/// The bytes of `entry` of the tree at `root` (entry_input). Throws
/// InputError when they no longer have the entry's sha256 ("PATH: changed
/// since the index (sha256 differs): run `vakhum db index ROOT`"), and what
/// read_file throws for a file or member that cannot be read.
std::string read_entry(const std::filesystem::path& root, const CatalogEntry& entry);

}  // namespace vakhum
