// A Volume written as a DICOM CT series with GDCM (PS3.3 A.3 CT Image IOD,
// PS3.5 6.2 value representations, PS3.10 7 the Part-10 file). See
// dicom_series_writer.h.
#include "vakhum/imaging/dicom_series_writer.h"

#include <gdcmAttribute.h>
#include <gdcmDataElement.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>
#include <gdcmWriter.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "vakhum/io/parallel.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/sha256.h"

namespace vakhum {
namespace {

constexpr const char* ct_image_storage = "1.2.840.10008.5.1.4.1.1.2";
constexpr std::size_t max_uid_length = 64;       // PS3.5 9.1
constexpr std::size_t max_root_length = 40;
constexpr std::size_t instance_suffix_room = 7;  // ".123456"

bool is_uid(std::string_view uid) {
  if (uid.empty() || uid.size() > max_uid_length || uid.front() == '.' || uid.back() == '.') return false;
  for (std::size_t i = 0; i < uid.size(); ++i) {
    const char c = uid[i];
    if (c == '.') {
      if (uid[i - 1] == '.') return false;
    } else if (c < '0' || c > '9') {
      return false;
    } else if (c == '0' && (i == 0 || uid[i - 1] == '.') && i + 1 < uid.size() && uid[i + 1] != '.') {
      return false;  // a leading zero
    }
  }
  return true;
}

// The decimal digits of a big-endian unsigned number (long division by 10).
std::string decimal(std::array<unsigned char, 16> number) {
  std::string digits;
  while (std::any_of(number.begin(), number.end(), [](unsigned char b) { return b != 0; })) {
    unsigned remainder = 0;
    for (unsigned char& byte : number) {
      const unsigned value = remainder << 8 | byte;
      byte = static_cast<unsigned char>(value / 10);
      remainder = value % 10;
    }
    digits.push_back(static_cast<char>('0' + remainder));
  }
  if (digits.empty()) digits.push_back('0');
  std::reverse(digits.begin(), digits.end());
  return digits;
}

// PS3.5 6.2: the texts this writer takes, checked against their VR.
void check_text(std::string_view value, std::size_t max_length, const char* what, bool code_string = false) {
  const bool printable = std::all_of(value.begin(), value.end(), [&](char c) {
    if (code_string) return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ' ';
    return c >= 0x20 && c < 0x7f && c != '\\';
  });
  if (!printable || value.size() > max_length) {
    throw InputError(std::string("DICOM series: ") + what + " '" + std::string(value) + "': expected at most " +
                     std::to_string(max_length) +
                     (code_string ? " upper-case letters, digits, '_' or spaces"
                                  : " printable ASCII characters without a backslash"));
  }
}

// A Decimal String (PS3.5 6.2, DS): at most 16 characters. The shortest text
// that reads back exactly when it fits, else the closest with fewer digits.
std::string decimal_string(double value) {
  if (value == 0) return "0";
  std::string text = format_shortest(value);
  for (int precision = 16; text.size() > 16 && precision > 0; --precision) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, precision);
    text.assign(buffer, result.ptr);
  }
  return text;
}

std::string decimal_strings(const double* values, std::size_t count) {
  std::string text;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) text.push_back('\\');
    text += decimal_string(values[i]);
  }
  return text;
}

// One element of explicit VR, its value padded to even length (PS3.5 7.1.1:
// UI with NUL, the other texts with a space).
void put(gdcm::DataSet& set, std::uint16_t group, std::uint16_t element, const gdcm::VR& vr, std::string value) {
  if (value.size() % 2) value += vr == gdcm::VR::UI ? '\0' : ' ';
  gdcm::DataElement e(gdcm::Tag(group, element));
  e.SetVR(vr);
  e.SetByteValue(value.data(), static_cast<std::uint32_t>(value.size()));
  set.Replace(e);
}

template <std::uint16_t Group, std::uint16_t Element>
void put_us(gdcm::DataSet& set, std::uint16_t value) {
  gdcm::Attribute<Group, Element> attribute{value};
  set.Replace(attribute.GetAsDataElement());
}

