#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/raycast/Composition.hpp"
#include "core/raycast/OccupancyGrid.hpp"
#include "core/raycast/TfTable.hpp"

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
    constexpr int b = OccupancyGrid::kBlockVoxels;
    const glm::ivec3 dims(2 * b, b, b); // two blocks along x
    std::vector<std::uint16_t> intensity(static_cast<std::size_t>(2 * b * b * b), 1000), segments(intensity.size(), 0);
    for (int z = 0; z < b; ++z)
        for (int y = 0; y < b; ++y)
            for (int x = b; x < 2 * b; ++x) {
                segments[x + 2 * b * (y + b * z)] = 1;
                intensity[x + 2 * b * (y + b * z)] = 60000;
            }
    OccupancyGrid grid;
    grid.build(intensity, &segments, dims);
    ASSERT_EQ(grid.blockDims(), glm::ivec3(2, 1, 1));
    // Segment 0 invisible, segment 1 visible at high intensities only.
    auto visible = grid.visibleBlocks(table(2, 64, {{0, 0}, {50, 64}}), 2, 64);
    // Block 0 sees segment 1 in its one-voxel border (x = b), so it is kept.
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
    // Only segment 0 visible: block 1 holds segment 0 only in its border (x = b - 1), so it stays.
    visible = grid.visibleBlocks(table(2, 64, {{0, 64}, {0, 0}}), 2, 64);
    EXPECT_EQ(visible, (std::vector<std::uint8_t>{255, 255}));
}

TEST(OccupancyGrid, UnsegmentedVolumeUsesRowZero)
{
    constexpr int b = OccupancyGrid::kBlockVoxels;
    std::vector<std::uint16_t> intensity(static_cast<std::size_t>(b * b * b), 0);
    OccupancyGrid grid;
    grid.build(intensity, nullptr, {b, b, b});
    EXPECT_EQ(grid.visibleBlocks(table(1, 16, {{8, 16}}), 1, 16), (std::vector<std::uint8_t>{0}));
    EXPECT_EQ(grid.visibleBlocks(table(1, 16, {{0, 1}}), 1, 16), (std::vector<std::uint8_t>{255}));
}

namespace {
// The reach by its definition: the least chessboard distance to a visible block, capped.
std::vector<std::uint8_t> bruteForceReach(const std::vector<std::uint8_t>& visible, const glm::ivec3& n)
{
    std::vector<std::uint8_t> reach(visible.size());
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                int best = OccupancyGrid::kMaxReach;
                for (int qz = 0; qz < n.z; ++qz)
                    for (int qy = 0; qy < n.y; ++qy)
                        for (int qx = 0; qx < n.x; ++qx)
                            if (visible[static_cast<std::size_t>(qx + n.x * (qy + n.y * qz))])
                                best = std::min(best, std::max({std::abs(x - qx), std::abs(y - qy), std::abs(z - qz)}));
                reach[static_cast<std::size_t>(x + n.x * (y + n.y * z))] = static_cast<std::uint8_t>(best);
            }
    return reach;
}
} // namespace

TEST(OccupancyGrid, EmptyReachIsTheChessboardDistanceToTheNearestVisibleBlock)
{
    std::uint32_t seed = 777;
    const auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
    // Random grids from nearly empty to nearly full, odd sizes, one of them flat.
    for (const glm::ivec3 n : {glm::ivec3(9, 7, 5), glm::ivec3(13, 1, 11), glm::ivec3(6, 10, 8)})
        for (const std::uint32_t permille : {2u, 30u, 300u, 900u}) {
            std::vector<std::uint8_t> visible(static_cast<std::size_t>(n.x) * n.y * n.z);
            for (std::uint8_t& v : visible)
                v = (next() >> 8) % 1000 < permille ? 255 : 0;
            const std::vector<std::uint8_t> reach = OccupancyGrid::emptyReach(visible, n);
            EXPECT_EQ(reach, bruteForceReach(visible, n)) << n.x << "x" << n.y << "x" << n.z << ", " << permille;
            for (std::size_t i = 0; i < visible.size(); ++i)
                EXPECT_EQ(reach[i] == 0, visible[i] != 0);
        }
    // Nothing visible: the cap everywhere, so that a ray leaves the volume at once.
    const glm::ivec3 n(4, 3, 2);
    EXPECT_EQ(OccupancyGrid::emptyReach(std::vector<std::uint8_t>(24, 0), n), std::vector<std::uint8_t>(24, 255));
    // A distance past the cap is the cap: a ray leaps 255 blocks and looks again.
    std::vector<std::uint8_t> row(300, 0);
    row[0] = 255;
    const std::vector<std::uint8_t> reach = OccupancyGrid::emptyReach(row, {300, 1, 1});
    EXPECT_EQ(reach[0], 0);
    EXPECT_EQ(reach[1], 1);
    EXPECT_EQ(reach[254], 254);
    EXPECT_EQ(reach[255], 255);
    EXPECT_EQ(reach[299], 255);
}

