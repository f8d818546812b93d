#pragma once
// A synthetic CT written with GDCM, as the tests' fixtures: known objects
// at known HU, in series of chosen slice positions, file names shuffled.
//
// Objects (CT frame, mm): a cylinder along z about (0, 0), cortical shell
// r <= 20 at 1500 HU around a core r <= 12 whose HU rises linearly with z
// (200 + 2 z, so that trilinear interpolation across slices is exact); a
// sphere of radius 8 about (24, 24, 60) at 800 HU; -1000 HU air elsewhere.

#include <gdcmAttribute.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageWriter.h>
#include <gdcmTrace.h>
#include <gdcmUIDGenerator.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace vakhum::test {

inline Eigen::Vector3d sphere_centre() { return {24, 24, 60}; }
inline constexpr double sphere_radius = 8;

inline double synthetic_hu(const Eigen::Vector3d& p) {
  const double r = std::hypot(p.x(), p.y());
  if (r <= 12) return 200 + 2 * p.z();
  if (r <= 20) return 1500;
  if ((p - sphere_centre()).norm() <= sphere_radius) return 800;
  return -1000;
}

struct SyntheticSeries {
  std::vector<double> z;       ///< slice positions (IPP z), mm
  double thickness = 1.0;      ///< SliceThickness
  int series_number = 1;
  std::string description = "synthetic";
  /// ImageOrientationPatient; the default is axial
  Eigen::Vector3d row_direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d column_direction = Eigen::Vector3d::UnitY();
  gdcm::TransferSyntax::TSType syntax = gdcm::TransferSyntax::ExplicitVRLittleEndian;
};

struct SyntheticStudy {
  std::string study_uid;
  std::string frame_uid;
  unsigned size = 84;         ///< rows = columns
  double pixel = 0.8;         ///< mm
  /// IPP x, y of the first pixel: the grid is centred on the cylinder axis.
  double corner() const { return -0.5 * pixel * (size - 1); }
};

inline SyntheticStudy new_study() {
  gdcm::UIDGenerator uids;
  return {uids.Generate(), uids.Generate()};
}

/// Writes one slice of `series` at z into `file`.
inline void write_synthetic_slice(const std::filesystem::path& file, const SyntheticStudy& study,
                                  const SyntheticSeries& series, const std::string& series_uid, double z,
                                  int instance) {
  gdcm::Trace::WarningOff();  // GDCM notes defaults it fills in while writing
  gdcm::ImageWriter writer;
  gdcm::Image& image = writer.GetImage();
  image.SetNumberOfDimensions(2);
  image.SetDimension(0, study.size);
  image.SetDimension(1, study.size);
  image.SetPixelFormat(gdcm::PixelFormat::INT16);
  image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
  image.SetSpacing(0, study.pixel);
  image.SetSpacing(1, study.pixel);
  image.SetSpacing(2, series.thickness);
  const Eigen::Vector3d n = series.row_direction.cross(series.column_direction);
  const Eigen::Vector3d origin = series.row_direction * study.corner() + series.column_direction * study.corner() + n * z;
  for (unsigned i = 0; i < 3; ++i) image.SetOrigin(i, origin[i]);
  const double cosines[6] = {series.row_direction.x(), series.row_direction.y(), series.row_direction.z(),
                             series.column_direction.x(), series.column_direction.y(), series.column_direction.z()};
  image.SetDirectionCosines(cosines);
  image.SetIntercept(-1024);
  image.SetSlope(1);
  std::vector<std::int16_t> stored(std::size_t{study.size} * study.size);
  for (unsigned row = 0; row < study.size; ++row) {
    for (unsigned column = 0; column < study.size; ++column) {
      const Eigen::Vector3d p = origin + series.row_direction * (column * study.pixel) +
                                series.column_direction * (row * study.pixel);
      stored[row * study.size + column] = static_cast<std::int16_t>(std::lround(synthetic_hu(p)) + 1024);
    }
  }
  gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
  pixels.SetByteValue(reinterpret_cast<const char*>(stored.data()), static_cast<std::uint32_t>(stored.size() * 2));
  image.SetDataElement(pixels);
  image.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);

  gdcm::DataSet& ds = writer.GetFile().GetDataSet();
  gdcm::UIDGenerator uids;
  const auto put = [&](std::uint16_t group, std::uint16_t element, const std::string& value, gdcm::VR vr) {
    gdcm::DataElement e(gdcm::Tag(group, element));
    e.SetVR(vr);
    std::string padded = value;
    if (padded.size() % 2) padded += vr == gdcm::VR::UI ? '\0' : ' ';
    e.SetByteValue(padded.data(), static_cast<std::uint32_t>(padded.size()));
    ds.Replace(e);
  };
  put(0x0008, 0x0016, "1.2.840.10008.5.1.4.1.1.2", gdcm::VR::UI);  // CT Image Storage
  put(0x0008, 0x0018, uids.Generate(), gdcm::VR::UI);
  put(0x0008, 0x0060, "CT", gdcm::VR::CS);
  put(0x0008, 0x103e, series.description, gdcm::VR::LO);
  put(0x0018, 0x0050, std::to_string(series.thickness), gdcm::VR::DS);
  put(0x0020, 0x000d, study.study_uid, gdcm::VR::UI);
  put(0x0020, 0x000e, series_uid, gdcm::VR::UI);
  put(0x0020, 0x0052, study.frame_uid, gdcm::VR::UI);
  put(0x0020, 0x0011, std::to_string(series.series_number), gdcm::VR::IS);
  put(0x0020, 0x0013, std::to_string(instance), gdcm::VR::IS);

  if (series.syntax != gdcm::TransferSyntax::ExplicitVRLittleEndian) {
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(series.syntax);
    change.SetInput(image);
    if (!change.Change()) throw std::runtime_error("GDCM cannot encode the fixture in the requested syntax");
    writer.SetImage(change.GetOutput());
  }
  writer.SetFileName(file.c_str());
  if (!writer.Write()) throw std::runtime_error("GDCM failed to write " + file.string());
}

