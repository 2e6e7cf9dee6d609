#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "LabelTestScenes.hpp"
#include "core/labels/DistanceTransform.hpp"
#include "core/labels/IdMapReduction.hpp"
#include "core/labels/SegmentAnchors.hpp"

using namespace ves;
using namespace ves::test;

TEST(SegmentAnchors, DiscAnchorIsItsCentre)
{
    Scene scene{64, 48, {{{-6.0, 3.0}, {12.0, 12.0}, 0.0, 5}}};
    const IdImage image = render(scene);
    for (int factor : {1, 2, 4}) {
        const auto anchors = findSegmentAnchors(image, {5, 9}, factor);
        ASSERT_EQ(anchors.size(), 2u);
        ASSERT_TRUE(anchors[0].valid);
        EXPECT_NEAR(anchors[0].anchorPixel.x + 0.5, 26.0, factor + 1.5) << "factor " << factor;
        EXPECT_NEAR(anchors[0].anchorPixel.y + 0.5, 27.0, factor + 1.5) << "factor " << factor;
        EXPECT_TRUE(inSegment(image, anchors[0].anchorPixel.x, anchors[0].anchorPixel.y, 5));
        EXPECT_NEAR(anchors[0].depthPx, 12.0, 1.5 * factor);
        EXPECT_FALSE(anchors[1].valid); // not in the image
        EXPECT_EQ(anchors[1].areaPx, 0);
    }
}

TEST(SegmentAnchors, FactorOneFindsTheDeepestPixel)
{
    for (std::uint32_t seed = 0; seed < 100; ++seed) {
        const Scene scene = organScene(40 + static_cast<int>(seed % 20), 30 + static_cast<int>(seed % 13), 6, seed);
        const IdImage image = render(scene);
        std::vector<std::uint32_t> segments{1, 2, 3, 4, 5, 6};
        const auto anchors = findSegmentAnchors(image, segments, 1);
        std::vector<std::uint32_t> labels(image.segmentIds.size());
        for (std::size_t i = 0; i < labels.size(); ++i)
            labels[i] = image.foreground[i] ? image.segmentIds[i] : 0xffffffffu;
        const auto d2 = squaredDistanceToOtherLabel(labels, image.width, image.height);
        for (std::size_t s = 0; s < segments.size(); ++s) {
            std::uint32_t best = 0;
            std::int64_t area = 0;
            for (std::size_t i = 0; i < labels.size(); ++i)
                if (labels[i] == segments[s]) {
                    best = std::max(best, d2[i]);
                    ++area;
                }
            ASSERT_EQ(anchors[s].areaPx, area);
            if (area == 0)
                continue;
            const glm::ivec2 p = anchors[s].anchorPixel;
            ASSERT_TRUE(inSegment(image, p.x, p.y, segments[s]));
            EXPECT_EQ(d2[static_cast<std::size_t>(p.y) * image.width + p.x], best) << "seed " << seed;
        }
    }
}

TEST(SegmentAnchors, ThinLinesSurviveTheReductionAndAnchorsStayInside)
{
    IdImage image = emptyImage(50, 40);
    for (int x = 0; x < 50; ++x)
        for (int y = 0; y < 40; ++y)
            paint(image, x, y, 1); // background tissue everywhere
    for (int x = 3; x < 47; ++x)
        paint(image, x, 11, 2); // horizontal 1-px line (odd row: never first in a 2 x 2 block)
    for (int y = 2; y < 38; ++y)
        paint(image, 30, y, 3); // vertical 1-px line (even column: first in its blocks)
    for (int i = 0; i < 30; ++i)
        paint(image, 5 + i, 5 + i, 4); // diagonal
    paint(image, 45, 35, 5);           // single pixel
    for (int factor : {1, 2, 3, 4, 8}) {
        const auto anchors = findSegmentAnchors(image, {2, 3, 4, 5}, factor);
        for (std::size_t s = 0; s < anchors.size(); ++s) {
            ASSERT_TRUE(anchors[s].valid);
            EXPECT_TRUE(
                inSegment(image, anchors[s].anchorPixel.x, anchors[s].anchorPixel.y, static_cast<std::uint32_t>(s + 2)))
                << "factor " << factor << " segment " << s + 2;
        }
    }
    // The vertical line wins its 2 x 2 blocks (it comes first in each row pair).
    const ReducedIdMap map = reduceIdMap(image, {2, 3}, 2);
    int lineCells = 0;
    for (std::uint32_t c : map.cells)
        lineCells += c == 1;
    EXPECT_GT(lineCells, 10);
}

TEST(SegmentAnchors, RejectsInvalidInput)
{
    IdImage image = emptyImage(4, 4);
    EXPECT_THROW(findSegmentAnchors(image, {1}, 0), std::invalid_argument);
    EXPECT_THROW(findSegmentAnchors(image, {1, 1}, 2), std::invalid_argument);
    image.foreground.pop_back();
    EXPECT_THROW(findSegmentAnchors(image, {1}, 2), std::invalid_argument);
    image = emptyImage(4, 4);
    image.width = -4;
    EXPECT_THROW(findSegmentAnchors(image, {1}, 2), std::invalid_argument);
}
