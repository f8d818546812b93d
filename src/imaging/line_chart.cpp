// Line charts: one layout (rules, curves, text in pixel coordinates), drawn
// as SVG or into an RgbImage.
#include "vakhum/imaging/line_chart.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "vakhum/imaging/raster_text.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/xml_text.h"

namespace vakhum {
namespace {

// Sizes, px.
constexpr int title_size = 20, legend_size = 14, panel_title_size = 14, tick_size = 12, label_size = 13;
constexpr double curve_width = 2.0;
constexpr long tick_length = 4;
const Rgb ink = {34, 34, 34}, tick_ink = {68, 68, 68}, frame_ink = {136, 136, 136}, grid_ink = {228, 228, 228},
          zero_ink = {176, 176, 176}, white = {255, 255, 255};

enum class Anchor { start, middle, end };

struct TextItem {
  double x = 0, y = 0;  // baseline point (vertical: the text's centre line, reading upward)
  std::string text;
  int size = 12;
  Rgb colour = ink;
  Anchor anchor = Anchor::start;
  bool vertical = false;
};

// A one-pixel rule along a pixel row (y0 == y1) or column (x0 == x1),
// from pixel x0/y0 to pixel x1/y1 inclusive.
struct Rule {
  long x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Rgb colour = frame_ink;
};

struct Path {
  std::vector<Eigen::Vector2d> points;  // pixel coordinates, (0, 0) the top-left corner of the picture
  Rgb colour = ink;
  double width = curve_width;
};

struct ChartLayout {
  std::vector<Rule> rules;  // drawn first
  std::vector<Path> paths;
  std::vector<TextItem> texts;
};

struct Axis {
  double low = 0, high = 1;
  std::vector<double> ticks;
  int decimals = 0;
};

// 1, 2 or 5 times a power of ten, near span / target.
double nice_step(double span, double target) {
  const double raw = span / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * magnitude;
}

int step_decimals(double step) { return step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9)); }

// A value axis at least `min_span` wide, rounded out to whole ticks.
Axis value_axis(double low, double high, double min_span = 0.0) {
  if (high - low < min_span) {
    const double middle = (low + high) / 2;
    low = middle - min_span / 2;
    high = middle + min_span / 2;
  }
  if (!(high > low)) {
    const double pad = std::max(1.0, std::abs(low) * 0.1);
    low -= pad;
    high += pad;
  }
  Axis axis;
  const double step = nice_step(high - low, 4.0);
  axis.low = std::floor(low / step + 1e-9) * step;
  axis.high = std::ceil(high / step - 1e-9) * step;
  for (double k = std::round(axis.low / step); k * step <= axis.high + step * 1e-9; k += 1.0) {
    axis.ticks.push_back(k * step);
  }
  axis.decimals = step_decimals(step);
  return axis;
}

// The x axis: exactly the data's range, ticks inside it.
Axis range_axis(double low, double high) {
  if (!(high > low)) return value_axis(low, high);
  Axis axis;
  axis.low = low;
  axis.high = high;
  const double step = nice_step(high - low, 6.0);
  for (double k = std::ceil(low / step - 1e-9); k * step <= high + step * 1e-9; k += 1.0) axis.ticks.push_back(k * step);
  axis.decimals = step_decimals(step);
  return axis;
}

void extend(double& low, double& high, const std::vector<double>& values) {
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    low = std::min(low, v);
    high = std::max(high, v);
  }
}