/// Writes every slice of `series` into `folder` under shuffled names; returns the files.
inline std::vector<std::filesystem::path> write_synthetic_series(const std::filesystem::path& folder,
                                                                 const SyntheticStudy& study,
                                                                 const SyntheticSeries& series, unsigned seed = 1) {
  std::filesystem::create_directories(folder);
  gdcm::UIDGenerator uids;
  const std::string series_uid = uids.Generate();
  std::vector<std::size_t> order(series.z.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  std::vector<std::filesystem::path> files;
  for (std::size_t i = 0; i < order.size(); ++i) {
    // The name says nothing about the position: the reader must use IPP.
    const auto file = folder / ("IM" + std::to_string(series.series_number) + "_" + std::to_string(1000 + i));
    write_synthetic_slice(file, study, series, series_uid, series.z[order[i]], static_cast<int>(order[i]) + 1);
    files.push_back(file);
  }
  return files;
}

/// One slice of `size` x `size` pixels at z = 30 in `syntax`, written into
/// `folder`: the file, for the tests of one codec's stream.
inline std::filesystem::path write_one_slice(const std::filesystem::path& folder, gdcm::TransferSyntax::TSType syntax,
                                             unsigned size = 16) {
  SyntheticStudy study = new_study();
  study.size = size;
  SyntheticSeries series{{30}, 1.0, 1, "one"};
  series.syntax = syntax;
  return write_synthetic_series(folder, study, series).at(0);
}

/// Positions first, first + step, ... up to last.
inline std::vector<double> positions(double first, double last, double step) {
  std::vector<double> z;
  for (double p = first; p <= last + 1e-9; p += step) z.push_back(p);
  return z;
}

/// Table 1 in small, under `folder`/seq1 and /seq2: a 1 mm sequence (z 0..40)
/// and a 3 mm one (z 36..120) that overlap it, file order shuffled.
inline void write_two_sequences(const std::filesystem::path& folder, const SyntheticStudy& study) {
  write_synthetic_series(folder / "seq1", study, {positions(0, 40, 1), 1.0, 1, "joint 1 mm"}, 7);
  write_synthetic_series(folder / "seq2", study, {positions(36, 120, 3), 3.0, 2, "diaphysis 3 mm"}, 8);
}

/// Two datasets under `folder`/a and /b: 5 slices (z 0..4) of 8 x 8 pixels
/// of 0.8 mm, and 6 (z 5..20, 3 mm) of pixels of 1.6 mm, a grid that cannot
/// stack with the first.
inline void write_two_pixel_grids(const std::filesystem::path& folder) {
  SyntheticStudy study = new_study();
  study.size = 8;
  write_synthetic_series(folder / "a", study, {positions(0, 4, 1), 1.0, 1, "a"});
  SyntheticStudy coarse = study;
  coarse.pixel = 1.6;
  write_synthetic_series(folder / "b", coarse, {positions(5, 20, 3), 3.0, 2, "b"});
}

}  // namespace vakhum::test
