// VolumeSampler's trilinear cell on unevenly spaced slices, by hand.
#include "vakhum/imaging/volume_sampler.h"

#include <gtest/gtest.h>

namespace vakhum {
namespace {

TEST(VolumeSampler, a_cell_gives_the_8_voxels_and_weights_that_at_index_interpolates) {
  Volume v;
  v.columns = v.rows = v.slices = 3;
  v.slice_offsets = {0, 1, 3};
  for (int i = 0; i < 27; ++i) v.voxels.push_back(static_cast<std::int16_t>(i * i));
  const VolumeSampler sampler(v);
  std::size_t hint = 0;
  TrilinearCell cell;
  // Column 0.25, row 1.5, 2 mm: between slices 1 (1 mm) and 2 (3 mm), half way.
  ASSERT_TRUE(sampler.cell_at_index(0.25, 1.5, 2.0, hint, cell));
  EXPECT_EQ(hint, 1u);
  EXPECT_EQ(cell.voxels[0], voxel_index(v, 0, 1, 1));
  EXPECT_EQ(cell.voxels[7], voxel_index(v, 1, 2, 2));
  EXPECT_DOUBLE_EQ(cell.weights[0], 0.75 * 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(cell.weights[1], 0.25 * 0.5 * 0.5);  // the next column
  double sum = 0, value = 0;
  for (std::size_t c = 0; c < 8; ++c) {
    sum += cell.weights[c];
    value += cell.weights[c] * v.voxels[cell.voxels[c]];
  }
  EXPECT_DOUBLE_EQ(sum, 1.0);
  EXPECT_NEAR(value, sampler.at_index(0.25, 1.5, 2.0, hint), 1e-4);
  // Beyond the last slice centre: outside, as at_index is NaN there.
  EXPECT_FALSE(sampler.cell_at_index(0.25, 1.5, 3.5, hint, cell));
}

}  // namespace
}  // namespace vakhum
