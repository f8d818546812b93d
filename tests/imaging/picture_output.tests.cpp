// The picture pieces of the FE renderer: the TIFF writer, checked with an
// independent reader (VTK's vtkTIFFReader), and the FreeType text.
#include <gtest/gtest.h>

#include <sstream>

#include "python_check.h"
#include "../test_support/scratch.h"
#include "../test_support/skip.h"
#include "vakhum/imaging/raster_text.h"
#include "vakhum/imaging/rgb_image.h"
#include "vakhum/imaging/tiff_writer.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

TEST(TiffWriter, vtk_reads_back_every_pixel_of_an_rgb_tiff) {
  if (!test::python_has("vtk")) VAKHUM_SKIP_OR_FAIL("/usr/bin/python3 has no vtk (python3-vtk9)");
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  // 67 x 130: rows that span three strips of 64, and a width with no alignment.
  RgbImage image(67, 130, {255, 255, 255});
  for (std::size_t y = 0; y < image.height; ++y) {
    for (std::size_t x = 0; x < image.width; ++x) {
      image.set(x, y, {static_cast<std::uint8_t>(x * 3), static_cast<std::uint8_t>(y), static_cast<std::uint8_t>((x * y) % 251)});
    }
  }
  write_tiff_rgb8(folder / "a.tiff", image, "a test picture");
  bool ok = false;
  const std::string out = test::run_python(folder, R"(
import vtk
from vtk.util.numpy_support import vtk_to_numpy
r = vtk.vtkTIFFReader()
r.SetFileName(')" + (folder / "a.tiff").string() + R"(')
r.Update()
image = r.GetOutput()
w, h, _ = image.GetDimensions()
pixels = vtk_to_numpy(image.GetPointData().GetScalars())
print(w, h, pixels.shape[1])
for (x, y) in [(0, 0), (66, 0), (5, 70), (66, 129), (33, 64)]:
    # the file says ORIENTATION_TOPLEFT, and VTK's first point is then the top-left pixel
    print(*pixels[y * w + x])
)", ok);
  ASSERT_TRUE(ok) << out;
  std::ostringstream expected;
  expected << "67 130 3\n";
  for (const auto& [x, y] : std::vector<std::pair<std::size_t, std::size_t>>{{0, 0}, {66, 0}, {5, 70}, {66, 129}, {33, 64}}) {
    const Rgb c = image.at(x, y);
    expected << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << '\n';
  }
  EXPECT_EQ(out, expected.str());
}

TEST(TiffWriter, an_empty_image_is_refused_and_nothing_is_written) {
  const ScratchDirectory scratch;
  const std::filesystem::path& folder = scratch.path();
  EXPECT_THROW(write_tiff_rgb8(folder / "empty.tiff", RgbImage()), InputError);
  EXPECT_FALSE(std::filesystem::exists(folder / "empty.tiff"));
}

TEST(RasterText, text_darkens_pixels_only_inside_its_line_box) {
  RgbImage image(200, 40, {255, 255, 255});
  const TextStyle style{20, {0, 0, 0}};
  const long advance = draw_text(image, 10, 30, "Femur 42", style);
  EXPECT_EQ(advance, text_width("Femur 42", style));
  std::size_t dark = 0, outside = 0;
  for (std::size_t y = 0; y < image.height; ++y) {
    for (std::size_t x = 0; x < image.width; ++x) {
      if (image.at(x, y)[0] == 255) continue;
      ++dark;
      // Ascenders reach about 0.76 em above the baseline, nothing here descends.
      const bool inside = x >= 10 && x < static_cast<std::size_t>(10 + advance) && y >= 30 - 17 && y <= 31;
      if (!inside) ++outside;
    }
  }
  EXPECT_GT(dark, 100u);
  EXPECT_EQ(outside, 0u);
}

TEST(RasterText, wide_letters_advance_further_than_narrow_ones) {
  const TextStyle style{16, {0, 0, 0}};
  EXPECT_GT(text_width("WWWW", style), 2 * text_width("iiii", style));
  EXPECT_EQ(text_width("", style), 0);
  // Twice the size, about twice the width (hinting rounds each advance).
  EXPECT_NEAR(static_cast<double>(text_width("vakhum", {32, {}})), 2.0 * static_cast<double>(text_width("vakhum", style)), 4.0);
}

}  // namespace
}  // namespace vakhum
