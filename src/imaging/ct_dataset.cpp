// Series and dataset grouping (guide chapter II, Table 1); slice order from
// ImagePositionPatient along the ImageOrientationPatient normal (DICOM PS3.3
// C.7.6.2.1.1).
#include "vakhum/imaging/ct_dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <tuple>

#include "vakhum/geometry/median.h"

namespace vakhum {
namespace {

std::string mm_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g mm", value);
  return text;
}

bool same_orientation(const DicomSlice& a, const DicomSlice& b) {
  return (a.row_direction - b.row_direction).norm() < 1e-4 && (a.column_direction - b.column_direction).norm() < 1e-4;
}

bool same_grid(const DicomSlice& a, const DicomSlice& b) {
  return a.rows == b.rows && a.columns == b.columns && std::abs(a.row_spacing - b.row_spacing) < 1e-4 &&
         std::abs(a.column_spacing - b.column_spacing) < 1e-4;
}

std::string orientation_text(const DicomSlice& s) {
  char text[160];
  std::snprintf(text, sizeof text, "%.4g\\%.4g\\%.4g\\%.4g\\%.4g\\%.4g", s.row_direction.x(), s.row_direction.y(),
                s.row_direction.z(), s.column_direction.x(), s.column_direction.y(), s.column_direction.z());
  return text;
}

std::string grid_text(const DicomSlice& s) {
  char text[96];
  std::snprintf(text, sizeof text, "%ux%u pixels of %.6g x %.6g mm", s.columns, s.rows, s.column_spacing, s.row_spacing);
  return text;
}

std::string series_name(const DicomSeries& series) {
  return "series " + std::to_string(series.series_number) +
         (series.description.empty() ? "" : " '" + series.description + "'") + " (" + series.series_uid + ")";
}

// Keeps the largest group of slices that agree by `same`; reports the others.
void keep_majority(DicomSeries& series, bool (*same)(const DicomSlice&, const DicomSlice&),
                   std::string (*describe)(const DicomSlice&), const char* what) {
  std::vector<std::vector<DicomSlice>> groups;
  for (auto& slice : series.slices) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return same(g.front(), slice); });
    if (it == groups.end()) {
      groups.push_back({std::move(slice)});
    } else {
      it->push_back(std::move(slice));
    }
  }
  const auto largest = std::max_element(groups.begin(), groups.end(),
                                        [](const auto& a, const auto& b) { return a.size() < b.size(); });
  for (auto& group : groups) {
    if (&group == &*largest) continue;
    std::string files;
    for (std::size_t i = 0; i < group.size() && i < 3; ++i) files += (i ? ", " : "") + group[i].file.string();
    if (group.size() > 3) files += ", ...";
    series.problems.push_back(series_name(series) + ": " + std::to_string(group.size()) + " slice(s) with " + what +
                              " " + describe(group.front()) + " instead of " + describe(largest->front()) +
                              " (the other " + std::to_string(largest->size()) + "): left out (" + files + ")");
  }
  series.slices = std::move(*largest);
}

// Sorts along the normal, drops duplicate positions, measures spacing, gaps, tilt.
void sort_series(DicomSeries& series) {
  keep_majority(series, same_orientation, orientation_text, "ImageOrientationPatient");
  keep_majority(series, same_grid, grid_text, "grid");
  series.normal = series.slices.front().normal().normalized();
  const Eigen::Vector3d n = series.normal;
  std::stable_sort(series.slices.begin(), series.slices.end(), [&](const DicomSlice& a, const DicomSlice& b) {
    const double da = a.position.dot(n), db = b.position.dot(n);
    return da != db ? da < db : a.instance_number < b.instance_number;
  });
  std::vector<DicomSlice> kept;
  for (auto& slice : series.slices) {
    if (!kept.empty() && std::abs(slice.position.dot(n) - kept.back().position.dot(n)) < 1e-3) {
      series.problems.push_back(series_name(series) + ": duplicate position " + mm_text(slice.position.dot(n)) + ": " +
                                kept.back().file.string() + " and " + slice.file.string() + "; the second left out");
      continue;
    }
    kept.push_back(std::move(slice));
  }
  series.slices = std::move(kept);

  std::vector<double> steps, thicknesses;
  for (const auto& slice : series.slices) {
    series.positions.push_back(slice.position.dot(n));
    if (slice.slice_thickness > 0) thicknesses.push_back(slice.slice_thickness);
    series.tilt_degrees = std::max(series.tilt_degrees, std::abs(slice.gantry_tilt));
  }
  for (std::size_t k = 1; k < series.positions.size(); ++k) steps.push_back(series.positions[k] - series.positions[k - 1]);
  series.spacing = median(steps);
  series.thickness = median(thicknesses);
  for (std::size_t k = 1; k < series.positions.size(); ++k) {
    const double step = series.positions[k] - series.positions[k - 1];
    if (step > 1.5 * series.spacing) {
      series.problems.push_back(series_name(series) + ": gap of " + mm_text(step) + " between " +
                                mm_text(series.positions[k - 1]) + " and " + mm_text(series.positions[k]) +
                                " (slice spacing " + mm_text(series.spacing) + ")");
    } else if (std::abs(step - series.spacing) > 0.1 * series.spacing) {
      series.problems.push_back(series_name(series) + ": uneven step of " + mm_text(step) + " at " +
                                mm_text(series.positions[k]) + " (slice spacing " + mm_text(series.spacing) + ")");
    }
  }
  if (series.slices.size() > 1) {
    const Eigen::Vector3d drift = series.slices.back().position - series.slices.front().position;
    const double along = drift.dot(n);
    const double across = (drift - along * n).norm();
    series.tilt_degrees = std::max(series.tilt_degrees, std::atan2(across, along) * 180 / std::numbers::pi);
  }
  if (series.tilt_degrees > 0.05) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3g", series.tilt_degrees);
    series.problems.push_back(series_name(series) + ": gantry tilt of " + text +
                              " degrees; the slices are stacked along their normal without shear correction");
  }
}

