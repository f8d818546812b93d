#pragma once
// Grouping DICOM slices into series (sequences) and datasets, and sorting
// them in space (guide chapter II, Table 1: a dataset is made of several
// sequences, "continuous within each other", 1 mm at the joints and 3 mm
// along the diaphyses, at most 1000 mm from the first image to the last).
//
// - series: SeriesInstanceUID; slices sorted by ImagePositionPatient along
//   the normal of ImageOrientationPatient (PS3.3 C.7.6.2.1.1), not by file
//   name or InstanceNumber;
// - dataset: the series of one study and frame of reference whose slices
//   share orientation and in-plane grid, so that they stack into one volume.
//
// What is wrong is reported, and the rest carries on: duplicate positions
// (the second is left out), gaps, slices of another orientation or pixel
// grid than the series' majority (left out), gantry tilt, coverage beyond
// 1000 mm.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vakhum/imaging/dicom_header.h"

namespace vakhum {

struct DicomSeries {
  std::string series_uid;
  int series_number = 0;
  std::string description;
  std::vector<DicomSlice> slices;  ///< sorted along the normal, one per position
  std::vector<double> positions;   ///< ImagePositionPatient . normal, mm, ascending
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double thickness = 0.0;     ///< median SliceThickness, 0 when absent
  double spacing = 0.0;       ///< median step between positions, 0 for one slice
  double tilt_degrees = 0.0;  ///< gantry tilt, from the tag or from the positions
  std::vector<std::string> problems;

  /// Thickness if known, spacing otherwise: what "thinner" compares (Table 1).
  double nominal_thickness() const { return thickness > 0 ? thickness : spacing; }
};

struct CtDataset {
  std::string study_uid;
  std::string frame_of_reference_uid;
  std::vector<DicomSeries> series;  ///< the sequences, by first position
  double first_position = 0.0;      ///< mm along the normal, first image of the first sequence
  double last_position = 0.0;       ///< last image of the last sequence
  std::vector<std::string> problems;

  /// Guide Table 1: "the distance between the first image of the first
  /// sequence and the last image of the last sequence", at most 1000 mm.
  double coverage() const { return last_position - first_position; }
};

/// The maximal coverage of a dataset (guide Table 1, footnote 1).
inline constexpr double max_dataset_coverage = 1000.0;

/// Groups and sorts `slices` (datasets by study, frame and first position).
/// Problems found go to the `problems` of their series or dataset.
std::vector<CtDataset> group_ct_datasets(std::vector<DicomSlice> slices);

}  // namespace vakhum
