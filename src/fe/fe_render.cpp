// A software rasteriser for FE meshes: the outer faces, projected
// orthographically, filled by scan conversion with a z-buffer (edge
// functions over each face's pixel box, Pineda, "A parallel algorithm for
// polygon rasterization", SIGGRAPH 1988), flat-shaded, with the element
// edges drawn where a pixel lies within a line width of a face's own edges
// (a quad's diagonal is not an edge), at 2 x 2 supersampling.
#include "vakhum/fe/fe_render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "vakhum/fe/fe_boundary_faces.h"
#include "vakhum/imaging/raster_text.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

constexpr int supersampling = 2;
constexpr Rgb background = {255, 255, 255};
constexpr Rgb text_colour = {30, 30, 30};

Rgb scaled(Rgb c, double factor) {
  for (auto& v : c) v = static_cast<std::uint8_t>(std::clamp(std::lround(v * factor), 0L, 255L));
  return c;
}

struct Camera {
  Eigen::Vector3d look;   ///< from the eye into the scene
  Eigen::Vector3d up;     ///< the picture's up
  Eigen::Vector3d right;  ///< the picture's right: look x up
};

Camera camera(FeView view) {
  Eigen::Vector3d look = Eigen::Vector3d::UnitY(), up = Eigen::Vector3d::UnitZ();
  switch (view) {
    case FeView::front: look = {0, 1, 0}; break;
    case FeView::back: look = {0, -1, 0}; break;
    case FeView::right: look = {1, 0, 0}; break;
    case FeView::left: look = {-1, 0, 0}; break;
    case FeView::top: look = {0, 0, -1}, up = {0, -1, 0}; break;
    case FeView::bottom: look = {0, 0, 1}, up = {0, -1, 0}; break;
    case FeView::iso: {
      const double elevation = 30.0 * M_PI / 180.0, round = 40.0 * M_PI / 180.0;
      // The eye is anterior (-y), to the right (-x) and above (+z).
      const Eigen::Vector3d eye(-std::cos(elevation) * std::sin(round), -std::cos(elevation) * std::cos(round),
                                std::sin(elevation));
      look = -eye;
      up = (up - up.dot(look) * look).normalized();
      break;
    }
  }
  return {look, up, look.cross(up)};
}

struct Raster {
  std::size_t width, height;
  std::vector<Rgb> colour;
  std::vector<float> depth;
};

// Fills triangle a-b-c (screen x, y in pixels, z depth) with `fill`, and with
// `edge` within `line` px of the edges whose flag is set (edge k is opposite
// corner k).
void fill_triangle(Raster& raster, const std::array<Eigen::Vector3d, 3>& v, std::array<bool, 3> is_edge, Rgb fill,
                   Rgb edge, double line) {
  const double area = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
  if (std::abs(area) < 1e-12) return;
  std::array<double, 3> edge_length{};
  for (int k = 0; k < 3; ++k) edge_length[k] = (v[(k + 2) % 3] - v[(k + 1) % 3]).head<2>().norm();
  const auto lo = [&](int axis) {
    return std::max(0L, static_cast<long>(std::floor(std::min({v[0][axis], v[1][axis], v[2][axis]}))));
  };
  const auto hi = [&](int axis, std::size_t size) {
    return std::min(static_cast<long>(size) - 1,
                    static_cast<long>(std::ceil(std::max({v[0][axis], v[1][axis], v[2][axis]}))));
  };
  for (long y = lo(1); y <= hi(1, raster.height); ++y) {
    for (long x = lo(0); x <= hi(0, raster.width); ++x) {
      const double px = static_cast<double>(x) + 0.5, py = static_cast<double>(y) + 0.5;
      std::array<double, 3> w{};  // barycentric weights
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p = v[(k + 1) % 3];
        const Eigen::Vector3d& q = v[(k + 2) % 3];
        w[k] = ((q.x() - p.x()) * (py - p.y()) - (px - p.x()) * (q.y() - p.y())) / area;
      }
      if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
      const auto z = static_cast<float>(w[0] * v[0].z() + w[1] * v[1].z() + w[2] * v[2].z());
      const std::size_t i = static_cast<std::size_t>(y) * raster.width + static_cast<std::size_t>(x);
      if (z >= raster.depth[i]) continue;
      raster.depth[i] = z;
      bool on_edge = false;
      for (int k = 0; k < 3; ++k) {
        // The distance to edge k in pixels: w_k times the height over it.
        on_edge = on_edge || (is_edge[k] && w[k] * std::abs(area) / edge_length[k] < line);
      }
      raster.colour[i] = on_edge ? edge : fill;
    }
  }
}

