#pragma once
// PGD reader and writer. Grammar: docs/pgd-format.md.

#include <filesystem>
#include <string>
#include <string_view>

#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// Parses PGD text. `source_name` names the input in error messages.
/// Throws ParseError ("name:line: what was expected") on malformed input:
/// a truncated or over-long DOF block, a non-numeric or non-finite field,
/// a record missing its numbers, a duplicated CAL/URP/DOF record.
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
