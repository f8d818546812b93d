// NIfTI-1 writer (nifti1.h; qform quaternion as in nifti1_io.c mat44_to_quatern).
#include <Eigen/Geometry>
#include <bit>
#include <cstring>

#include "vakhum/io/gzip.h"
#include "vakhum/imaging/nifti.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/byte_order.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

void put16(std::string& h, std::size_t offset, std::int16_t value) {
  const auto v = static_cast<std::uint16_t>(value);
  h[offset] = static_cast<char>(v & 0xff);
  h[offset + 1] = static_cast<char>(v >> 8);
}
void put32(std::string& h, std::size_t offset, std::int32_t value) {
  store_le32(reinterpret_cast<unsigned char*>(h.data() + offset), static_cast<std::uint32_t>(value));
}
void put_float(std::string& h, std::size_t offset, double value) {
  store_le_float(reinterpret_cast<unsigned char*>(h.data() + offset), static_cast<float>(value));
}

static_assert(std::endian::native == std::endian::little,
              "NIfTI is written little-endian straight from the volume's memory");

}  // namespace

void write_nifti(const Volume& volume, const std::filesystem::path& path) {
  check_volume(volume, path.string());
  const double dz = volume.slices > 1 ? uniform_slice_spacing(volume) : 1.0;
  if (dz == 0.0) {
    throw InputError(path.string() + ": the volume's slices are not evenly spaced; resample it first (--spacing)");
  }
  if (volume.columns > 32767 || volume.rows > 32767 || volume.slices > 32767) {
    throw InputError(path.string() + ": NIfTI-1 sizes are at most 32767 per axis");
  }
  // LPS (DICOM) -> RAS (NIfTI).
  const Eigen::Matrix3d to_ras = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  Eigen::Matrix3d rotation = to_ras * volume.direction;
  const Eigen::Vector3d spacing(volume.column_spacing, volume.row_spacing, dz);
  const Eigen::Matrix3d linear = rotation * spacing.asDiagonal();
  const Eigen::Vector3d origin = to_ras * volume.origin;
  double qfac = 1.0;
  if (rotation.determinant() < 0) {
    qfac = -1.0;
    rotation.col(2) *= -1.0;
  }
  Eigen::Quaterniond q(rotation);
  if (q.w() < 0) q.coeffs() *= -1.0;  // nifti1: a = w >= 0, stored as b, c, d

  std::string header(352, '\0');
  put32(header, 0, 348);
  header[38] = 'r';
  put16(header, 40, 3);
  put16(header, 42, static_cast<std::int16_t>(volume.columns));
  put16(header, 44, static_cast<std::int16_t>(volume.rows));
  put16(header, 46, static_cast<std::int16_t>(volume.slices));
  for (int i = 4; i < 8; ++i) put16(header, 40 + 2 * static_cast<std::size_t>(i), 1);
  put16(header, 70, 4);   // DT_INT16
  put16(header, 72, 16);  // bitpix
  put_float(header, 76, qfac);
  for (int i = 0; i < 3; ++i) put_float(header, 80 + 4 * static_cast<std::size_t>(i), spacing[i]);
  put_float(header, 108, 352);  // vox_offset
  put_float(header, 112, 1.0);  // scl_slope
  header[123] = 2;              // xyzt_units: NIFTI_UNITS_MM
  std::string description = "vakhum CT, HU";
  if (!volume.frame_of_reference_uid.empty()) description += ", FoR " + volume.frame_of_reference_uid;
  std::memcpy(header.data() + 148, description.data(), std::min<std::size_t>(description.size(), 79));
  put16(header, 252, 1);  // qform_code: NIFTI_XFORM_SCANNER_ANAT
  put16(header, 254, 1);  // sform_code
  put_float(header, 256, q.x());
  put_float(header, 260, q.y());
  put_float(header, 264, q.z());
  for (int i = 0; i < 3; ++i) put_float(header, 268 + 4 * static_cast<std::size_t>(i), origin[i]);
  for (int row = 0; row < 3; ++row) {
    for (int c = 0; c < 3; ++c) put_float(header, 280 + 16 * static_cast<std::size_t>(row) + 4 * static_cast<std::size_t>(c), linear(row, c));
    put_float(header, 280 + 16 * static_cast<std::size_t>(row) + 12, origin[row]);
  }
  std::memcpy(header.data() + 344, "n+1", 4);

  // The voxels as they are in memory, int16 little-endian: written without a
  // copy; gzip compresses one buffer, header and voxels.
  const std::string_view voxels(reinterpret_cast<const char*>(volume.voxels.data()),
                                volume.voxels.size() * sizeof(std::int16_t));
  if (path.extension() == ".gz") {
    std::string file = std::move(header);
    file.append(voxels);
    write_file_atomically(path, gzip_compress(file, 1));
    return;
  }
  AtomicOutput out(path);
  out.write(header);
  out.write(voxels);
  out.commit();
}

}  // namespace vakhum
