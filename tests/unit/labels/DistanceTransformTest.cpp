#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "core/labels/DistanceTransform.hpp"

using namespace ves;

namespace {
// Brute force: squared distance to the nearest pixel with another label or outside the image.
std::vector<std::uint32_t> bruteForce(const std::vector<std::uint32_t>& labels, int w, int h)
{
    std::vector<std::uint32_t> out(labels.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int toBorder = std::min({x + 1, w - x, y + 1, h - y});
            std::uint32_t best = static_cast<std::uint32_t>(toBorder * toBorder);
            for (int v = 0; v < h; ++v)
                for (int u = 0; u < w; ++u)
                    if (labels[v * w + u] != labels[y * w + x])
                        best = std::min(best, static_cast<std::uint32_t>((u - x) * (u - x) + (v - y) * (v - y)));
            out[y * w + x] = best;
        }
    return out;
}

std::vector<std::uint32_t> randomLabels(std::mt19937& rng, int w, int h, int labelCount, bool blobby)
{
    std::vector<std::uint32_t> labels(static_cast<std::size_t>(w) * h, 0);
    std::uniform_int_distribution<int> label(0, labelCount - 1);
    if (!blobby) {
        for (auto& l : labels)
            l = static_cast<std::uint32_t>(label(rng));
        return labels;
    }
    // Random rectangles painted over each other: larger same-label areas, border contact.
    std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1);
    for (int k = 0; k < 6; ++k) {
        int x0 = px(rng), x1 = px(rng), y0 = py(rng), y1 = py(rng);
        if (x0 > x1)
            std::swap(x0, x1);
        if (y0 > y1)
            std::swap(y0, y1);
        const auto l = static_cast<std::uint32_t>(label(rng));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                labels[y * w + x] = l;
    }
    return labels;
}
} // namespace

TEST(DistanceTransform, OneDimensionalMatchesBruteForce)
{
    std::mt19937 rng(7);
    std::vector<int> scratch;
    for (int trial = 0; trial < 500; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 40);
        std::vector<std::int64_t> f(static_cast<std::size_t>(n)), out(static_cast<std::size_t>(n));
        for (auto& v : f)
            v = rng() % 3 == 0 ? 0 : static_cast<std::int64_t>(rng() % 400);
        distanceTransform1d(f.data(), n, out.data(), scratch);
        for (int i = 0; i < n; ++i) {
            std::int64_t best = std::numeric_limits<std::int64_t>::max();
            for (int j = 0; j < n; ++j)
                best = std::min(best, static_cast<std::int64_t>(i - j) * (i - j) + f[static_cast<std::size_t>(j)]);
            ASSERT_EQ(out[static_cast<std::size_t>(i)], best) << "trial " << trial << " i " << i;
        }
    }
}

TEST(DistanceTransform, LabelTransformMatchesBruteForceOnRandomImages)
{
    for (std::uint32_t seed = 0; seed < 600; ++seed) {
        std::mt19937 rng(seed);
        const int w = 1 + static_cast<int>(rng() % 17), h = 1 + static_cast<int>(rng() % 17);
        const int labels = 1 + static_cast<int>(rng() % 4);
        const auto image = randomLabels(rng, w, h, labels, seed % 3 != 0);
        ASSERT_EQ(squaredDistanceToOtherLabel(image, w, h), bruteForce(image, w, h)) << "seed " << seed;
    }
}

TEST(DistanceTransform, BinaryTransformMatchesBruteForce)
{
    for (std::uint32_t seed = 0; seed < 300; ++seed) {
        std::mt19937 rng(seed + 1000);
        const int w = 1 + static_cast<int>(rng() % 20), h = 1 + static_cast<int>(rng() % 20);
        const auto labels = randomLabels(rng, w, h, 2, true);
        std::vector<std::uint8_t> inside(labels.begin(), labels.end());
        const auto expected = bruteForce(labels, w, h);
        const auto got = squaredDistanceToOutside(inside, w, h);
        for (std::size_t i = 0; i < inside.size(); ++i)
            ASSERT_EQ(got[i], inside[i] ? expected[i] : 0u) << "seed " << seed << " pixel " << i;
    }
}

TEST(DistanceTransform, DegenerateImages)
{
    EXPECT_TRUE(squaredDistanceToOtherLabel({}, 0, 0).empty());
    EXPECT_TRUE(squaredDistanceToOtherLabel({}, 0, 5).empty());
    EXPECT_TRUE(squaredDistanceToOtherLabel({}, 7, 0).empty());
    // Single pixel: the outside is one pixel away.
    EXPECT_EQ(squaredDistanceToOtherLabel({42}, 1, 1), (std::vector<std::uint32_t>{1}));
    // One label covering everything: distance to the image border.
    const std::vector<std::uint32_t> full(9 * 7, 3);
    const auto d = squaredDistanceToOtherLabel(full, 9, 7);
    EXPECT_EQ(d[3 * 9 + 4], 16u); // centre (4, 3): 4 rows to the outside above/below
    EXPECT_EQ(d[0], 1u);
    EXPECT_EQ(d, bruteForce(full, 9, 7));
    // Empty mask: all zero; full mask: distance to the border.
    EXPECT_EQ(squaredDistanceToOutside(std::vector<std::uint8_t>(6, 0), 3, 2), std::vector<std::uint32_t>(6, 0));
    EXPECT_EQ(squaredDistanceToOutside(std::vector<std::uint8_t>(3, 1), 3, 1), (std::vector<std::uint32_t>{1, 1, 1}));
    // A segment along the border: small distances there, larger inside.
    std::vector<std::uint32_t> strip(10 * 10, 0);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 4; ++x)
            strip[y * 10 + x] = 1;
    EXPECT_EQ(squaredDistanceToOtherLabel(strip, 10, 10), bruteForce(strip, 10, 10));
}

TEST(DistanceTransform, RejectsMismatchedSizes)
{
    EXPECT_THROW(squaredDistanceToOtherLabel(std::vector<std::uint32_t>(5, 0), 2, 2), std::invalid_argument);
    EXPECT_THROW(squaredDistanceToOtherLabel({}, -1, 0), std::invalid_argument);
    EXPECT_THROW(squaredDistanceToOutside(std::vector<std::uint8_t>(3, 0), 2, 2), std::invalid_argument);
}

TEST(DistanceTransform, UnmeasuredLabelsAreSkippedButStillBound)
{
    std::mt19937 rng(99);
    for (int trial = 0; trial < 100; ++trial) {
        const int w = 1 + static_cast<int>(rng() % 16), h = 1 + static_cast<int>(rng() % 16);
        const auto labels = randomLabels(rng, w, h, 4, true);
        const auto full = squaredDistanceToOtherLabel(labels, w, h);
        const auto partial = squaredDistanceToOtherLabel(labels, w, h, 2);
        for (std::size_t i = 0; i < labels.size(); ++i)
            ASSERT_EQ(partial[i], labels[i] < 2 ? full[i] : 0u);
    }
}
