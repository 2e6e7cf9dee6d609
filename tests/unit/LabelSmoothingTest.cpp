#include <gtest/gtest.h>

#include "core/LabelSmoothing.hpp"

using namespace ves;

TEST(LabelSmoothing, OwnShareFallsOffBinomiallyAtAPlanarBoundary)
{
    const glm::ivec3 dims(6, 4, 3);
    std::vector<std::uint16_t> labels(6 * 4 * 3, 0);
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 3; x < 6; ++x)
                labels[static_cast<std::size_t>(x + 6 * (y + 4 * z))] = 5;
    const std::vector<std::uint8_t> share = ownLabelShare(labels, dims);
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 4; ++y) {
            const auto at = [&](int x) { return share[static_cast<std::size_t>(x + 6 * (y + 4 * z))]; };
            EXPECT_EQ(at(0), 255); // the face clamp repeats the own label
            EXPECT_EQ(at(1), 239); // 15/16 of the 1-4-6-4-1 weights on its own side
            EXPECT_EQ(at(2), 175); // 11/16
            EXPECT_EQ(at(3), 175);
            EXPECT_EQ(at(4), 239);
            EXPECT_EQ(at(5), 255);
        }
}

TEST(LabelSmoothing, SingleVoxelAndUniformVolumes)
{
    EXPECT_EQ(ownLabelShare({7}, {1, 1, 1}), std::vector<std::uint8_t>{255});
    std::vector<std::uint16_t> labels(27, 0);
    labels[13] = 1; // the centre voxel alone
    const std::vector<std::uint8_t> share = ownLabelShare(labels, {3, 3, 3});
    // (6/16)^3 of the weight is its own, raised to the minimum: a lone voxel keeps its surface.
    EXPECT_EQ(share[13], kMinOwnShare);
    EXPECT_GT(kMinOwnShare, 128);
    EXPECT_THROW(ownLabelShare(labels, {3, 3, 2}), std::invalid_argument);
    EXPECT_THROW(ownLabelShare({}, {0, 1, 1}), std::invalid_argument);
}