// Can `b` stack with `a` into one volume: same orientation and in-plane grid.
bool stackable(const DicomSeries& a, const DicomSeries& b) {
  const DicomSlice& s = a.slices.front();
  const DicomSlice& t = b.slices.front();
  if (!same_orientation(s, t) || !same_grid(s, t)) return false;
  const Eigen::Vector3d n = a.normal;
  const Eigen::Vector3d in_plane = (t.position - s.position) - n * (t.position - s.position).dot(n);
  return in_plane.norm() < 0.1 * std::min(s.row_spacing, s.column_spacing);
}

}  // namespace

std::vector<CtDataset> group_ct_datasets(std::vector<DicomSlice> slices) {
  // 1. Series, by SeriesInstanceUID (and study, in case a UID is reused).
  std::map<std::pair<std::string, std::string>, DicomSeries> by_uid;
  for (auto& slice : slices) {
    DicomSeries& series = by_uid[{slice.study_uid, slice.series_uid}];
    if (series.slices.empty()) {
      series.series_uid = slice.series_uid;
      series.series_number = slice.series_number;
      series.description = slice.series_description;
    }
    series.slices.push_back(std::move(slice));
  }
  // 2. Datasets: series of one study and frame that stack together.
  std::vector<CtDataset> datasets;
  for (auto& entry : by_uid) {
    DicomSeries& series = entry.second;  // not a structured binding: the lambdas below capture it, which clang 14 refuses
    sort_series(series);
    const std::string& study = series.slices.front().study_uid;
    const std::string& frame = series.slices.front().frame_of_reference_uid;
    auto it = std::find_if(datasets.begin(), datasets.end(), [&](const CtDataset& d) {
      return d.study_uid == study && d.frame_of_reference_uid == frame && stackable(d.series.front(), series);
    });
    if (it == datasets.end()) {
      const auto same_frame = std::find_if(datasets.begin(), datasets.end(), [&](const CtDataset& d) {
        return d.study_uid == study && d.frame_of_reference_uid == frame;
      });
      CtDataset dataset;
      dataset.study_uid = study;
      dataset.frame_of_reference_uid = frame;
      if (same_frame != datasets.end()) {
        dataset.problems.push_back(series_name(series) + ": orientation or in-plane grid differs from " +
                                   series_name(same_frame->series.front()) +
                                   " of the same study and frame of reference: not stacked with it");
      }
      datasets.push_back(std::move(dataset));
      it = datasets.end() - 1;
    }
    it->series.push_back(std::move(series));
  }
  // 3. Order, coverage (Table 1) and the junctions between sequences.
  for (auto& dataset : datasets) {
    std::sort(dataset.series.begin(), dataset.series.end(),
              [](const DicomSeries& a, const DicomSeries& b) { return a.positions.front() < b.positions.front(); });
    dataset.first_position = dataset.series.front().positions.front();
    dataset.last_position = dataset.first_position;
    for (std::size_t i = 0; i < dataset.series.size(); ++i) {
      const DicomSeries& series = dataset.series[i];
      dataset.last_position = std::max(dataset.last_position, series.positions.back());
      if (i == 0) continue;
      const DicomSeries& previous = dataset.series[i - 1];
      const double gap = series.positions.front() - previous.positions.back();
      if (gap > 1.5 * std::max(previous.spacing, series.spacing) && gap > 0) {
        dataset.problems.push_back("gap of " + mm_text(gap) + " between " + series_name(previous) + " and " +
                                   series_name(series));
      }
    }
    if (dataset.coverage() > max_dataset_coverage) {
      dataset.problems.push_back("coverage of " + mm_text(dataset.coverage()) +
                                 " exceeds the 1000 mm of a VAKHUM dataset (guide Table 1): two datasets in one "
                                 "frame of reference?");
    }
  }
  std::sort(datasets.begin(), datasets.end(), [](const CtDataset& a, const CtDataset& b) {
    return std::tie(a.study_uid, a.frame_of_reference_uid, a.first_position) <
           std::tie(b.study_uid, b.frame_of_reference_uid, b.first_position);
  });
  return datasets;
}

}  // namespace vakhum
