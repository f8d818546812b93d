#include "vakhum/kinematics/joint_angle_plot.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

#include "vakhum/imaging/png_writer.h"
#include "vakhum/io/ascii_case.h"
#include "vakhum/io/atomic_output.h"

namespace vakhum {
namespace {

// Panel titles, [joint][angle], with the positive direction first.
constexpr std::array<std::array<const char*, 3>, 3> panel_titles = {{
    {"Hip flexion (+) / extension", "Hip adduction (+) / abduction", "Hip internal (+) / external rotation"},
    {"Knee flexion (+) / extension", "Knee varus (+) / valgus", "Knee internal (+) / external rotation"},
    {"Ankle dorsiflexion (+) / plantarflexion", "Ankle inversion (+) / eversion",
     "Ankle internal (+) / external rotation"},
}};

// The least y span of a panel, degrees: a constant angle (the example
// trial's knee and ankle turn about their flexion axes only) shows flat.
constexpr double min_angle_span = 5.0;

}  // namespace

LineChart joint_angle_chart(const JointAngles& angles, const std::string& title) {
  LineChart chart;
  chart.title = title;
  chart.x_label = "time (s)";
  chart.y_label = "angle (deg)";
  chart.columns = 3;
  chart.min_y_span = min_angle_span;
  std::vector<double> time(angles.frames);
  for (std::size_t n = 0; n < angles.frames; ++n) time[n] = static_cast<double>(n) * angles.interval;
  for (std::size_t joint = 0; joint < 3; ++joint) {
    for (std::size_t angle = 0; angle < 3; ++angle) {
      ChartPanel panel;
      panel.title = panel_titles[joint][angle];
      for (const JointAngleSeries& series : angles.series) {
        if (static_cast<std::size_t>(series.joint) != joint) continue;
        const std::vector<double>& values =
            angle == 0 ? series.flexion : angle == 1 ? series.adduction : series.rotation;
        panel.curves.push_back({series.side == Side::right ? right_side_colour : left_side_colour, time, values});
      }
      chart.panels.push_back(std::move(panel));
    }
  }
  for (const Side side : {Side::right, Side::left}) {
    if (std::any_of(angles.series.begin(), angles.series.end(), [&](const auto& s) { return s.side == side; })) {
      chart.legend.push_back({std::string(side_name(side)), side == Side::right ? right_side_colour : left_side_colour});
    }
  }
  return chart;
}

void write_joint_angle_plot(const std::filesystem::path& path, const JointAngles& angles, const std::string& title) {
  const std::string extension = lower_extension(path);
  const LineChart chart = joint_angle_chart(angles, title);
  if (extension == ".svg") {
    write_file_atomically(path, line_chart_svg(chart));
  } else if (extension == ".png") {
    const RgbImage image = line_chart_image(chart);
    write_png_rgb8(path, image.width, image.height, image.pixels);
  } else {
    throw std::invalid_argument(path.string() + ": the plot is written as .svg or .png");
  }
}

}  // namespace vakhum
