#pragma once
// OpenSim's marker trajectory file, .trc ("Track Row Column", a Motion
// Analysis Corp. format that OpenSim reads for scaling and inverse
// kinematics). Layout, as OpenSim's documentation and its TRCFileAdapter
// give it (docs/opensim.md, with sources), tab-separated, LF line endings:
//
//   PathFileType<TAB>4<TAB>(X/Y/Z)<TAB><file name>
//   DataRate<TAB>CameraRate<TAB>NumFrames<TAB>NumMarkers<TAB>Units<TAB>OrigDataRate<TAB>OrigDataStartFrame<TAB>OrigNumFrames
//   100<TAB>100<TAB>174<TAB>2<TAB>mm<TAB>100<TAB>1<TAB>174
//   Frame#<TAB>Time<TAB>RIT<TAB><TAB><TAB>RAS<TAB><TAB>
//   <TAB><TAB>X1<TAB>Y1<TAB>Z1<TAB>X2<TAB>Y2<TAB>Z2
//   (a blank line)
//   1<TAB>0.000000<TAB>x<TAB>y<TAB>z<TAB>x<TAB>y<TAB>z
//
// Every header line has 2 + 3 * NumMarkers cells: a marker's name heads its
// X cell, its Y and Z cells are empty. A marker not seen at a frame has
// three empty cells (OpenSim reads them as NaN). Frames count from 1;
// coordinates and times with 6 decimals, as the CSV tables of `pgd simulate`.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vakhum {

/// The content of a TRC file.
struct MarkerTrajectories {
  std::vector<std::string> names;  ///< one per marker, in column order
  double rate = 0.0;               ///< frames per second (DataRate = CameraRate = OrigDataRate)
  std::string units = "mm";        ///< the Units field
  std::vector<double> time;        ///< s, one per frame
  /// 3 by frames * markers: marker m at frame f is column f * names.size() + m;
  /// NaN where the marker was not seen.
  Eigen::Matrix3Xd positions;

  std::size_t frame_count() const { return time.size(); }
};

/// The text of a TRC file named `file_name` (the last cell of its first
/// line). InputError (io/parse_error.h) for content a TRC cannot hold: a
/// marker name that is empty or holds a tab or a line break, a rate that is
/// not positive, positions whose size is not 3 by frames * markers.
std::string format_trc(const MarkerTrajectories& trajectories, std::string_view file_name);

/// Writes format_trc(trajectories, path's file name) atomically.
void write_trc(const std::filesystem::path& path, const MarkerTrajectories& trajectories);

/// Reads a TRC file as OpenSim does: the second line's eight keys in order,
/// the fourth line's marker names (its empty cells skipped), the fifth's
/// X1 Y1 Z1 ... checked, blank lines before the data skipped; a row may end
/// in empty cells beyond its 2 + 3 * markers. A marker cell that is empty or
/// "NaN" makes the marker unseen at that frame. Throws ParseError with the
/// file and line for anything else: a missing or misspelt header line, a
/// count that is not an integer, a row with too few or too many numbers, a
/// number that is not one, and a frame count other than NumFrames.
MarkerTrajectories read_trc(const std::filesystem::path& path);

/// read_trc on text in memory; `file_name` names it in errors.
MarkerTrajectories parse_trc(std::string_view text, const std::string& file_name);

}  // namespace vakhum