// The colour key beside the picture, right of column `left`.
void draw_key(RgbImage& image, const FeColourKey& key, long left, long top, long bottom) {
  const TextStyle label{15, text_colour};
  draw_text(image, left, top - 18, key.label, label);
  if (key.discrete) {
    long y = top;
    for (const FeSwatch& swatch : key.swatches) {
      char text[96];
      std::snprintf(text, sizeof text, "%lld: %.6g", static_cast<long long>(swatch.material), swatch.youngs_modulus);
      fill_rectangle(image, left, y, left + 22, y + 18, swatch.colour);
      draw_text(image, left + 30, y + 14, text, label);
      y += 26;
    }
    return;
  }
  const long bar_width = 24;
  const long height = bottom - top;
  for (long y = top; y < bottom; ++y) {
    const double t = 1.0 - static_cast<double>(y - top) / static_cast<double>(std::max(1L, height - 1));
    fill_rectangle(image, left, y, left + bar_width, y + 1, fe_colour_map(t));
  }
  for (int tick = 0; tick <= 4; ++tick) {
    const double t = tick / 4.0;
    const long y = bottom - 1 - std::lround(t * static_cast<double>(height - 1));
    fill_rectangle(image, left + bar_width, y, left + bar_width + 6, y + 1, text_colour);
    char text[48];
    std::snprintf(text, sizeof text, "%.4g", key.low + t * (key.high - key.low));
    draw_text(image, left + bar_width + 10, y + 5, text, label);
  }
}

std::string counts_line(const FeMesh& mesh) {
  std::string line = std::to_string(mesh.elements.size()) + " elements, " + std::to_string(mesh.nodes.size()) +
                     " nodes";
  if (!mesh.materials.empty()) line += ", " + std::to_string(mesh.materials.size()) + " materials";
  return line;
}

}  // namespace

std::optional<FeView> fe_view_from_name(std::string_view name) {
  static const std::map<std::string_view, FeView> views = {
      {"front", FeView::front}, {"back", FeView::back}, {"right", FeView::right}, {"side", FeView::right},
      {"left", FeView::left},   {"top", FeView::top},   {"bottom", FeView::bottom}, {"iso", FeView::iso}};
  const auto found = views.find(name);
  return found == views.end() ? std::nullopt : std::optional(found->second);
}

