#pragma once
// The joint angles of a trial as JSON (kinematics/joint_angles.h), shaped
// for a time-series chart (the website's /api/pgd/{id}/angles.json, drawn
// with uPlot, whose data is [x values, y values, ...]):
//
//   {"frames": 330, "interval_s": 0.01, "units": "degrees",
//    "convention": "...", "components": ["flexion", "adduction", "rotation"],
//    "time_s": [0, 0.01, ...],
//    "joints": {"hip_r": {"side": "right", "joint": "hip",
//                         "flexion": [...], "adduction": [...], "rotation": [...]},
//               "knee_r": ..., "ankle_r": ..., "hip_l": ..., ...}}
//
// One value per frame in every array; time from 0 s at frame 1, as the CSV
// of joint_angles_csv.h; joints in the order of JointAngles::series, keyed
// <joint>_<r|l>. Numbers are rounded to 6 decimals, as the CSV prints them,
// so that both give the same values. Signs: kinematics/jcs_angles.h.

#include <nlohmann/json.hpp>

#include "vakhum/kinematics/joint_angles.h"

namespace vakhum {

/// The JSON object above.
nlohmann::ordered_json joint_angles_json(const JointAngles& angles);

}  // namespace vakhum
