// NIfTI-1 reader (nifti1.h: sform, else qform as in nifti1_io.c
// quatern_to_mat44, else pixdim).
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include "vakhum/io/gzip.h"
#include "vakhum/imaging/nifti.h"
#include "vakhum/io/input_file.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

Volume read_nifti(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::string bytes = read_file(path);
  if (is_gzip(bytes)) {
    // deflate gives at most 1032 bytes a byte; never more than the largest
    // volume read, its header and a few extensions.
    const std::size_t limit = std::min<std::uint64_t>(std::max<std::uint64_t>(std::uint64_t{bytes.size()} * 1100, 1 << 20),
                                                      nifti_max_bytes + (1 << 20));
    bytes = gzip_decompress(bytes, limit, name);
  }
  if (bytes.size() < 348) throw ParseError(name, 0, "byte 0: " + std::to_string(bytes.size()) + " bytes, too short for a NIfTI-1 header (348)");
  const auto* h = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool little = load_le32(h) == 348;
  if (!little && load_be32(h) != 348) throw ParseError(name, 0, "byte 0: sizeof_hdr is not 348: not a NIfTI-1 file");
  const auto i16 = [&](std::size_t o) { return static_cast<std::int16_t>(little ? load_le16(h + o) : load_be16(h + o)); };
  const auto f32 = [&](std::size_t o) { return static_cast<double>(std::bit_cast<float>(little ? load_le32(h + o) : load_be32(h + o))); };
  if (std::string_view(bytes.data() + 344, 3) != "n+1") {
    throw ParseError(name, 0, "byte 344: magic is not \"n+1\" (only single-file NIfTI-1 is read)");
  }
  const int dims = i16(40);
  if (dims < 3 || dims > 7) throw ParseError(name, 0, "byte 40: dim[0] must be 3 to 7, found " + std::to_string(dims));
  for (int i = 4; i <= dims; ++i) {
    if (i16(40 + 2 * static_cast<std::size_t>(i)) != 1) throw ParseError(name, 0, "byte 40: only 3-D volumes are read (dim[" + std::to_string(i) + "] > 1)");
  }
  const int nx = i16(42), ny = i16(44), nz = i16(46);
  if (nx <= 0 || ny <= 0 || nz <= 0) throw ParseError(name, 0, "byte 42: sizes must be positive");
  if (i16(70) != 4 || i16(72) != 16) {
    throw ParseError(name, 0, "byte 70: datatype " + std::to_string(i16(70)) + " is not supported: expected 4 (int16)");
  }
  // vox_offset (byte 108), a float: checked as one before any cast. The
  // voxels follow the 348-byte header and its 4-byte extension flag, so an
  // offset below 352 (0 from old writers) means 352, as nifti1_io.c reads it;
  // a fractional one is floored, as its (int) cast does.
  const double offset = f32(108);
  if (!std::isfinite(offset) || offset < 0 || offset > static_cast<double>(bytes.size())) {
    std::array<char, 32> text{};  // the float as written: 1e+30, not its double's digits
    const auto written = std::to_chars(text.data(), text.data() + text.size(), static_cast<float>(offset));
    throw ParseError(name, 0, "byte 108: vox_offset " + std::string(text.data(), written.ptr) + " is not an offset into the " +
                                  std::to_string(bytes.size()) + "-byte file");
  }
  const auto data_offset = static_cast<std::size_t>(std::max(std::floor(offset), 352.0));
  const std::size_t count = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  if (count * 2 > nifti_max_bytes) {
    throw ParseError(name, 0, "byte 42: " + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz) +
                                  " voxels: more than the " + std::to_string(nifti_max_bytes >> 30) + " GiB of the largest volume read");
  }
  if (data_offset > bytes.size() || bytes.size() - data_offset < count * 2) {
    throw ParseError(name, 0, "byte " + std::to_string(data_offset) + ": data cut short: " + std::to_string(count * 2) +
                                  " bytes expected, " + std::to_string(bytes.size() > data_offset ? bytes.size() - data_offset : 0) +
                                  " present");
  }

  // Geometry in RAS, then LPS.
  Eigen::Matrix3d linear;
  Eigen::Vector3d origin;
  const Eigen::Vector3d pixdim(std::abs(f32(80)), std::abs(f32(84)), std::abs(f32(88)));
  if (i16(254) > 0) {
    for (int row = 0; row < 3; ++row) {
      for (int c = 0; c < 3; ++c) linear(row, c) = f32(280 + 16 * static_cast<std::size_t>(row) + 4 * static_cast<std::size_t>(c));
      origin[row] = f32(280 + 16 * static_cast<std::size_t>(row) + 12);
    }
  } else if (i16(252) > 0) {
    const double b = f32(256), c = f32(260), d = f32(264);
    const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
    Eigen::Matrix3d rotation = Eigen::Quaterniond(a, b, c, d).normalized().toRotationMatrix();
    if (f32(76) < 0) rotation.col(2) *= -1.0;
    linear = rotation * pixdim.asDiagonal();
    origin = Eigen::Vector3d(f32(268), f32(272), f32(276));
  } else {
    linear = pixdim.asDiagonal();
    origin.setZero();
  }
  const Eigen::Matrix3d to_lps = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  linear = to_lps * linear;
  Volume volume;
  volume.columns = static_cast<std::size_t>(nx);
  volume.rows = static_cast<std::size_t>(ny);
  volume.slices = static_cast<std::size_t>(nz);
  volume.origin = to_lps * origin;
  volume.column_spacing = linear.col(0).norm();
  volume.row_spacing = linear.col(1).norm();
  const double dz = linear.col(2).norm();
  for (int i = 0; i < 3; ++i) volume.direction.col(i) = linear.col(i).normalized();
  if (!volume.direction.isUnitary(1e-3)) {
    throw ParseError(name, 0, "byte 280: the affine's axes are not orthogonal (sheared volumes are not read)");
  }
  // float32 headers: re-orthonormalise the axes.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(volume.direction, Eigen::ComputeFullU | Eigen::ComputeFullV);
  volume.direction = svd.matrixU() * svd.matrixV().transpose();
  for (std::size_t k = 0; k < volume.slices; ++k) volume.slice_offsets.push_back(static_cast<double>(k) * dz);

  const double slope = f32(112), intercept = f32(116);
  const bool scaled = slope != 0 && (slope != 1 || intercept != 0);
  volume.voxels.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int16_t stored = i16(data_offset + 2 * i);
    volume.voxels[i] = scaled ? static_cast<std::int16_t>(std::clamp(std::lround(slope * stored + intercept), -32768L, 32767L))
                              : stored;
  }
  try {
    check_volume(volume, name);
  } catch (const std::invalid_argument& e) {
    throw ParseError(name, 0, std::string(e.what()).substr(name.size() + 2));
  }
  return volume;
}

}  // namespace vakhum