RgbImage render_fe_mesh(const FeMesh& mesh, const FeRenderOptions& options) {
  // 1. The outer faces and their elements' colours.
  const std::vector<FeFace> faces = fe_boundary_faces(mesh);
  if (faces.empty()) throw InputError("the mesh has no solid element to draw");
  const FeColours colouring = fe_element_colours(mesh, options.colouring);
  const std::vector<Rgb>& colours = colouring.elements;
  const std::optional<FeColourKey>& key = colouring.key;

  // 2. The layout: title band on top, key on the right, the picture in between.
  const long width = static_cast<long>(std::max<std::size_t>(options.width, 200));
  const long height = static_cast<long>(std::max<std::size_t>(options.height, 200));
  const long title_band = 70, key_band = key ? 190 : 0, margin = 24;
  const long draw_width = width - key_band - 2 * margin, draw_height = height - title_band - 2 * margin;

  // 3. Projection: fit the outer nodes' extent in the view.
  const Camera cam = camera(options.view);
  Eigen::AlignedBox2d extent;
  for (const FeFace& face : faces) {
    for (std::size_t k = 0; k < face.nodes.size(); ++k) {
      const Eigen::Vector3d& p = mesh.nodes[face.nodes[k]];
      extent.extend(Eigen::Vector2d(p.dot(cam.right), p.dot(cam.up)));
    }
  }
  const Eigen::Vector2d size = extent.sizes().cwiseMax(1e-9);
  const double scale = supersampling * std::min(static_cast<double>(draw_width) / size.x(),
                                                static_cast<double>(draw_height) / size.y());
  Raster raster{static_cast<std::size_t>(draw_width * supersampling),
                static_cast<std::size_t>(draw_height * supersampling), {}, {}};
  raster.colour.assign(raster.width * raster.height, background);
  raster.depth.assign(raster.width * raster.height, std::numeric_limits<float>::infinity());
  const Eigen::Vector2d centre = extent.center();
  const auto to_screen = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(static_cast<double>(raster.width) / 2 + (p.dot(cam.right) - centre.x()) * scale,
                           static_cast<double>(raster.height) / 2 - (p.dot(cam.up) - centre.y()) * scale,
                           p.dot(cam.look));
  };

  // 4. Scan conversion: each face as a fan of triangles; a quad's diagonal
  // is not drawn as an edge. Lines get thinner as faces get smaller.
  for (const FeFace& face : faces) {
    std::array<Eigen::Vector3d, 4> world{}, screen{};
    for (std::size_t k = 0; k < face.nodes.size(); ++k) {
      world[k] = mesh.nodes[face.nodes[k]];
      screen[k] = to_screen(world[k]);
    }
    Eigen::Vector3d normal = (world[2] - world[0]).cross(world[face.nodes.size() - 1] - world[1]);
    if (normal.norm() > 0) normal.normalize();
    const double light = 0.35 + 0.65 * std::abs(normal.dot(cam.look));
    const Rgb fill = scaled(colours[face.element], light);
    const Rgb edge = scaled(colours[face.element], 0.3 * light);
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < face.nodes.size(); ++k) {
      shortest = std::min(shortest, (screen[(k + 1) % face.nodes.size()] - screen[k]).head<2>().norm());
    }
    const double line = std::clamp(shortest / 8.0, 0.4, 1.0 * supersampling);
    if (face.nodes.size() == 3) {
      fill_triangle(raster, {screen[0], screen[1], screen[2]}, {true, true, true}, fill, edge, line);
    } else {
      fill_triangle(raster, {screen[0], screen[1], screen[2]}, {true, false, true}, fill, edge, line);
      fill_triangle(raster, {screen[0], screen[2], screen[3]}, {true, true, false}, fill, edge, line);
    }
  }

  // 5. Down-sampling into the picture, then the title and the key.
  RgbImage image(static_cast<std::size_t>(width), static_cast<std::size_t>(height), background);
  for (long y = 0; y < draw_height; ++y) {
    for (long x = 0; x < draw_width; ++x) {
      std::array<unsigned, 3> sum{};
      for (int sy = 0; sy < supersampling; ++sy) {
        for (int sx = 0; sx < supersampling; ++sx) {
          const Rgb& c = raster.colour[static_cast<std::size_t>(y * supersampling + sy) * raster.width +
                                       static_cast<std::size_t>(x * supersampling + sx)];
          for (int k = 0; k < 3; ++k) sum[k] += c[k];
        }
      }
      Rgb c{};
      for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(sum[k] / (supersampling * supersampling));
      image.set(static_cast<std::size_t>(margin + x), static_cast<std::size_t>(title_band + margin + y), c);
    }
  }
  draw_text(image, margin, 32, options.title.empty() ? mesh.title : options.title, {22, text_colour});
  draw_text(image, margin, 58, options.subtitle.empty() ? counts_line(mesh) : options.subtitle, {16, text_colour});
  if (key) draw_key(image, *key, width - key_band + 10, title_band + margin + 30, height - margin - 30);
  return image;
}

}  // namespace vakhum
