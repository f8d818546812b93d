#pragma once
// A grid of line-chart panels (small multiples) drawn two ways from one
// layout: SVG text and an RgbImage (text by FreeType, imaging/raster_text.h;
// curves anti-aliased). Each panel has its own y range, rounded out to
// "nice" ticks (steps of 1, 2 or 5 times a power of ten); every panel shares
// the x range of all the curves. The x label goes under the bottom row, the
// y label (turned a quarter) left of the first column. The picture of
// `vakhum pgd angles --plot` (kinematics/joint_angle_plot.h).

#include <cstddef>
#include <string>
#include <vector>

#include "vakhum/imaging/rgb_image.h"

namespace vakhum {

struct ChartCurve {
  Rgb colour = {0, 0, 0};
  std::vector<double> x, y;  ///< same size; non-finite points are left out
};

struct ChartPanel {
  std::string title;  ///< above the panel
  std::vector<ChartCurve> curves;
};

struct ChartLegendEntry {
  std::string label;
  Rgb colour = {0, 0, 0};
};

struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::size_t columns = 1;
  std::vector<ChartPanel> panels;  ///< row-major; rows = ceil(panels / columns)
  std::vector<ChartLegendEntry> legend;  ///< under the title; none when empty
  /// The least y span of a panel: a flatter curve is drawn flat, centred,
  /// rather than its rounding noise blown up to the panel's height.
  double min_y_span = 0.0;
  std::size_t width = 1200, height = 900;  ///< px
};

/// The chart as an SVG document (width x height user units = px).
std::string line_chart_svg(const LineChart& chart);

/// The chart as a picture of width x height pixels on white.
RgbImage line_chart_image(const LineChart& chart);

}  // namespace vakhum
