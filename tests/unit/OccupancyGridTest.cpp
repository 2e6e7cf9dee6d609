#include <gtest/gtest.h>

#include "core/OccupancyGrid.hpp"

using namespace ves;

namespace {
// TF table: `rows` rows of `width` RGBA texels; row r opaque over texels [from, to).
std::vector<float> table(int rows, int width, const std::vector<std::pair<int, int>>& opaqueRanges)
{
    std::vector<float> t(static_cast<std::size_t>(rows) * width * 4, 0.0f);
    for (int r = 0; r < rows; ++r)
        for (int x = opaqueRanges[static_cast<std::size_t>(r)].first;
             x < opaqueRanges[static_cast<std::size_t>(r)].second; ++x)
            t[(static_cast<std::size_t>(r) * width + x) * 4 + 3] = 0.5f;
    return t;
}
} // namespace

TEST(OccupancyGrid, BlocksFollowSegmentsAndIntensityRangesWithABorder)
{
    const glm::ivec3 dims(16, 8, 8); // two blocks along x
    std::vector<std::uint16_t> intensity(16 * 8 * 8, 1000), segments(intensity.size(), 0);
    for (int z = 0; z < 8; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 8; x < 16; ++x) {
                segments[x + 16 * (y + 8 * z)] = 1;
                intensity[x + 16 * (y + 8 * z)] = 60000;
            }
    OccupancyGrid grid;
    grid.build(intensity, &segments, dims);
    ASSERT_EQ(grid.blockDims(), glm::ivec3(2, 1, 1));
    // Segment 0 invisible, segment 1 visible at high intensities only.
    auto visible = grid.visibleBlocks(table(2, 64, {{0, 0}, {50, 64}}), 2, 64);
    // Block 0 sees segment 1 in its one-voxel border (x = 8), so it is kept.
    EXPECT_EQ(visible, (std::vector<std::uint8_t>{255, 255}));
    // Segment 1 visible only at intensities no block reaches: both blocks empty. (The range is
    // per block, not per segment, so it is conservative: here every voxel is bright.)
    std::vector<std::uint16_t> bright(intensity.size(), 60000);
    OccupancyGrid brightGrid;
    brightGrid.build(bright, &segments, dims);
    visible = brightGrid.visibleBlocks(table(2, 64, {{0, 0}, {0, 5}}), 2, 64);
    EXPECT_EQ(visible, (std::vector<std::uint8_t>{0, 0}));
    EXPECT_EQ(OccupancyGrid::emptyFraction(visible), 1.0);
    // Segment 1 hidden (all-zero row), segment 0 invisible: everything empty.
    EXPECT_EQ(grid.visibleBlocks(table(2, 64, {{0, 0}, {0, 0}}), 2, 64), (std::vector<std::uint8_t>{0, 0}));
    // Only segment 0 visible: block 1 holds segment 0 only in its border (x = 7), so it stays.
    visible = grid.visibleBlocks(table(2, 64, {{0, 64}, {0, 0}}), 2, 64);
    EXPECT_EQ(visible, (std::vector<std::uint8_t>{255, 255}));
}

TEST(OccupancyGrid, UnsegmentedVolumeUsesRowZero)
{
    std::vector<std::uint16_t> intensity(8 * 8 * 8, 0);
    OccupancyGrid grid;
    grid.build(intensity, nullptr, {8, 8, 8});
    EXPECT_EQ(grid.visibleBlocks(table(1, 16, {{8, 16}}), 1, 16), (std::vector<std::uint8_t>{0}));
    EXPECT_EQ(grid.visibleBlocks(table(1, 16, {{0, 1}}), 1, 16), (std::vector<std::uint8_t>{255}));
}
