#pragma once
// Baking a skeleton in motion: the position of every vertex of every bone at
// every frame of a trial (guide §6.4: Eq. 9 has taken the bones into the
// kinematics reference posture; Eq. 4 with Eq. 5 then moves them),
//   p_n = R_n q + d_n,
// q a posed vertex (PosedBone::mesh), (R_n, d_n) Eq. 5 of the bone's segment
// at frame n. For users who need every vertex at every frame, e.g. to study
// the distance between bones during the motion.
//
// The output is streamed: a block of about 1 MiB (several frames of a small
// skeleton, or a run of vertices of one frame of a large one) is computed,
// written from its own memory and its buffer reused, so memory stays at the
// posed meshes plus one block per thread, whatever the number of frames or
// vertices. The blocks are computed in parallel, one per thread
// (io/parallel.h: --threads, VAKHUM_THREADS), and written in frame order.
// Layouts: docs/bake-format.md.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vakhum/kinematics/simulation.h"
#include "vakhum/kinematics/trial.h"
#include "vakhum/skeleton/posed_bone.h"

namespace vakhum {

enum class BakeFormat {
  binary_float32,  ///< one file: JSON header line, triangles, frame-major float32 LE positions
  binary_float64,  ///< the same with float64 LE positions
  /// The same with each bone's vertices as int16 LE multiples of a per-bone
  /// scale about the bone's centre, whose position (float64 LE) each frame
  /// holds: half the bytes of float32, every vertex within
  /// bake_int16_max_error of Eq. 4 (docs/bake-format.md).
  binary_int16,
  vtk_series,      ///< a folder: a ParaView .pvd collection and one binary .vtp per frame (Float32)
};

/// "float32", "float64", "int16" or "vtk" -> the format; InputError listing them otherwise.
BakeFormat parse_bake_format(std::string_view name);

/// The format a bake written to `out` has unless one is named: the VTK
/// series for a .pvd collection or a folder (no extension, or a trailing
/// '/'), float32 otherwise (OUT.bin).
BakeFormat default_bake_format(const std::filesystem::path& out);

/// Magic of the binary header ("format" field), and its version.
inline constexpr std::string_view bake_format_name = "vakhum-bake";
inline constexpr int bake_format_version = 1;

/// The int16 layout's bound, mm: no decoded vertex is farther than this from
/// its exact position (Eq. 4 in float64). It holds for bones whose vertices
/// lie within bake_int16_max_radius of the middle of their bounding box,
/// 2 * 32767 * bound / sqrt(3) (a femur reaches about 250 mm).
inline constexpr double bake_int16_max_error = 0.01;
inline constexpr double bake_int16_max_radius = 2 * 32767 * bake_int16_max_error / 1.7320508075688772;

struct BakeSummary {
  std::size_t frames = 0;      ///< frames written (the DOF frame count of the bones' segments)
  double interval = 0.0;       ///< s between frames (the DOF interval)
  std::size_t bones = 0;
  std::size_t vertices = 0;    ///< per frame, all bones
  std::size_t triangles = 0;   ///< all bones
  std::uint64_t bytes = 0;     ///< written in all
};

/// Writes the position of every vertex of every bone at every frame to
/// `out` (a file for the binary formats; a folder for vtk_series, holding
/// <folder name>.pvd and frame_000001.vtp ...). Atomic: the file, or the
/// folder, is written under a temporary name and renamed into place; on
/// any error nothing is left behind.
/// InputError, before anything is written, if `bones` is empty, a bone's
/// segment has no URP or no DOF record in the trial (naming the bone and
/// the segment), the bones' segments disagree on frame count or interval, or
/// (int16) a bone reaches beyond bake_int16_max_radius from its centre.
/// `progress`, if set, is called with (frames written, frames).
BakeSummary bake_vertices(const Trial& trial, const std::vector<PosedBone>& bones, const std::filesystem::path& out,
                          BakeFormat format, const ProgressCallback& progress = {});

}  // namespace vakhum
