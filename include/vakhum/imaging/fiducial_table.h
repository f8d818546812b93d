#pragma once
// The fiducial table: the balls of one CT dataset as a tab-separated file
// (docs/fiducials.md), written by `vakhum ct fiducials` and read by
// `vakhum skeleton align`.
//
//   # fiducial balls of dicom/up, CT frame, mm (vakhum docs/fiducials.md)
//   n   x            y           z            radius  peak_hu  voxels
//   1   -12.503112   84.200415   -301.77      2.512   2531     43
//
// Comments ('#' to the end of the line) and blank lines anywhere. The
// header names the columns, in any order, each once: x, y, z (the centre
// in the dataset's CT frame, mm) are needed; n (the ball's number, a
// positive integer, unique; default the row's rank), radius (mm),
// peak_hu and voxels are optional, so a hand-typed list of centres reads.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/imaging/find_fiducials.h"

namespace vakhum {

/// Parses a fiducial table; ParseError "name:line: ..." for a missing or
/// unknown column, a row of the wrong width, a bad number, a duplicate n,
/// a table without rows.
std::vector<Fiducial> parse_fiducial_table(std::string_view text, const std::string& name);
/// Reads and parses a fiducial table file (or archive member).
std::vector<Fiducial> read_fiducial_table(const std::filesystem::path& path);

/// The canonical text: the comment line `# COMMENT` if one is given, the
/// header n x y z radius peak_hu voxels, one row per ball in the order
/// given; centres to 1e-6 mm, radii to 1e-3 mm, trailing zeros dropped.
std::string format_fiducial_table(const std::vector<Fiducial>& fiducials, const std::string& comment = "");
/// Writes format_fiducial_table() atomically.
void write_fiducial_table(const std::vector<Fiducial>& fiducials, const std::filesystem::path& path,
                          const std::string& comment = "");

}  // namespace vakhum
