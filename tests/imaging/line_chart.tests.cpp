// Line charts (imaging/line_chart.h): the ticks and where the curves fall.
#include "vakhum/imaging/line_chart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace vakhum {
namespace {

LineChart one_panel() {
  LineChart chart;
  chart.title = "T";
  chart.x_label = "time (s)";
  chart.y_label = "angle (deg)";
  chart.width = 400;
  chart.height = 300;
  ChartPanel panel;
  panel.title = "P";
  // y = 10 x on [0, 1], then one non-finite point that is left out.
  ChartCurve curve{{200, 0, 0}, {}, {}};
  for (int k = 0; k <= 10; ++k) {
    curve.x.push_back(k / 10.0);
    curve.y.push_back(k);
  }
  curve.x.push_back(0.5);
  curve.y.push_back(std::nan(""));
  panel.curves.push_back(curve);
  chart.panels.push_back(panel);
  return chart;
}

std::vector<std::string> texts(const std::string& svg) {
  std::vector<std::string> found;
  const std::regex text("<text[^>]*>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    found.push_back((*it)[1]);
  }
  return found;
}

TEST(LineChart, ticks_are_round_steps_over_the_data) {
  const std::string svg = line_chart_svg(one_panel());
  const std::vector<std::string> t = texts(svg);
  // y over 0..10 in steps of 2 (10 / 4 = 2.5 -> 2); x over 0..1 in steps of 0.2 (1 / 6 -> 0.2).
  for (const char* label : {"0", "2", "4", "6", "8", "10", "0.2", "0.4", "0.6", "0.8", "1", "T", "P", "time (s)",
                            "angle (deg)"}) {
    EXPECT_NE(std::find(t.begin(), t.end(), label), t.end()) << label << " in\n" << svg;
  }
  EXPECT_EQ(std::find(t.begin(), t.end(), "12"), t.end());
  EXPECT_NE(svg.find("rotate(-90"), std::string::npos);  // the y label reads upward
  EXPECT_NE(svg.find("stroke=\"#c80000\""), std::string::npos);
}

TEST(LineChart, the_picture_has_the_curve_on_its_diagonal) {
  const LineChart chart = one_panel();
  const RgbImage image = line_chart_image(chart);
  ASSERT_EQ(image.width, 400u);
  ASSERT_EQ(image.height, 300u);
  // The polyline's points in the SVG give the plot area's corners: (0, 0) and (1, 10).
  const std::string svg = line_chart_svg(chart);
  const std::smatch m = [&] {
    std::smatch match;
    std::regex_search(svg, match, std::regex("points=\"([0-9.]+),([0-9.]+) .* ([0-9.]+),([0-9.]+)\""));
    return match;
  }();
  ASSERT_EQ(m.size(), 5u) << svg;
  const double x0 = std::stod(m[1]), y0 = std::stod(m[2]), x1 = std::stod(m[3]), y1 = std::stod(m[4]);
  EXPECT_LT(x0, x1);
  EXPECT_GT(y0, y1);  // up is smaller rows
  int red = 0;
  for (double f = 0.1; f < 0.95; f += 0.1) {
    const auto p = image.at(static_cast<std::size_t>(x0 + f * (x1 - x0)), static_cast<std::size_t>(y0 + f * (y1 - y0)));
    if (p[0] > 150 && p[1] < 90 && p[2] < 90) ++red;
  }
  EXPECT_GE(red, 8);
  // Off the diagonal: white or grid, never the curve.
  const auto off = image.at(static_cast<std::size_t>(x0 + 0.8 * (x1 - x0)), static_cast<std::size_t>(y0 + 0.2 * (y1 - y0)));
  EXPECT_FALSE(off[0] > 150 && off[1] < 90);
  // Text was drawn: dark pixels in the title row.
  bool dark = false;
  for (std::size_t x = 150; x < 250; ++x) {
    for (std::size_t y = 10; y < 35; ++y) dark = dark || image.at(x, y)[0] < 100;
  }
  EXPECT_TRUE(dark);
}

}  // namespace
}  // namespace vakhum
