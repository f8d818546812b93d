#pragma once
// §6.3, Eq. 5 (Eq. 7-8 for every segment): R_n and d_n, the transform from
// the reference posture to frame n, of every frame of the chosen segments
// of a trial, as the files `vakhum pgd pose -o` writes, chosen by the
// extension:
//   .csv  one row per frame and segment:
//           frame,time,segment,r11,r12,r13,r21,r22,r23,r31,r32,r33,dx,dy,dz
//         rows ordered by frame, then segment in the given order; frames
//         from 1, time (frame - 1) * interval in s, r with 9 decimals, d in
//         mm with 6. A segment with fewer frames than the longest has no row
//         after its last.
//   .npy  the same numbers as float64, bit for bit those the CSV rounds, in
//         numpy's .npy format (np.load reads it): a structured array of
//         shape (frames,) with one field per segment, in the given order,
//         named by its code, each 12 float64 (r11..r33, dx, dy, dz), NaN
//         where the CSV has no row. docs/poses-npy.md.
//   .bin  the .npy file's data without its header: frames x segments x 12
//         little-endian float64, C order (np.fromfile(path, "<f8")).
// Written atomically; Eq. 5 and the formatting run in blocks of frames on
// every thread (parallel_ordered), written in order as each is done.

#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/kinematics/simulation.h"
#include "vakhum/kinematics/trial.h"

namespace vakhum {

enum class PoseTableFormat { csv, npy, raw };

/// The endings pose_table_format knows, for checking an output path before
/// any work (io/atomic_output.h OutputRules::extensions).
inline const std::vector<std::string> pose_table_extensions = {".csv", ".npy", ".bin"};

/// The format an output path asks for, from its extension (any case);
/// InputError (io/parse_error.h) for any other.
PoseTableFormat pose_table_format(const std::filesystem::path& path);

/// Writes the poses of every frame of `segments` (each must have URP and
/// DOF records: InputError naming it otherwise) in `format`. The .npy
/// format needs distinct segments (its field names): InputError otherwise.
void write_pose_table(const Trial& trial, const std::vector<std::string>& segments,
                      const std::filesystem::path& path, PoseTableFormat format, const ProgressCallback& progress = {});

/// write_pose_table in the CSV format, whatever the path's extension.
void write_pose_table_csv(const Trial& trial, const std::vector<std::string>& segments,
                          const std::filesystem::path& path, const ProgressCallback& progress = {});

}  // namespace vakhum
