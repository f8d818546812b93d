// Guide §5.2: D_low->up = C_low->up . D_low, as files (assemble_skeleton.h).
#include "vakhum/skeleton/assemble_skeleton.h"

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/input_file.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/bone_outputs.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {

namespace fs = std::filesystem;

std::vector<fs::path> assemble_skeleton(const SkeletonFiles& files, const Eigen::Matrix4d& low_to_up,
                                        const fs::path& folder, const AssembleOptions& options) {
  // 1. Every output checked and staged before any input is read.
  std::vector<fs::path> bones = files.up_bones, tables = files.up_landmarks;
  bones.insert(bones.end(), files.low_bones.begin(), files.low_bones.end());
  tables.insert(tables.end(), files.low_landmarks.begin(), files.low_landmarks.end());
  std::vector<fs::path> all = bones;
  all.insert(all.end(), tables.begin(), tables.end());
  OutputSet outputs;
  std::vector<fs::path> at = add_bone_outputs(outputs, folder, bones);
  const std::vector<fs::path> table_at = add_bone_outputs(outputs, folder, tables, true);
  at.insert(at.end(), table_at.begin(), table_at.end());  // names are unique across both: OutputSet refuses twice
  // 2. The lower files read and moved first, so that a bad one stops the
  // work before the copies are made.
  std::vector<TriMesh> moved;
  for (const auto& file : files.low_bones) moved.push_back(align_mesh(read_mesh(file), low_to_up));
  std::vector<LandmarkTable> moved_tables;
  for (const auto& file : files.low_landmarks) {
    moved_tables.push_back(align_landmarks(read_landmark_table(file), low_to_up));
  }
  // 3. Written under their staging names, then committed together.
  std::size_t k = 0;
  for (const auto& file : files.up_bones) write_file_atomically(at[k++], read_file(file));  // may be a member
  for (const TriMesh& mesh : moved) write_mesh(mesh, at[k++], MeshWriteOptions{options.ascii});
  for (const auto& file : files.up_landmarks) write_file_atomically(at[k++], read_file(file));
  for (const LandmarkTable& table : moved_tables) write_landmark_table(table, at[k++]);
  outputs.commit();
  std::vector<fs::path> written;
  for (const auto& input : all) written.push_back(folder / input.filename());
  return written;
}

}  // namespace vakhum
