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

#include "vakhum/fe/element_quality.h"
#include "vakhum/fe/fe_boundary_faces.h"
#include "vakhum/imaging/raster_text.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

constexpr int supersampling = 2;
constexpr Rgb background = {255, 255, 255};
constexpr Rgb bone_colour = {226, 214, 190};  // ivory: no materials
constexpr Rgb text_colour = {30, 30, 30};

// matplotlib's viridis at 0, 1/8, ..., 1 (perceptually uniform, readable in grey).
constexpr std::array<std::array<double, 3>, 9> viridis = {{{68, 1, 84},
                                                           {71, 44, 122},
                                                           {59, 81, 139},
                                                           {44, 113, 142},
                                                           {33, 144, 141},
                                                           {39, 173, 129},
                                                           {92, 200, 99},
                                                           {170, 220, 50},
                                                           {253, 231, 37}}};

// Tableau 10, for up to ten materials.
constexpr std::array<Rgb, 10> categorical = {{{31, 119, 180},
                                              {255, 127, 14},
                                              {44, 160, 44},
                                              {214, 39, 40},
                                              {148, 103, 189},
                                              {140, 86, 75},
                                              {227, 119, 194},
                                              {127, 127, 127},
                                              {188, 189, 34},
                                              {23, 190, 207}}};

Rgb colour_map(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
  const auto i = std::min<std::size_t>(7, static_cast<std::size_t>(t));
  const double f = t - static_cast<double>(i);
  Rgb c{};
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<std::uint8_t>(std::lround(viridis[i][k] + f * (viridis[i + 1][k] - viridis[i][k])));
  }
  return c;
}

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

// The colour key of a picture: a title, a range and how values map to colours.
struct ColourKey {
  std::string label;
  double low = 0, high = 1;
  bool discrete = false;               ///< one swatch per material instead of a bar
  std::vector<std::pair<std::string, Rgb>> swatches;
};

// The colour of each element, and the key to draw beside the picture.
std::vector<Rgb> element_colours(const FeMesh& mesh, FeColouring colouring, std::optional<ColourKey>& key) {
  std::vector<Rgb> colours(mesh.elements.size(), bone_colour);
  if (colouring == FeColouring::quality) {
    key = ColourKey{"scaled Jacobian", 0, 1, false, {}};
    for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
      const FeElement& element = mesh.elements[e];
      if (element.type != ElementType::hexa8) continue;  // Verdict's hexahedron measure only
      Hexa8Corners corners;
      for (std::size_t k = 0; k < 8; ++k) corners[k] = mesh.nodes[element.nodes[k]];
      colours[e] = colour_map(hexa8_scaled_jacobian(corners));
    }
    return colours;
  }
  if (mesh.materials.empty()) {
    if (colouring == FeColouring::modulus) {
      throw InputError("the mesh has no materials to colour by E (map them first: vakhum fe map)");
    }
    return colours;
  }
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const FeMaterial& m : mesh.materials) {
    low = std::min(low, m.youngs_modulus);
    high = std::max(high, m.youngs_modulus);
  }
  const double span = high > low ? high - low : 1.0;
  std::map<std::int64_t, Rgb> by_material;
  if (colouring == FeColouring::material && mesh.materials.size() <= categorical.size()) {
    // Few materials: a swatch each, in order of E.
    std::vector<const FeMaterial*> ranked;
    for (const FeMaterial& m : mesh.materials) ranked.push_back(&m);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const FeMaterial* a, const FeMaterial* b) { return a->youngs_modulus < b->youngs_modulus; });
    key = ColourKey{"material: E (MPa)", low, high, true, {}};
    for (std::size_t i = 0; i < ranked.size(); ++i) {
      by_material[ranked[i]->id] = categorical[i];
      char text[96];
      std::snprintf(text, sizeof text, "%lld: %.6g", static_cast<long long>(ranked[i]->id), ranked[i]->youngs_modulus);
      key->swatches.emplace_back(text, categorical[i]);
    }
  } else {
    key = ColourKey{colouring == FeColouring::material ? "material E (MPa)" : "E (MPa)", low, high, false, {}};
    for (const FeMaterial& m : mesh.materials) by_material[m.id] = colour_map((m.youngs_modulus - low) / span);
  }
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto found = by_material.find(mesh.elements[e].material);
    if (found != by_material.end()) colours[e] = found->second;
  }
  return colours;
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
void draw_key(RgbImage& image, const ColourKey& key, long left, long top, long bottom) {
  const TextStyle label{15, text_colour};
  draw_text(image, left, top - 18, key.label, label);
  if (key.discrete) {
    long y = top;
    for (const auto& [text, colour] : key.swatches) {
      fill_rectangle(image, left, y, left + 22, y + 18, colour);
      draw_text(image, left + 30, y + 14, text, label);
      y += 26;
    }
    return;
  }
  const long bar_width = 24;
  const long height = bottom - top;
  for (long y = top; y < bottom; ++y) {
    const double t = 1.0 - static_cast<double>(y - top) / static_cast<double>(std::max(1L, height - 1));
    fill_rectangle(image, left, y, left + bar_width, y + 1, colour_map(t));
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

std::optional<FeColouring> fe_colouring_from_name(std::string_view name) {
  if (name == "material") return FeColouring::material;
  if (name == "E") return FeColouring::modulus;
  if (name == "quality") return FeColouring::quality;
  return std::nullopt;
}

RgbImage render_fe_mesh(const FeMesh& mesh, const FeRenderOptions& options) {
  // 1. The outer faces and their elements' colours.
  const std::vector<FeFace> faces = fe_boundary_faces(mesh);
  if (faces.empty()) throw InputError("the mesh has no solid element to draw");
  std::optional<ColourKey> key;
  const std::vector<Rgb> colours = element_colours(mesh, options.colouring, key);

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
