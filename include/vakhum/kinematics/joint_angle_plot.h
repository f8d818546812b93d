#pragma once
// The picture of `vakhum pgd angles --plot`: a 3 x 3 grid of curves over the
// trial's time, rows hip / knee / ankle, columns flexion / adduction /
// rotation (each panel titled with its positive direction), both sides
// overlaid when both were computed: right green, left red (the usual colours
// of gait reports). imaging/line_chart.h draws it.

#include <filesystem>
#include <string>

#include "vakhum/imaging/line_chart.h"
#include "vakhum/kinematics/joint_angles.h"

namespace vakhum {

/// The right colour and the left one.
inline constexpr Rgb right_side_colour = {0, 150, 70};
inline constexpr Rgb left_side_colour = {214, 39, 40};

/// The chart of the angles, titled `title`, x in s from frame 1.
LineChart joint_angle_chart(const JointAngles& angles, const std::string& title);

/// Writes the chart as SVG (.svg) or PNG (.png), chosen by the extension
/// (any case), atomically. std::invalid_argument for another extension.
void write_joint_angle_plot(const std::filesystem::path& path, const JointAngles& angles, const std::string& title);

}  // namespace vakhum
