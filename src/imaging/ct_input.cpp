// The CT a command or script is given (ct_input.h).
#include "vakhum/imaging/ct_input.h"

#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_file.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

CtInput open_ct(const std::filesystem::path& path, std::size_t threads,
                const std::function<void(std::size_t, std::size_t)>& progress) {
  CtInput input;
  input.path = path;
  if (volume_file_format(path)) {
    input.volume_file = read_volume_file(path);
    return input;
  }
  DicomScan scan = scan_dicom(path, threads, progress);
  input.notes = std::move(scan.problems);
  input.datasets = group_ct_datasets(std::move(scan.slices));
  if (input.datasets.empty()) {
    throw InputError(path.string() + ": no DICOM CT image found (" + std::to_string(scan.files) +
                     " file(s) looked at)");
  }
  return input;
}

std::size_t ct_dataset_index(const CtInput& input, const CtDatasetChoice& choice) {
  if (input.volume_file) {
    if (choice == CtDatasetChoice(std::size_t{1})) return 0;
    throw InputError(input.path.string() + " is one volume: there is only dataset 1");
  }
  const std::string listing = "there are " + std::to_string(input.datasets.size()) + " dataset(s) in " +
                              input.path.string() + " (`vakhum ct info` lists them)";
  if (const auto* number = std::get_if<std::size_t>(&choice)) {
    if (*number < 1 || *number > input.datasets.size()) {
      throw InputError("dataset " + std::to_string(*number) + ": " + listing);
    }
    return *number - 1;
  }
  const std::string& uid = std::get<std::string>(choice);
  for (std::size_t i = 0; i < input.datasets.size(); ++i) {
    if (input.datasets[i].study_uid == uid || input.datasets[i].frame_of_reference_uid == uid) return i;
  }
  throw InputError("no dataset with the study or frame of reference UID " + uid + ": " + listing);
}

Volume load_ct(CtInput& input, std::size_t index, std::size_t threads,
               const std::function<void(std::size_t, std::size_t)>& progress) {
  if (input.volume_file) return std::move(*input.volume_file);
  const CtDataset& dataset = input.datasets.at(index);
  std::vector<std::string>& notes = input.notes;
  if (input.datasets.size() > 1) {
    notes.push_back(input.path.string() + " holds " + std::to_string(input.datasets.size()) +
                    " datasets; using dataset " + std::to_string(index + 1));
  }
  notes.insert(notes.end(), dataset.problems.begin(), dataset.problems.end());
  for (const DicomSeries& series : dataset.series) {
    notes.insert(notes.end(), series.problems.begin(), series.problems.end());
  }
  return load_volume(dataset, notes, threads, progress);
}

Volume read_ct(const std::filesystem::path& path, const CtDatasetChoice& choice, std::vector<std::string>& notes,
               std::size_t threads) {
  CtInput input = open_ct(path, threads);
  const std::size_t index = ct_dataset_index(input, choice);
  Volume volume = load_ct(input, index, threads);
  notes.insert(notes.end(), input.notes.begin(), input.notes.end());
  return volume;
}

}  // namespace vakhum
