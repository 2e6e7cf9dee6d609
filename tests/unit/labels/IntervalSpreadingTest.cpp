#include <gtest/gtest.h>

#include <random>

#include "core/labels/IntervalSpreading.hpp"

using namespace ves;

TEST(IntervalSpreading, KeepsFreeBoxesWhereTheyWantToBe)
{
    const auto starts = spreadInterval({10, 50}, {10, 10}, 2, 0, 100);
    EXPECT_EQ(starts, (std::vector<double>{5, 45}));
}

TEST(IntervalSpreading, PushesOverlappingBoxesApartSymmetrically)
{
    const auto starts = spreadInterval({50, 50}, {10, 10}, 2, 0, 100);
    ASSERT_EQ(starts.size(), 2u);
    EXPECT_DOUBLE_EQ(starts[0], 39);
    EXPECT_DOUBLE_EQ(starts[1], 51);
}

TEST(IntervalSpreading, StaysInsideTheIntervalAndReportsNoRoom)
{
    const auto starts = spreadInterval({0, 1, 2}, {10, 10, 10}, 1, 0, 32);
    ASSERT_EQ(starts.size(), 3u);
    EXPECT_DOUBLE_EQ(starts[0], 0);
    EXPECT_DOUBLE_EQ(starts[2], 22);
    EXPECT_TRUE(spreadInterval({0, 1, 2}, {10, 10, 10}, 2, 0, 33).empty());
    EXPECT_TRUE(spreadInterval({}, {}, 2, 0, 33).empty());
    EXPECT_THROW(spreadInterval({1}, {}, 2, 0, 33), std::invalid_argument);
}

TEST(IntervalSpreading, RandomInputsSatisfyTheConstraints)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> pos(-50, 250), size(0, 30);
    for (int trial = 0; trial < 2000; ++trial) {
        const std::size_t n = 1 + rng() % 12;
        std::vector<double> desired(n), sizes(n);
        for (std::size_t i = 0; i < n; ++i) {
            desired[i] = pos(rng);
            sizes[i] = size(rng);
        }
        const auto starts = spreadInterval(desired, sizes, 3, 0, 200);
        double need = -3;
        for (double s : sizes)
            need += s + 3;
        if (need > 200) {
            EXPECT_TRUE(starts.empty());
            continue;
        }
        ASSERT_EQ(starts.size(), n);
        EXPECT_GE(starts[0], 0.0);
        EXPECT_LE(starts[n - 1] + sizes[n - 1], 200 + 1e-9);
        for (std::size_t i = 1; i < n; ++i)
            EXPECT_GE(starts[i] - starts[i - 1] - sizes[i - 1], 3 - 1e-9);
    }
}
