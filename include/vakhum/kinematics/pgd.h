#pragma once
// PGD reader and writer. Grammar: docs/pgd-format.md.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// The most bytes a gzip-compressed PGD may inflate to (a 100,000-frame
/// trial of 7 segments is about 50 MB): a larger one is refused, not allocated.
inline constexpr std::size_t max_gzip_pgd_bytes = std::size_t{1} << 30;

/// Parses PGD text, or gzip-compressed PGD text (read as if inflated).
/// `source_name` names the input in error messages.
/// Throws ParseError ("name:line: what was expected") on malformed input:
/// - text that is not a PGD file: an empty file, no '!' record at all
///   ("hello world"), binary bytes before the first record, a first record
///   whose tag is not letters and digits (checked on the first record only);
/// - a truncated or over-long DOF block, a non-numeric or non-finite field,
///   a record missing its numbers, a duplicated CAL/URP/DOF record;
/// - damaged gzip data, or more than max_gzip_pgd_bytes inflated.
Trial parse_pgd(std::string_view text, const std::string& source_name);

/// Reads and parses a PGD file.
Trial read_pgd(const std::filesystem::path& path);

/// The canonical text of a trial: LF line endings, numbers with at least 6
/// decimals (3 in the DOF header) and as many more as needed to keep every
/// value exactly. A canonical file reads and writes back byte for byte.
std::string format_pgd(const Trial& trial);

/// Writes format_pgd(trial) atomically.
void write_pgd(const Trial& trial, const std::filesystem::path& path);

}  // namespace vakhum