namespace {

// The shader's sampling on the CPU: trilinear intensity (clamp to edge) in texture space.
double sampleIntensity(const std::vector<std::uint16_t>& v, const glm::ivec3& dims, const glm::dvec3& p)
{
    const glm::dvec3 c = p * glm::dvec3(dims) - 0.5;
    const glm::ivec3 base(glm::floor(c));
    const glm::dvec3 f = c - glm::dvec3(base);
    double sum = 0.0;
    for (int j = 0; j < 8; ++j) {
        const glm::ivec3 o(j & 1, (j >> 1) & 1, (j >> 2) & 1);
        const glm::ivec3 at = glm::clamp(base + o, glm::ivec3(0), dims - 1);
        const glm::dvec3 w = glm::mix(1.0 - f, f, glm::dvec3(o));
        sum += w.x * w.y * w.z * v[static_cast<std::size_t>(at.x + dims.x * (at.y + dims.y * at.z))] / 65535.0;
    }
    return sum;
}

} // namespace

TEST(OccupancyGrid, ImportanceBoundsHoldForEverySampleOfAVisibleSegment)
{
    // A rough random volume with anisotropic, sheared voxels and three segments, segment 2 hidden.
    const glm::ivec3 dims(21, 17, 13);
    std::vector<std::uint16_t> intensity(static_cast<std::size_t>(dims.x) * dims.y * dims.z),
        segments(intensity.size());
    std::uint32_t seed = 12345;
    const auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                const std::size_t i = static_cast<std::size_t>(x + dims.x * (y + dims.y * z));
                segments[i] = static_cast<std::uint16_t>(x < 7 ? 0 : (y < 9 ? 1 : 2));
                intensity[i] = static_cast<std::uint16_t>(segments[i] == 2 ? 60000 + next() % 5000 : next() % 20000);
            }
    OccupancyGrid grid;
    grid.build(intensity, &segments, dims);
    const int rows = 3, width = 64;
    const std::vector<float> tf = table(rows, width, {{0, 64}, {0, 64}, {0, 0}});
    glm::dmat4 textureToWorld(1.0);
    textureToWorld[0] = glm::dvec4(dims.x * 0.7, 0.0, 0.0, 0.0);
    textureToWorld[1] = glm::dvec4(dims.y * 0.2, dims.y * 1.3, 0.0, 0.0); // sheared
    textureToWorld[2] = glm::dvec4(0.0, 0.0, dims.z * 3.0, 0.0);
    const double fullScaleHuPerMm = 400.0;
    ImportanceMeasureBound measure;
    measure.intensityWeight = 0.7;
    measure.gradientWeight = 0.4;
    measure.silhouetteWeight = 0.3;
    measure.segmentWeight = 1.5;
    measure.silhouetteP = 0.5;
    // The thesis's s1 = 0.4, s2 = 3: a silhouette weighs at most 0.135 (at V.N = 0, where the samples below are taken).
    RenderSettings silhouetteSettings;
    silhouetteSettings.silhouetteS1 = 0.4;
    silhouetteSettings.silhouetteS2 = 3.0;
    measure.silhouetteViewFactor = silhouetteViewFactor(silhouetteSettings);
    measure.segmentImportance = {0.2, 3.0, 50.0};
    // Large enough that |g| stays below its clamp at 1 on most samples, so the bound is tested.
    const double gradientScale = fullScaleHuPerMm / 4095.0 * 40.0;
    measure.gradientPerDifference = gradientPerDifference(textureToWorld, dims, fullScaleHuPerMm * 40.0);
    const std::vector<float> bounds = grid.importanceBounds(tf, rows, width, measure);
    const glm::dmat3 gradientToWorld = glm::transpose(glm::inverse(glm::dmat3(textureToWorld)));
    int tight = 0;
    for (int n = 0; n < 20000; ++n) {
        const glm::dvec3 p(next() / 4294967296.0, next() / 4294967296.0, next() / 4294967296.0);
        const glm::ivec3 voxel = glm::clamp(glm::ivec3(glm::floor(p * glm::dvec3(dims))), glm::ivec3(0), dims - 1);
        const int segment = segments[static_cast<std::size_t>(voxel.x + dims.x * (voxel.y + dims.y * voxel.z))];
        if (segment == 2)
            continue; // hidden: never composited
        glm::dvec3 gTexture;
        for (int a = 0; a < 3; ++a) {
            glm::dvec3 h(0.0);
            h[a] = 1.0 / dims[a];
            gTexture[a] =
                (sampleIntensity(intensity, dims, p + h) - sampleIntensity(intensity, dims, p - h)) / (2 * h[a]);
        }
        const double g = std::min(glm::length(gradientToWorld * gTexture) / gradientScale, 1.0);
        const double sil = silhouetteness(g, 0.0, 0.4, 3.0, measure.silhouetteP); // the worst view, V.N = 0
        const double value = measure.intensityWeight * sampleIntensity(intensity, dims, p) +
                             measure.gradientWeight * g + measure.silhouetteWeight * sil +
                             measure.segmentWeight * measure.segmentImportance[static_cast<std::size_t>(segment)];
        const glm::ivec3 block = voxel / OccupancyGrid::kBlockVoxels;
        const float bound =
            bounds[static_cast<std::size_t>(block.x + grid.blockDims().x * (block.y + grid.blockDims().y * block.z))];
        ASSERT_LE(value, bound * (1.0 + 1e-9)) << "sample at " << p.x << ", " << p.y << ", " << p.z;
        tight += value > 0.5 * bound;
    }
    EXPECT_GT(tight, 1000) << "the bounds are so loose they test nothing";
    // Blocks that hold only the hidden segment (x >= 8 voxels from segment 0/1 borders) bound 0;
    // the hidden segment's high importance never leaks into its neighbours' bounds.
    for (float b : bounds)
        EXPECT_LT(b, 0.7 + 0.4 + 0.3 + 1.5 * 3.0 + 1e-3);
}
