#include "vakhum/imaging/window_level.h"
#include "vakhum/io/parse_error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "vakhum/io/text_scanner.h"

namespace vakhum {
namespace {

struct Preset {
  const char* name;
  Window window;
};
constexpr std::array<Preset, 4> presets{{{"bone", {400, 1800}}, {"soft", {40, 400}}, {"lung", {-600, 1500}},
                                         {"full", {1024, 4096}}}};

}  // namespace

std::string window_preset_names() {
  std::string names;
  for (const auto& preset : presets) names += (names.empty() ? "" : ", ") + std::string(preset.name);
  return names;
}

Window parse_window(const std::string& text) {
  for (const auto& preset : presets) {
    if (text == preset.name) return preset.window;
  }
  const std::size_t comma = text.find(',');
  Window window;
  if (comma == std::string::npos || !parse_number(trim(std::string_view(text).substr(0, comma)), window.centre) ||
      !parse_number(trim(std::string_view(text).substr(comma + 1)), window.width)) {
    throw InputError("window '" + text + "': expected " + window_preset_names() + " or CENTRE,WIDTH in HU");
  }
  if (!(window.width > 0)) throw InputError("window '" + text + "': the width must be positive");
  return window;
}

std::vector<std::uint8_t> apply_window(const std::vector<float>& hu, const Window& window) {
  std::vector<std::uint8_t> grey(hu.size());
  const double low = window.centre - 0.5 * window.width;
  const double scale = 255.0 / window.width;
  std::transform(hu.begin(), hu.end(), grey.begin(), [&](float value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp((value - low) * scale, 0.0, 255.0)));
  });
  return grey;
}

}  // namespace vakhum
