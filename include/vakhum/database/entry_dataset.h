#pragma once
// The CT dataset a catalog entry belongs to (guide chapter II: "each image
// dataset is made of several sequences, each of which is separately
// available"; the images of all the sequences, stored together, make the
// dataset), found in the catalog, loaded as one Volume, and described for
// the website's slice viewer, with the bone models that can be drawn on it.
//
// - The dataset's entries: the CT entries of the same subject with the same
//   dataset number (name_facts.h: "dataset1" / "up", "dataset2" / "low"),
//   every sequence; without a subject, the CT entries of the same archive
//   (or folder).
// - The Volume: those files' headers read (imaging/dicom_scan.h), grouped
//   into datasets by study and frame of reference (imaging/ct_dataset.h),
//   and the group that holds the entry's own file stacked thinnest first
//   (imaging/volume_stacking.h) — as `vakhum ct slice` does with the
//   sequences' archives in one folder.
// - The overlays: the subject's mesh entries, which are in the CT frame of
//   the dataset they were segmented from (§3.2: "each model can be displayed
//   simultaneously with the corresponding image dataset without any
//   particular processing"). Where the subject has two datasets, dataset1
//   (up) holds the pelvis, femora and patellae, dataset2 (low) the tibiae,
//   fibulae and feet (chapter II; §5.2: the two frames differ by C_low->up),
//   so each dataset lists only its own bones; with one dataset, every mesh
//   of the subject.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vakhum/database/catalog.h"
#include "vakhum/imaging/volume.h"

namespace vakhum {

struct EntryDataset {
  CatalogEntry entry;                  ///< the CT entry asked about
  std::optional<std::string> subject;  ///< its subject, when its name gives one
  std::optional<int> dataset;          ///< its dataset number, when its name gives one
  std::vector<CatalogEntry> slices;    ///< the dataset's CT entries, by path (the entry among them)
  std::vector<CatalogEntry> overlays;  ///< the subject's meshes in this dataset's CT frame, by path
};

/// The dataset of CT entry `entry`. Throws InputError (io/parse_error.h) if
/// the entry is not of kind "ct".
EntryDataset entry_dataset(const Catalog& catalog, const CatalogEntry& entry);

/// The dataset's Volume, its files read under `root` (the catalog's tree)
/// on `threads` threads (0: all cores). Slices that do not read are left
/// out and named in `problems`. Throws InputError if the entry's own file
/// is not a usable CT image, no slice of its dataset decodes, or an archive
/// or folder of the dataset lies outside `root` once symbolic links are
/// resolved (nothing outside the tree is ever read).
Volume load_entry_dataset(const std::filesystem::path& root, const EntryDataset& dataset,
                          std::vector<std::string>& problems, std::size_t threads = 0);

/// The description the slice viewer starts from (/api/ct/{id}/dataset.json):
///   {"id", "subject", "dataset", "frame_of_reference_uid",
///    "size": [columns, rows, slices], "spacing": [column mm, row mm, slice step mm],
///    "uniform": whether the slices are evenly spaced (else the step is the smallest),
///    "planes": {"axial"|"coronal"|"sagittal": {"min", "max", "step", "centre"} (mm, CT frame;
///               imaging/slice_preview.h slice_range)},
///    "entries": how many CT entries the dataset has,
///    "overlays": [{"id", "path", "bone", "side", "resolution"}]}
/// A fact the names do not give is null.
nlohmann::json entry_dataset_json(const EntryDataset& dataset, const Volume& volume);

}  // namespace vakhum
