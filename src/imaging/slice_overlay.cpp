#include "vakhum/imaging/slice_overlay.h"

#include <algorithm>
#include <cmath>

namespace vakhum {

Rgb overlay_colour(std::size_t index) {
  static constexpr std::array<Rgb, 8> palette{{{230, 25, 75},
                                               {60, 180, 75},
                                               {255, 225, 25},
                                               {0, 130, 200},
                                               {245, 130, 48},
                                               {145, 30, 180},
                                               {70, 240, 240},
                                               {240, 50, 230}}};
  return palette[index % palette.size()];
}

std::vector<SliceContour> slice_contours(const SliceImage& image, const TriMesh& mesh, const std::string& name,
                                         const Rgb& colour) {
  std::vector<SliceContour> result;
  for (auto& contour : plane_section(mesh, image.origin, image.u.cross(image.v))) {
    SliceContour c;
    c.mesh = name;
    c.colour = colour;
    for (const auto& p : contour.points) {
      const Eigen::Vector3d d = p - image.origin;
      c.pixels.emplace_back(d.dot(image.u) / image.pixel, d.dot(image.v) / image.pixel);
    }
    c.contour = std::move(contour);
    result.push_back(std::move(c));
  }
  return result;
}

std::vector<std::uint8_t> draw_contours(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& grey,
                                        const std::vector<SliceContour>& contours) {
  std::vector<std::uint8_t> rgb(width * height * 3);
  for (std::size_t i = 0; i < grey.size() && i < width * height; ++i) rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = grey[i];
  const auto plot = [&](double x, double y, const Rgb& colour) {
    const long column = std::lround(x), row = std::lround(y);
    if (column < 0 || row < 0 || column >= static_cast<long>(width) || row >= static_cast<long>(height)) return;
    std::copy(colour.begin(), colour.end(), rgb.begin() + 3 * (static_cast<std::size_t>(row) * width + static_cast<std::size_t>(column)));
  };
  // Each segment stepped at most one pixel at a time (DDA).
  const auto line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Rgb& colour) {
    const double length = (b - a).cwiseAbs().maxCoeff();
    const int steps = static_cast<int>(std::min(std::ceil(length), 1e5));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector2d p = steps == 0 ? a : Eigen::Vector2d(a + (b - a) * (static_cast<double>(s) / steps));
      plot(p.x(), p.y(), colour);
    }
  };
  for (const auto& c : contours) {
    for (std::size_t i = 0; i + 1 < c.pixels.size(); ++i) line(c.pixels[i], c.pixels[i + 1], c.colour);
    if (c.contour.closed && c.pixels.size() > 1) line(c.pixels.back(), c.pixels.front(), c.colour);
  }
  return rgb;
}

}  // namespace vakhum
