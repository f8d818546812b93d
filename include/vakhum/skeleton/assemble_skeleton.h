#pragma once
// Guide §5.2 (morphology visualisation) as files: the bone models of the
// two CT datasets in one frame, the upper one's. Each file of the upper
// dataset D_up is copied as it is; each of the lower dataset D_low is moved
// into the upper CT frame by the alignment,
//   D_low->up = C_low->up . D_low                                   (§5.2)
// (align_mesh for a bone, align_landmarks for a landmark table in its CT
// frame, guide Table 6), so that the folder displays as Figure 6's right
// image. `vakhum skeleton assemble`; the still scene of the same skeleton
// is full_skeleton.h.

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace vakhum {

struct SkeletonFiles {
  std::vector<std::filesystem::path> up_bones;       ///< surface files of D_up (any format of mesh_io.h)
  std::vector<std::filesystem::path> low_bones;      ///< surface files of D_low
  std::vector<std::filesystem::path> up_landmarks;   ///< landmark tables of D_up, in its CT frame
  std::vector<std::filesystem::path> low_landmarks;  ///< landmark tables of D_low, in its CT frame
};

struct AssembleOptions {
  bool ascii = false;  ///< ASCII output (STL, SURF, PLY) for the moved bones
};

/// Writes every file of `files` into `folder` under its own name, the
/// upper ones as they are (byte for byte; an archive member too), the lower
/// ones moved by `low_to_up` (a general 4x4: the caller decides whether a
/// non-rigid one is accepted) in their own format; a moved landmark table
/// is written in the canonical layout (landmark_table_io.h).
/// All files or none (OutputSet, io/atomic_output.h): two inputs of one
/// name (InputError) and an output that cannot be written (OutputPathError)
/// are refused before any input is read, and a failure later leaves
/// `folder` as it was. `folder` is made, with the folders above it.
/// @return the files written, in the order up bones, low bones, up
/// landmarks, low landmarks
std::vector<std::filesystem::path> assemble_skeleton(const SkeletonFiles& files, const Eigen::Matrix4d& low_to_up,
                                                     const std::filesystem::path& folder,
                                                     const AssembleOptions& options = {});

}  // namespace vakhum