// The elements every slice of the series shares.
gdcm::DataSet series_template(const Volume& volume, const DicomSeriesInfo& info, const DicomSeriesUids& uids,
                              double thickness, double spacing) {
  gdcm::DataSet set;
  put(set, 0x0008, 0x0008, gdcm::VR::CS, "DERIVED\\SECONDARY\\AXIAL");  // ImageType
  put(set, 0x0008, 0x0016, gdcm::VR::UI, ct_image_storage);             // SOPClassUID
  put(set, 0x0008, 0x0020, gdcm::VR::DA, "");                           // StudyDate (Type 2)
  put(set, 0x0008, 0x0030, gdcm::VR::TM, "");                           // StudyTime (Type 2)
  put(set, 0x0008, 0x0050, gdcm::VR::SH, "");                           // AccessionNumber (Type 2)
  put(set, 0x0008, 0x0060, gdcm::VR::CS, "CT");                         // Modality
  put(set, 0x0008, 0x0070, gdcm::VR::LO, "vakhum");                     // Manufacturer (Type 2)
  put(set, 0x0008, 0x0090, gdcm::VR::PN, "");                           // ReferringPhysicianName (Type 2)
  put(set, 0x0008, 0x1030, gdcm::VR::LO, info.study_description);
  put(set, 0x0008, 0x103e, gdcm::VR::LO, info.series_description);
  put(set, 0x0010, 0x0010, gdcm::VR::PN, info.patient_name);
  put(set, 0x0010, 0x0020, gdcm::VR::LO, info.patient_id);
  put(set, 0x0010, 0x0030, gdcm::VR::DA, "");  // PatientBirthDate (Type 2)
  put(set, 0x0010, 0x0040, gdcm::VR::CS, "");  // PatientSex (Type 2)
  put(set, 0x0018, 0x0050, gdcm::VR::DS, decimal_string(thickness));
  put(set, 0x0018, 0x0060, gdcm::VR::DS, "");  // KVP (Type 2)
  if (spacing > 0) put(set, 0x0018, 0x0088, gdcm::VR::DS, decimal_string(spacing));
  put(set, 0x0018, 0x5100, gdcm::VR::CS, info.patient_position);
  put(set, 0x0020, 0x000d, gdcm::VR::UI, uids.study);
  put(set, 0x0020, 0x000e, gdcm::VR::UI, uids.series);
  put(set, 0x0020, 0x0010, gdcm::VR::SH, info.study_id);
  put(set, 0x0020, 0x0011, gdcm::VR::IS, std::to_string(info.series_number));
  put(set, 0x0020, 0x0012, gdcm::VR::IS, "");  // AcquisitionNumber (Type 2)
  put(set, 0x0020, 0x0020, gdcm::VR::CS, "");  // PatientOrientation (Type 2C: IOP says it)
  const double orientation[6] = {volume.direction(0, 0), volume.direction(1, 0), volume.direction(2, 0),
                                 volume.direction(0, 1), volume.direction(1, 1), volume.direction(2, 1)};
  put(set, 0x0020, 0x0037, gdcm::VR::DS, decimal_strings(orientation, 6));
  put(set, 0x0020, 0x0052, gdcm::VR::UI, uids.frame_of_reference);
  put(set, 0x0020, 0x1040, gdcm::VR::LO, "");  // PositionReferenceIndicator (Type 2)
  put_us<0x0028, 0x0002>(set, 1);              // SamplesPerPixel
  put(set, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
  put_us<0x0028, 0x0010>(set, static_cast<std::uint16_t>(volume.rows));
  put_us<0x0028, 0x0011>(set, static_cast<std::uint16_t>(volume.columns));
  const double pixel_spacing[2] = {volume.row_spacing, volume.column_spacing};
  put(set, 0x0028, 0x0030, gdcm::VR::DS, decimal_strings(pixel_spacing, 2));
  put_us<0x0028, 0x0100>(set, 16);  // BitsAllocated
  put_us<0x0028, 0x0101>(set, 16);  // BitsStored
  put_us<0x0028, 0x0102>(set, 15);  // HighBit
  put_us<0x0028, 0x0103>(set, 1);   // PixelRepresentation: signed
  put(set, 0x0028, 0x1052, gdcm::VR::DS, std::to_string(info.rescale_intercept));
  put(set, 0x0028, 0x1053, gdcm::VR::DS, "1");
  put(set, 0x0028, 0x1054, gdcm::VR::LO, "HU");  // RescaleType
  return set;
}

// Slice k's stored values, little endian: HU - intercept, which must fit int16.
std::string stored_pixels(const Volume& volume, std::size_t slice, int intercept, const std::string& file) {
  const std::size_t count = volume.columns * volume.rows;
  const std::int16_t* hu = volume.voxels.data() + count * slice;
  std::string bytes(2 * count, '\0');
  for (std::size_t i = 0; i < count; ++i) {
    const int stored = int{hu[i]} - intercept;
    if (stored < -32768 || stored > 32767) {
      throw InputError(file + ": voxel (" + std::to_string(i % volume.columns) + ", " +
                       std::to_string(i / volume.columns) + ", " + std::to_string(slice) + ") of " +
                       std::to_string(hu[i]) + " HU minus RescaleIntercept " + std::to_string(intercept) +
                       " does not fit 16 signed bits");
    }
    const auto u = static_cast<std::uint16_t>(stored);
    bytes[2 * i] = static_cast<char>(u & 0xff);
    bytes[2 * i + 1] = static_cast<char>(u >> 8);
  }
  return bytes;
}

void check_info(const DicomSeriesInfo& info) {
  check_text(info.patient_name, 64, "patient name");
  check_text(info.patient_id, 64, "patient ID");
  check_text(info.study_id, 16, "study ID");
  check_text(info.study_description, 64, "study description");
  check_text(info.series_description, 64, "series description");
  check_text(info.patient_position, 16, "patient position", true);
  if (info.series_number < 1 || info.series_number > 99999) {
    throw InputError("DICOM series: series number " + std::to_string(info.series_number) + ": expected 1 to 99999");
  }
  if (info.rescale_intercept < -32768 || info.rescale_intercept > 32767) {
    throw InputError("DICOM series: RescaleIntercept " + std::to_string(info.rescale_intercept) +
                     ": expected -32768 to 32767");
  }
  if (!(info.slice_thickness >= 0) || !std::isfinite(info.slice_thickness)) {
    throw InputError("DICOM series: slice thickness " + format_shortest(info.slice_thickness) +
                     ": expected a positive number of mm, or 0 for the slice step");
  }
  if (info.file_extension.find('/') != std::string::npos || info.file_extension.find('\\') != std::string::npos) {
    throw InputError("DICOM series: file extension '" + info.file_extension + "' holds a path separator");
  }
}

}  // namespace