ChartLayout lay_out_chart(const LineChart& chart) {
  ChartLayout layout;
  const double width = static_cast<double>(chart.width), height = static_cast<double>(chart.height);
  const std::size_t columns = std::max<std::size_t>(1, chart.columns);
  const std::size_t rows = (chart.panels.size() + columns - 1) / columns;

  layout.texts.push_back({width / 2, 30, chart.title, title_size, ink, Anchor::middle, false});
  double top = 48;
  if (!chart.legend.empty()) {
    // Centred row: a short line of the colour, then the label.
    constexpr double swatch = 26, gap = 8, spacing = 28;
    double total = 0;
    for (const auto& entry : chart.legend) {
      total += swatch + gap + static_cast<double>(text_width(entry.label, {legend_size, ink})) + spacing;
    }
    double x = std::round(width / 2 - (total - spacing) / 2);
    const double baseline = 60;
    for (const auto& entry : chart.legend) {
      layout.paths.push_back({{{x, baseline - 5}, {x + swatch, baseline - 5}}, entry.colour, 3.0});
      x += swatch + gap;
      layout.texts.push_back({x, baseline, entry.label, legend_size, ink, Anchor::start, false});
      x += static_cast<double>(text_width(entry.label, {legend_size, ink})) + spacing;
    }
    top = 72;
  }

  double x_low = std::numeric_limits<double>::infinity(), x_high = -x_low;
  for (const auto& panel : chart.panels) {
    for (const auto& curve : panel.curves) extend(x_low, x_high, curve.x);
  }
  if (!(x_low <= x_high)) x_low = 0, x_high = 1;
  const Axis x_axis = range_axis(x_low, x_high);

  const double left = chart.y_label.empty() ? 8 : 30, right = 16, bottom = 8;
  const double cell_width = (width - left - right) / static_cast<double>(columns);
  const double cell_height = (height - top - bottom) / static_cast<double>(std::max<std::size_t>(1, rows));
  for (std::size_t i = 0; i < chart.panels.size(); ++i) {
    const ChartPanel& panel = chart.panels[i];
    const std::size_t row = i / columns, column = i % columns;
    const double cell_x = left + static_cast<double>(column) * cell_width;
    const double cell_y = top + static_cast<double>(row) * cell_height;
    // The plot area, on whole pixels: [x0, x1] x [y0, y1].
    const long x0 = std::lround(cell_x + 50), x1 = std::lround(cell_x + cell_width - 18);
    const long y0 = std::lround(cell_y + 26), y1 = std::lround(cell_y + cell_height - 48);

    double y_low = std::numeric_limits<double>::infinity(), y_high = -y_low;
    for (const auto& curve : panel.curves) extend(y_low, y_high, curve.y);
    if (!(y_low <= y_high)) y_low = y_high = 0;
    const Axis y_axis = value_axis(y_low, y_high, chart.min_y_span);
    const auto px = [&](double x) {
      return static_cast<double>(x0) + (x - x_axis.low) / (x_axis.high - x_axis.low) * static_cast<double>(x1 - x0);
    };
    const auto py = [&](double y) {
      return static_cast<double>(y1) - (y - y_axis.low) / (y_axis.high - y_axis.low) * static_cast<double>(y1 - y0);
    };

    layout.texts.push_back({(static_cast<double>(x0 + x1)) / 2, static_cast<double>(y0) - 9, panel.title,
                            panel_title_size, ink, Anchor::middle, false});
    for (const double t : y_axis.ticks) {
      const long y = std::lround(py(t));
      const bool zero = std::abs(t) < 1e-9 * (y_axis.high - y_axis.low);
      if (y > y0 && y < y1) layout.rules.push_back({x0, y, x1, y, zero ? zero_ink : grid_ink});
      layout.rules.push_back({x0 - tick_length, y, x0 - 1, y, tick_ink});
      layout.texts.push_back({static_cast<double>(x0 - tick_length - 4), static_cast<double>(y) + 4,
                              format_rounded(t, y_axis.decimals), tick_size, tick_ink, Anchor::end, false});
    }
    for (const double t : x_axis.ticks) {
      const long x = std::lround(px(t));
      if (x > x0 && x < x1) layout.rules.push_back({x, y0, x, y1, grid_ink});
      layout.rules.push_back({x, y1 + 1, x, y1 + tick_length, tick_ink});
      layout.texts.push_back({static_cast<double>(x), static_cast<double>(y1 + tick_length + 13),
                              format_rounded(t, x_axis.decimals), tick_size, tick_ink, Anchor::middle, false});
    }
    // The frame of the plot area.
    layout.rules.push_back({x0, y0, x1, y0, frame_ink});
    layout.rules.push_back({x0, y1, x1, y1, frame_ink});
    layout.rules.push_back({x0, y0, x0, y1, frame_ink});
    layout.rules.push_back({x1, y0, x1, y1, frame_ink});
    if (row + 1 == rows || i + columns >= chart.panels.size()) {
      layout.texts.push_back({(static_cast<double>(x0 + x1)) / 2, static_cast<double>(y1 + tick_length + 33),
                              chart.x_label, label_size, ink, Anchor::middle, false});
    }
    if (column == 0 && !chart.y_label.empty()) {
      layout.texts.push_back({left - 12, (static_cast<double>(y0 + y1)) / 2, chart.y_label, label_size, ink,
                              Anchor::middle, true});
    }
    for (const auto& curve : panel.curves) {
      Path path{{}, curve.colour, curve_width};
      for (std::size_t k = 0; k < std::min(curve.x.size(), curve.y.size()); ++k) {
        if (std::isfinite(curve.x[k]) && std::isfinite(curve.y[k])) path.points.emplace_back(px(curve.x[k]), py(curve.y[k]));
      }
      if (!path.points.empty()) layout.paths.push_back(std::move(path));
    }
  }
  return layout;
}

