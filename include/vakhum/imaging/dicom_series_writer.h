#pragma once
// Writing a Volume (or a range of its slices) as one DICOM series: one CT
// Image Storage file (PS3.4 B.5, SOP Class 1.2.840.10008.5.1.4.1.1.2) per
// slice, Part-10, explicit VR little endian, with GDCM. Guide chapter II:
// "the image datasets available from the VAKHUM database are all in
// standard DICOM formats. Each image dataset is made of several sequences"
// (Table 1); this is what lays a generated dataset out that way, one
// sequence per call. dicom_scan.h, ct_dataset.h and volume_stacking.h read
// the files back into the same geometry and voxels.
//
// What each file holds (PS3.3 A.3, the CT Image IOD):
// - Patient, General Study, General Series, Frame of Reference, General
//   Equipment, General Image, Image Plane, Image Pixel, CT Image and SOP
//   Common modules; Type 2 elements with nothing to say are present and empty.
// - Image Plane (C.7.6.2): ImageOrientationPatient = direction.col(0),
//   direction.col(1); ImagePositionPatient = the centre of the slice's first
//   voxel, origin + direction.col(2) * slice_offsets[k]; PixelSpacing = row
//   spacing \ column spacing; SliceThickness as given; SliceLocation = the
//   position along the normal. SpacingBetweenSlices (C.8.4.15, MR Image
//   module, but widely read for CT) only when the written slices are evenly
//   spaced: a series that spans a non-uniform step of the volume has none.
// - Image Pixel (C.7.6.3): 16 bits allocated and stored, HighBit 15, signed
//   (PixelRepresentation 1), MONOCHROME2. CT Image (C.8.2.1): stored =
//   HU - RescaleIntercept, RescaleSlope 1, RescaleType HU, ImageType
//   DERIVED\SECONDARY\AXIAL.
//
// Deterministic, so that the files are bit-identical from run to run: no
// date or time is written (StudyDate and StudyTime are Type 2: empty), and
// every UID is name-based (name_based_uid): derived from a root and the
// patient, study and series, never random.
//
// Speed: each file is built in memory (about 45 elements, then the pixels);
// the slices are made in parallel (io/parallel.h). The bytes can go
// straight into a zip archive (io/zip_writer.h) with no temporary files.

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vakhum/imaging/volume.h"

namespace vakhum {

/// What identifies one series, and what it says about itself. Every text is
/// printable ASCII without a backslash, within the length of its VR.
struct DicomSeriesInfo {
  /// The UIDs' root: "2.25" (the default) gives UUID-based UIDs (the UUID
  /// arc of ITU-T X.667, PS3.5 B.2; a name-based UUID of version 8, RFC
  /// 9562 §5.8), any other root
  /// ROOT.<decimal digits>. At most 40 characters.
  std::string uid_root = "2.25";
  std::string patient_name;        ///< (0010,0010) PN, e.g. "VAKHUM^synthetic"
  std::string patient_id;          ///< (0010,0020) LO, e.g. "subject900"
  std::string study_id;            ///< (0020,0010) SH (16 characters), e.g. "dataset1"
  std::string study_description;   ///< (0008,1030) LO, e.g. "dataset1 (up)"
  int series_number = 1;           ///< (0020,0011), 1 to 99999 (sequence1 -> 1)
  std::string series_description;  ///< (0008,103E) LO, e.g. "sequence1: iliac bone, hip joint (1 mm)"
  /// (0018,0050), mm; 0: the step between the written slices, which must
  /// then be even (guide Table 1: "1 mm", "3mm").
  double slice_thickness = 0.0;
  /// (0028,1052): stored value = HU - intercept; scanners write -1024.
  int rescale_intercept = -1024;
  /// (0018,5100) CS: how the patient lay, "FFS" (feet first supine) for a
  /// lower-limb scan. It says nothing about the coordinates (IPP and IOP do).
  std::string patient_position = "FFS";
  /// Appended to each file name (e.g. ".dcm"); the default writes none, as
  /// the scanner exports of the VAKHUM era.
  std::string file_extension;
};

/// The UIDs of one series.
struct DicomSeriesUids {
  std::string study;               ///< (0020,000D): one per patient and study_id
  std::string series;              ///< (0020,000E): one per study, series number and description
  std::string frame_of_reference;  ///< (0020,0052)
};

/// A UID derived from `root` and `name` alone (PS3.5 9.1: digits and dots,
/// no leading zero in a component, at most 64 characters), leaving room
/// for a suffix of up to 7 characters (".123456", a SOP Instance UID's
/// instance number). The first 128 bits of SHA-256(name) give the digits:
/// under "2.25" as a version-8 UUID, under another root their leading
/// decimal digits, as many as fit. Throws InputError for a malformed root
/// or one longer than 40 characters.
std::string name_based_uid(std::string_view root, std::string_view name);

/// The series' UIDs. The frame of reference is `frame_of_reference_uid`
/// when not empty (a Volume's, checked as a UID), otherwise derived from the
/// patient and study: the sequences of one dataset share their frame (guide
/// Table 1), those of two datasets do not (Figure 2).
DicomSeriesUids dicom_series_uids(const DicomSeriesInfo& info, const std::string& frame_of_reference_uid = {});

/// One file of the series: its name (the SOP Instance UID, then
/// info.file_extension: a name that says nothing about the database) and its bytes.
using DicomFileBytes = std::pair<std::string, std::string>;

/// The files of slices [first, first + count) of `volume` (count clamped to
/// the volume's end), in slice order: InstanceNumber 1, 2, ...; built on
/// `threads` threads (0: all cores). Throws ParseError for an inconsistent
/// volume (check_volume in volume.h), InputError for an empty range, a text that does not fit its VR,
/// a series number out of range, a thickness that is negative or is 0 over
/// uneven or single slices, and a voxel whose HU - intercept does not fit
/// int16 (the file and voxel named).
std::vector<DicomFileBytes> dicom_series_files(const Volume& volume, const DicomSeriesInfo& info,
                                               std::size_t first = 0,
                                               std::size_t count = std::numeric_limits<std::size_t>::max(),
                                               std::size_t threads = 0);

/// Writes dicom_series_files(...) into `folder` (made if missing, with its
/// parents), each file atomically (io/atomic_output.h); returns the paths.
/// For a whole series that appears at once, give the folder of an
/// OutputSet output added with {.folder = true}. Throws as
/// dicom_series_files does, and std::runtime_error naming a file that
/// cannot be written.
std::vector<std::filesystem::path> write_dicom_series(const std::filesystem::path& folder, const Volume& volume,
                                                      const DicomSeriesInfo& info, std::size_t first = 0,
                                                      std::size_t count = std::numeric_limits<std::size_t>::max(),
                                                      std::size_t threads = 0);

}  // namespace vakhum