std::string name_based_uid(std::string_view root, std::string_view name) {
  if (!is_uid(root) || root.size() > max_root_length) {
    throw InputError("DICOM UID root '" + std::string(root) + "': expected at most " + std::to_string(max_root_length) +
                     " characters of digits and dots, no leading zero in a component (PS3.5 9.1)");
  }
  const std::string hex = sha256_hex(name);
  std::array<unsigned char, 16> bits{};
  for (std::size_t i = 0; i < bits.size(); ++i) {
    std::from_chars(hex.data() + 2 * i, hex.data() + 2 * i + 2, bits[i], 16);
  }
  std::string digits;
  if (root == "2.25") {
    bits[6] = static_cast<unsigned char>((bits[6] & 0x0f) | 0x80);  // version 8 (RFC 9562 §5.8)
    bits[8] = static_cast<unsigned char>((bits[8] & 0x3f) | 0x80);  // variant 10
    digits = decimal(bits);
  } else {
    digits = decimal(bits).substr(0, max_uid_length - instance_suffix_room - root.size() - 1);
  }
  return std::string(root) + "." + digits;
}

DicomSeriesUids dicom_series_uids(const DicomSeriesInfo& info, const std::string& frame_of_reference_uid) {
  if (!frame_of_reference_uid.empty() && !is_uid(frame_of_reference_uid)) {
    throw InputError("DICOM series: FrameOfReferenceUID '" + frame_of_reference_uid + "' is not a UID (PS3.5 9.1)");
  }
  // Newlines cannot occur in the texts (check_text), so the names cannot collide.
  const std::string study = info.patient_id + "\n" + info.study_id;
  DicomSeriesUids uids;
  uids.study = name_based_uid(info.uid_root, "vakhum study\n" + study);
  uids.frame_of_reference = frame_of_reference_uid.empty()
                                ? name_based_uid(info.uid_root, "vakhum frame of reference\n" + study)
                                : frame_of_reference_uid;
  uids.series = name_based_uid(info.uid_root, "vakhum series\n" + study + "\n" + std::to_string(info.series_number) +
                                                  "\n" + info.series_description);
  return uids;
}