std::string hex(const Rgb& c) {
  static const char digits[] = "0123456789abcdef";
  std::string s = "#";
  for (const auto v : c) {
    s += digits[v >> 4];
    s += digits[v & 15];
  }
  return s;
}

std::string number(double v) { return format_rounded(v, 2); }

// Draws `text` onto `image` with its start at `left` and baseline at
// `baseline`, turned a quarter counter-clockwise when vertical: drawn on a
// white strip, then copied turned (the chart's margins are white).
void draw_item(RgbImage& image, const TextItem& item) {
  const TextStyle style{item.size, item.colour};
  const long advance = text_width(item.text, style);
  const double width = static_cast<double>(advance);
  const double shift = item.anchor == Anchor::start ? 0.0 : item.anchor == Anchor::middle ? width / 2 : width;
  if (!item.vertical) {
    draw_text(image, std::lround(item.x - shift), std::lround(item.y), item.text, style);
    return;
  }
  const long strip_height = item.size * 3 / 2, strip_baseline = item.size + 1;
  RgbImage strip(static_cast<std::size_t>(advance + 2), static_cast<std::size_t>(strip_height), white);
  draw_text(strip, 1, strip_baseline, item.text, style);
  // Strip pixel (u, v) goes to (x + v - baseline, y + shift - u): the text reads upward, its
  // baseline on column x, centred on row y.
  for (std::size_t v = 0; v < strip.height; ++v) {
    for (std::size_t u = 0; u < strip.width; ++u) {
      const Rgb c = strip.at(u, v);
      if (c == white) continue;
      const long x = std::lround(item.x) + static_cast<long>(v) - strip_baseline;
      const long y = std::lround(item.y + shift) - static_cast<long>(u);
      if (x >= 0 && y >= 0 && x < static_cast<long>(image.width) && y < static_cast<long>(image.height)) {
        image.set(static_cast<std::size_t>(x), static_cast<std::size_t>(y), c);
      }
    }
  }
}

// An anti-aliased polyline: the coverage of each pixel is its distance to
// the nearest segment against the half width (one pixel of ramp), taken
// once per path so that the joints do not darken.
void draw_path(RgbImage& image, const Path& path, std::vector<float>& coverage) {
  const long w = static_cast<long>(image.width), h = static_cast<long>(image.height);
  const double reach = path.width / 2 + 0.5;
  long bx0 = w, by0 = h, bx1 = -1, by1 = -1;
  const auto segment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const long sx0 = std::max(0L, static_cast<long>(std::floor(std::min(a.x(), b.x()) - reach)));
    const long sx1 = std::min(w - 1, static_cast<long>(std::ceil(std::max(a.x(), b.x()) + reach)));
    const long sy0 = std::max(0L, static_cast<long>(std::floor(std::min(a.y(), b.y()) - reach)));
    const long sy1 = std::min(h - 1, static_cast<long>(std::ceil(std::max(a.y(), b.y()) + reach)));
    const Eigen::Vector2d d = b - a;
    const double length2 = d.squaredNorm();
    for (long y = sy0; y <= sy1; ++y) {
      for (long x = sx0; x <= sx1; ++x) {
        const Eigen::Vector2d p(static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5);
        const double t = length2 > 0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
        const double cover = std::clamp(reach - (p - a - t * d).norm(), 0.0, 1.0);
        float& c = coverage[static_cast<std::size_t>(y * w + x)];
        c = std::max(c, static_cast<float>(cover));
      }
    }
    bx0 = std::min(bx0, sx0), by0 = std::min(by0, sy0), bx1 = std::max(bx1, sx1), by1 = std::max(by1, sy1);
  };
  if (path.points.size() == 1) segment(path.points[0], path.points[0]);
  for (std::size_t k = 1; k < path.points.size(); ++k) segment(path.points[k - 1], path.points[k]);
  for (long y = by0; y <= by1; ++y) {
    for (long x = bx0; x <= bx1; ++x) {
      float& c = coverage[static_cast<std::size_t>(y * w + x)];
      if (c <= 0) continue;
      Rgb colour = image.at(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
      for (std::size_t k = 0; k < 3; ++k) colour[k] = static_cast<std::uint8_t>(std::lround(colour[k] + c * (path.colour[k] - colour[k])));
      image.set(static_cast<std::size_t>(x), static_cast<std::size_t>(y), colour);
      c = 0;
    }
  }
}

}  // namespace

