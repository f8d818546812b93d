#pragma once
// Window/level: HU -> 8-bit grey for display. The grey level is 0 at
// centre - width/2 and below, 255 at centre + width/2 and above, linear in
// between (DICOM PS3.3 C.11.2.1.2, the "LINEAR" VOI LUT function).

#include <cstdint>
#include <string>
#include <vector>

namespace vakhum {

struct Window {
  double centre = 40.0;  ///< HU
  double width = 400.0;  ///< HU, > 0
};

/// A preset by name, or explicit numbers "CENTRE,WIDTH" (HU). Presets:
///   bone (400, 1800), soft (40, 400), lung (-600, 1500), full (1024, 4096).
/// Throws InputError (io/parse_error.h) for anything else or a width <= 0.
Window parse_window(const std::string& text);

/// The presets' names, for help texts: "bone, soft, lung, full".
std::string window_preset_names();

/// `hu` through `window`, one byte per value.
std::vector<std::uint8_t> apply_window(const std::vector<float>& hu, const Window& window);

}  // namespace vakhum
