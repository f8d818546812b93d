#pragma once
// The CT a command or script is given (guide chapter II): a DICOM folder,
// archive or file, which may hold several datasets (Figure 2: the lower
// and upper datasets of one subject), or one NRRD or NIfTI volume file,
// which is one dataset. One place for what `vakhum ct ...`, `fe map` and
// the Python module's read_ct do with it: scan, choose, load, and say what
// was left out.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/volume.h"

namespace vakhum {

/// A dataset chosen by its number from 1, as `vakhum ct info` lists them,
/// or by its StudyInstanceUID or FrameOfReferenceUID.
using CtDatasetChoice = std::variant<std::size_t, std::string>;

/// What a CT input holds before a dataset is loaded.
struct CtInput {
  std::filesystem::path path;
  std::optional<Volume> volume_file;   ///< a NRRD or NIfTI file, read
  std::vector<CtDataset> datasets;     ///< else the DICOM datasets, in scan order
  std::vector<std::string> notes;      ///< the files the scan left out, and why
  std::size_t dataset_count() const { return volume_file ? 1 : datasets.size(); }
};

/// Reads a volume file, or scans the DICOM input (scan_dicom on `threads`,
/// then group_ct_datasets). Throws InputError "PATH: no DICOM CT image found
/// (N file(s) looked at)" when no dataset is found, and as the readers do.
CtInput open_ct(const std::filesystem::path& path, std::size_t threads = 0,
                const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The index into the input's datasets of `choice`; InputError naming how
/// many there are otherwise ("... only dataset 1" for a volume file).
std::size_t ct_dataset_index(const CtInput& input, const CtDatasetChoice& choice);

/// The dataset `index` of the input as one Volume (load_volume on `threads`),
/// the problems of the dataset, its series and its slices appended to the
/// input's notes, and, when there are several datasets, which one this is.
Volume load_ct(CtInput& input, std::size_t index, std::size_t threads = 0,
               const std::function<void(std::size_t, std::size_t)>& progress = {});

/// open_ct, ct_dataset_index and load_ct; the notes go to `notes`.
Volume read_ct(const std::filesystem::path& path, const CtDatasetChoice& choice, std::vector<std::string>& notes,
               std::size_t threads = 0);

}  // namespace vakhum
