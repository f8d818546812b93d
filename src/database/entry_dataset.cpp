// A CT entry's dataset: its catalog entries, its Volume, its description.
#include "vakhum/database/entry_dataset.h"

#include <algorithm>
#include <set>

#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/slice_preview.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/skeleton/bone_names.h"

namespace vakhum {
namespace {

// The archive, or the folder, that holds an entry's file.
std::string container_of(const CatalogEntry& entry) {
  return entry.archive.empty() ? std::filesystem::path(entry.path).parent_path().generic_string() : entry.archive;
}

// The dataset a bone model comes from where a subject has two (chapter II):
// the Table 3 segments pelvis, thigh and patella are dataset1's, the shank
// and the foot dataset2's. Nullopt for an entry whose name gives no bone.
std::optional<int> dataset_of_bone(const CatalogEntry& mesh) {
  if (!mesh.facts.bone) return std::nullopt;
  // The segment's part does not depend on the side: a side-less name is read as right.
  const BodySide side = mesh.facts.side == "left" ? BodySide::left : BodySide::right;
  const std::string segment = table3_segment_of({*mesh.facts.bone, side});
  return segment.ends_with("shank") || segment.ends_with("foot") ? 2 : 1;
}

}  // namespace

EntryDataset entry_dataset(const Catalog& catalog, const CatalogEntry& entry) {
  if (entry.kind != "ct") {
    throw InputError("entry " + std::to_string(entry.id) + " (" + entry.path + ") is a " + entry.kind +
                     " entry, not a CT image");
  }
  EntryDataset out;
  out.entry = entry;
  out.subject = entry.facts.subject;
  out.dataset = entry.facts.dataset;

  EntryFilter ct;
  ct.kind = "ct";
  ct.subject = out.subject;
  std::set<std::optional<int>> subject_datasets;
  for (CatalogEntry& candidate : catalog.entries(ct)) {
    if (out.subject) {
      if (candidate.facts.subject != out.subject) continue;  // an unset filter lists every subject
      subject_datasets.insert(candidate.facts.dataset);
      if (candidate.facts.dataset != out.dataset) continue;
    } else if (candidate.facts.subject || container_of(candidate) != container_of(entry)) {
      continue;
    }
    out.slices.push_back(std::move(candidate));
  }

  if (out.subject) {
    EntryFilter meshes;
    meshes.kind = "mesh";
    meshes.subject = out.subject;
    const bool two_datasets = subject_datasets.size() > 1;
    for (CatalogEntry& mesh : catalog.entries(meshes)) {
      if (two_datasets && (!out.dataset || dataset_of_bone(mesh) != out.dataset)) continue;
      out.overlays.push_back(std::move(mesh));
    }
  }
  return out;
}

Volume load_entry_dataset(const std::filesystem::path& root, const EntryDataset& dataset,
                          std::vector<std::string>& problems, std::size_t threads) {
  // Files are read only inside the tree: an archive, folder or file whose
  // real path (symbolic links resolved) leaves it is refused.
  const std::filesystem::path real_root = std::filesystem::weakly_canonical(root);
  const auto check_inside = [&](const std::string& relative) {
    const std::filesystem::path real = std::filesystem::weakly_canonical(root / relative);
    const auto [end, ignored] = std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end());
    if (end != real_root.end()) throw InputError(relative + ": leaves the tree " + root.string() + "; not read");
  };
  // The archives that hold the dataset's files, each scanned once, and the loose files.
  std::set<std::string> wanted;
  std::set<std::string> sources;
  for (const CatalogEntry& slice : dataset.slices) {
    wanted.insert((root / slice.path).generic_string());
    sources.insert(slice.archive.empty() ? slice.path : slice.archive);
  }
  std::vector<DicomSlice> headers;
  for (const std::string& source : sources) {
    check_inside(source);
    DicomScan scan = scan_dicom(root / source, threads);
    for (DicomSlice& header : scan.slices) {
      if (wanted.contains(header.file.generic_string())) headers.push_back(std::move(header));
    }
  }
  const std::string own = (root / dataset.entry.path).generic_string();
  const bool own_found = std::any_of(headers.begin(), headers.end(),
                                     [&](const DicomSlice& header) { return header.file.generic_string() == own; });
  if (!own_found) throw InputError(dataset.entry.path + ": not a usable CT image (its header does not read)");

  // The study and frame of reference of the entry's own file.
  for (const CtDataset& group : group_ct_datasets(std::move(headers))) {
    for (const DicomSeries& series : group.series) {
      for (const DicomSlice& header : series.slices) {
        if (header.file.generic_string() != own) continue;
        problems.insert(problems.end(), group.problems.begin(), group.problems.end());
        for (const DicomSeries& s : group.series) problems.insert(problems.end(), s.problems.begin(), s.problems.end());
        return load_volume(group, problems, threads);
      }
    }
  }
  // group_ct_datasets left the entry's slice out (a duplicate position, another grid).
  throw InputError(dataset.entry.path + ": the slice is not part of any stackable dataset (see `vakhum ct info`)");
}

nlohmann::json entry_dataset_json(const EntryDataset& dataset, const Volume& volume) {
  const auto optional = [](const auto& value) { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); };
  nlohmann::json planes = nlohmann::json::object();
  for (const auto& [name, kind] :
       {std::pair{"axial", PlaneKind::axial}, std::pair{"coronal", PlaneKind::frontal},
        std::pair{"sagittal", PlaneKind::sagittal}}) {
    const SliceRange range = slice_range(volume, kind);
    planes[name] = {{"min", range.min}, {"max", range.max}, {"step", range.step}, {"centre", range.centre}};
  }
  nlohmann::json overlays = nlohmann::json::array();
  for (const CatalogEntry& mesh : dataset.overlays) {
    overlays.push_back({{"id", mesh.id},
                        {"path", mesh.path},
                        {"bone", optional(mesh.facts.bone)},
                        {"side", optional(mesh.facts.side)},
                        {"resolution", optional(mesh.facts.resolution)}});
  }
  const double uniform = uniform_slice_spacing(volume);
  return {{"id", dataset.entry.id},
          {"subject", optional(dataset.subject)},
          {"dataset", optional(dataset.dataset)},
          {"frame_of_reference_uid", volume.frame_of_reference_uid},
          {"size", {volume.columns, volume.rows, volume.slices}},
          {"spacing", {volume.column_spacing, volume.row_spacing, slice_range(volume, PlaneKind::axial).step}},
          {"uniform", uniform > 0 || volume.slices < 2},
          {"planes", planes},
          {"entries", dataset.slices.size()},
          {"overlays", overlays}};
}

}  // namespace vakhum