std::vector<DicomFileBytes> dicom_series_files(const Volume& volume, const DicomSeriesInfo& info, std::size_t first,
                                               std::size_t count, std::size_t threads) {
  check_volume(volume, "DICOM series volume");
  check_info(info);
  if (first >= volume.slices) {
    throw InputError("DICOM series: first slice " + std::to_string(first) + " is beyond the volume's " +
                     std::to_string(volume.slices));
  }
  count = std::min(count, volume.slices - first);
  if (count == 0) throw InputError("DICOM series: no slice to write");
  if (volume.columns > 65535 || volume.rows > 65535) {
    throw InputError("DICOM series: " + std::to_string(volume.columns) + " x " + std::to_string(volume.rows) +
                     " pixels: Rows and Columns must be at most 65535");
  }
  const DicomSeriesUids uids = dicom_series_uids(info, volume.frame_of_reference_uid);

  // The step between the written slices when it is even (as uniform_slice_spacing judges it).
  double spacing = 0.0;
  if (count >= 2) {
    Volume range;
    range.slice_offsets.assign(volume.slice_offsets.begin() + static_cast<std::ptrdiff_t>(first),
                               volume.slice_offsets.begin() + static_cast<std::ptrdiff_t>(first + count));
    spacing = uniform_slice_spacing(range);
  }
  const double thickness = info.slice_thickness > 0 ? info.slice_thickness : spacing;
  if (!(thickness > 0)) {
    throw InputError("DICOM series '" + info.series_description +
                     "': slice thickness 0 asks for the slice step, but the slices written are " +
                     (count < 2 ? "one" : "unevenly spaced") + ": give the thickness");
  }

  gdcm::Trace::WarningOff();
  const gdcm::DataSet shared = series_template(volume, info, uids, thickness, spacing);
  const Eigen::Vector3d normal = volume.direction.col(2);
  std::vector<DicomFileBytes> files(count);
  parallel_for(count, threads, [&](std::size_t i, std::size_t) {
    const std::size_t slice = first + i;
    const std::string instance = std::to_string(i + 1);
    const std::string sop_uid = uids.series + "." + instance;
    const std::string name = sop_uid + info.file_extension;
    const Eigen::Vector3d position = volume.origin + normal * volume.slice_offsets[slice];

    gdcm::Writer writer;
    gdcm::File& file = writer.GetFile();
    file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& set = file.GetDataSet();
    set = shared;
    put(set, 0x0008, 0x0018, gdcm::VR::UI, sop_uid);
    put(set, 0x0020, 0x0013, gdcm::VR::IS, instance);
    put(set, 0x0020, 0x0032, gdcm::VR::DS, decimal_strings(position.data(), 3));
    put(set, 0x0020, 0x1041, gdcm::VR::DS, decimal_string(position.dot(normal)));  // SliceLocation
    const std::string pixels = stored_pixels(volume, slice, info.rescale_intercept, name);
    gdcm::DataElement pixel_data(gdcm::Tag(0x7fe0, 0x0010));
    pixel_data.SetVR(gdcm::VR::OW);
    pixel_data.SetByteValue(pixels.data(), static_cast<std::uint32_t>(pixels.size()));
    set.Replace(pixel_data);

    std::ostringstream out;
    writer.SetStream(out);
    if (!writer.Write()) throw std::runtime_error(name + ": GDCM cannot write the DICOM file");
    files[i] = {name, std::move(out).str()};
  });
  return files;
}

std::vector<std::filesystem::path> write_dicom_series(const std::filesystem::path& folder, const Volume& volume,
                                                      const DicomSeriesInfo& info, std::size_t first,
                                                      std::size_t count, std::size_t threads) {
  const std::vector<DicomFileBytes> files = dicom_series_files(volume, info, first, count, threads);
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> paths;
  paths.reserve(files.size());
  for (const auto& [name, bytes] : files) {
    paths.push_back(folder / name);
    write_file_atomically(paths.back(), bytes);
  }
  return paths;
}

}  // namespace vakhum
