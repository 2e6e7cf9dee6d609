#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "core/model/Volume.hpp"

using namespace ves;

namespace {
VolumeGrid grid(glm::ivec3 dims, glm::dvec3 spacing = glm::dvec3(1.0))
{
    VolumeGrid g;
    g.dims = dims;
    g.voxelToWorld = glm::dmat4(1.0);
    for (int a = 0; a < 3; ++a)
        g.voxelToWorld[a][a] = spacing[a];
    return g;
}
} // namespace

TEST(Volume, LabelMapSparseAndNegativeValuesBecomeDenseIndices)
{
    const VolumeGrid g = grid({4, 1, 1});
    const LabelMap map = makeLabelMap(g, ScalarType::Int32, {0, 70000, -5, 70000}, "test");
    ASSERT_EQ(map.segmentCount(), 3u);
    EXPECT_EQ(map.labelValues[1], -5);
    EXPECT_EQ(map.labelValues[2], 70000);
    EXPECT_EQ(map.segmentIndex, (std::vector<std::uint16_t>{0, 2, 1, 2}));
    EXPECT_EQ(map.voxelCounts, (std::vector<std::size_t>{1, 1, 2}));
    EXPECT_EQ(map.segmentOfValue(70000), 2);
    EXPECT_EQ(map.segmentOfValue(3), -1);
}

TEST(Volume, LabelMapWithTheWrongVoxelCountIsRejected)
{
    EXPECT_THROW(makeLabelMap(grid({2, 2, 2}), ScalarType::UInt8, {0, 1}, "x"), LoadError);
}

TEST(Volume, LabelMapWithTooManyDistinctLabelsIsRejectedWithHint)
{
    std::vector<std::int64_t> values(70000);
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = static_cast<std::int64_t>(i);
    try {
        makeLabelMap(grid({70000, 1, 1}), ScalarType::Int32, values, "big.nii");
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("big.nii"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("65535"), std::string::npos);
    }
}

TEST(Volume, PermutedAndFlippedGridIsSamePhysicalGrid)
{
    VolumeGrid a = grid({3, 4, 5}, {1.0, 2.0, 3.0});
    // b walks z first, flipped x: b(i,j,k) covers a(x = 2 - k, y = j, z = i).
    VolumeGrid b;
    b.dims = {5, 4, 3};
    b.voxelToWorld =
        glm::dmat4(glm::dvec4(0, 0, 3, 0), glm::dvec4(0, 2, 0, 0), glm::dvec4(-1, 0, 0, 0), glm::dvec4(2, 0, 0, 1));
    EXPECT_FALSE(a.sameGridAs(b));
    EXPECT_TRUE(b.samePhysicalGridAs(a));
    std::vector<std::int64_t> raw(b.voxelCount());
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i)
                raw[static_cast<std::size_t>(i + 5 * (j + 4 * k))] = 1 + (2 - k) + 10 * j + 100 * i; // encodes a(x,y,z)
    const LabelMap lb = makeLabelMap(b, ScalarType::Int32, raw, "b");
    const LabelMap aligned = alignLabelMapToGrid(lb, a, "b");
    for (int z = 0; z < 5; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 3; ++x)
                EXPECT_EQ(aligned.labelValues[aligned.at(x, y, z)], 1 + x + 10 * y + 100 * z);
}

TEST(Volume, DifferentGridIsRejectedNamingBoth)
{
    const VolumeGrid a = grid({3, 4, 5});
    const VolumeGrid b = grid({3, 4, 6});
    const LabelMap lb = makeLabelMap(b, ScalarType::UInt8, std::vector<std::int64_t>(b.voxelCount(), 1), "seg.nii");
    try {
        alignLabelMapToGrid(lb, a, "seg.nii");
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("seg.nii"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("different grid"), std::string::npos);
    }
}