std::string line_chart_svg(const LineChart& chart) {
  const ChartLayout layout = lay_out_chart(chart);
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    std::to_string(chart.width) + "\" height=\"" + std::to_string(chart.height) + "\" viewBox=\"0 0 " +
                    std::to_string(chart.width) + " " + std::to_string(chart.height) + "\">\n";
  svg += "<title>" + xml_escaped(chart.title) + "</title>\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  svg += "<g shape-rendering=\"crispEdges\" stroke-width=\"1\" fill=\"none\">\n";
  for (const Rule& r : layout.rules) {
    // A pixel row or column: the line runs through the pixels' centres.
    svg += "<line x1=\"" + number(static_cast<double>(r.x0) + (r.x0 == r.x1 ? 0.5 : 0.0)) + "\" y1=\"" +
           number(static_cast<double>(r.y0) + (r.y0 == r.y1 ? 0.5 : 0.0)) + "\" x2=\"" +
           number(static_cast<double>(r.x1) + (r.x0 == r.x1 ? 0.5 : 1.0)) + "\" y2=\"" +
           number(static_cast<double>(r.y1) + (r.y0 == r.y1 ? 0.5 : 1.0)) + "\" stroke=\"" + hex(r.colour) + "\"/>\n";
  }
  svg += "</g>\n<g fill=\"none\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
  for (const Path& p : layout.paths) {
    svg += "<polyline stroke=\"" + hex(p.colour) + "\" stroke-width=\"" + number(p.width) + "\" points=\"";
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      if (k > 0) svg += ' ';
      svg += number(p.points[k].x()) + "," + number(p.points[k].y());
    }
    svg += "\"/>\n";
  }
  svg += "</g>\n<g font-family=\"DejaVu Sans, Verdana, sans-serif\">\n";
  for (const TextItem& t : layout.texts) {
    const char* anchor = t.anchor == Anchor::start ? "start" : t.anchor == Anchor::middle ? "middle" : "end";
    svg += "<text x=\"" + number(t.x) + "\" y=\"" + number(t.y) + "\" font-size=\"" + std::to_string(t.size) +
           "\" fill=\"" + hex(t.colour) + "\" text-anchor=\"" + anchor + "\"" +
           (t.vertical ? " transform=\"rotate(-90 " + number(t.x) + " " + number(t.y) + ")\"" : "") + ">" +
           xml_escaped(t.text) + "</text>\n";
  }
  svg += "</g>\n</svg>\n";
  return svg;
}

RgbImage line_chart_image(const LineChart& chart) {
  const ChartLayout layout = lay_out_chart(chart);
  RgbImage image(chart.width, chart.height, white);
  for (const Rule& r : layout.rules) fill_rectangle(image, r.x0, r.y0, r.x1 + 1, r.y1 + 1, r.colour);
  std::vector<float> coverage(chart.width * chart.height, 0.0f);
  for (const Path& p : layout.paths) draw_path(image, p, coverage);
  for (const TextItem& t : layout.texts) draw_item(image, t);
  return image;
}

}  // namespace vakhum
