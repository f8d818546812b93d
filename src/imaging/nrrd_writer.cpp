// NRRD0004 writer (teem format specification, "space directions" form).
#include <bit>

#include "vakhum/imaging/nrrd.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {

static_assert(std::endian::native == std::endian::little,
              "NRRD is written \"endian: little\" straight from the volume's memory");

void write_nrrd(const Volume& volume, const std::filesystem::path& path) {
  check_volume(volume, path.string());
  const double dz = volume.slices > 1 ? uniform_slice_spacing(volume) : 1.0;
  if (dz == 0.0) {
    throw InputError(path.string() + ": the volume's slices are not evenly spaced; resample it first (--spacing)");
  }
  const auto vector_text = [](const Eigen::Vector3d& v) {
    std::string text(1, '(');
    for (int i = 0; i < 3; ++i) {
      text += format_shortest(v[i]);
      text += i < 2 ? ',' : ')';
    }
    return text;
  };
  std::string header = "NRRD0004\n# vakhum CT volume in the CT frame (guide 3.2)";
  if (!volume.frame_of_reference_uid.empty()) header += ", FrameOfReferenceUID " + volume.frame_of_reference_uid;
  header += "\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: " + std::to_string(volume.columns) +
            " " + std::to_string(volume.rows) + " " + std::to_string(volume.slices) + "\nspace directions: " +
            vector_text(volume.direction.col(0) * volume.column_spacing) + " " +
            vector_text(volume.direction.col(1) * volume.row_spacing) + " " + vector_text(volume.direction.col(2) * dz) +
            "\nkinds: domain domain domain\nendian: little\nencoding: raw\nspace units: \"mm\" \"mm\" \"mm\"\n"
            "space origin: " + vector_text(volume.origin) + "\n\n";
  AtomicOutput out(path);
  out.write(header);
  // The voxels as they are in memory, int16 little-endian: one write, no copy.
  out.write({reinterpret_cast<const char*>(volume.voxels.data()), volume.voxels.size() * sizeof(std::int16_t)});
  out.commit();
}

}  // namespace vakhum
