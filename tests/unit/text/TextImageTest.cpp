#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/text/FontLocator.hpp"
#include "core/text/TextImage.hpp"

using namespace ves;

namespace {
int inked(const std::vector<std::uint8_t>& image)
{
    return static_cast<int>(std::count_if(image.begin(), image.end(), [](std::uint8_t v) { return v > 0; }));
}
} // namespace

TEST(TextImage, HaloCoversAndSurroundsTheText)
{
    GlyphAtlas atlas(findFontFile(), 24);
    const TextLayout layout = atlas.layout("Vertebra L3");
    const TextImage image = renderTextImage(atlas, layout, 3.0f);
    ASSERT_GT(image.width, 0);
    ASSERT_EQ(image.coverage.size(), static_cast<std::size_t>(image.width) * image.height);
    ASSERT_EQ(image.halo.size(), image.coverage.size());
    for (std::size_t i = 0; i < image.halo.size(); ++i)
        ASSERT_GE(image.halo[i], image.coverage[i]) << i;
    EXPECT_GT(inked(image.halo), inked(image.coverage) * 3 / 2);

    // The image spans the ink plus a margin of ceil(r + 0.5) px on each side.
    const float inkWidth = layout.quads.back().x1 - layout.quads.front().x0;
    EXPECT_EQ(image.width, static_cast<int>(inkWidth) + 2 * 4);
    EXPECT_EQ(image.originX, 4 - static_cast<int>(layout.quads.front().x0));
    // Coverage is a copy of the atlas texels, placed by the quads.
    const GlyphQuad& v = layout.quads.front();
    int atlasMax = 0;
    for (int r = 0; r < v.atlasHeight; ++r)
        for (int c = 0; c < v.atlasWidth; ++c)
            atlasMax = std::max<int>(
                atlasMax, atlas.pixels()[static_cast<std::size_t>(v.atlasY + r) * atlas.width() + v.atlasX + c]);
    EXPECT_GE(atlasMax, 250);
    // The halo reaches about r px beyond the ink: column 4 - 3 = 1 has halo, column 0 none.
    int column0 = 0, column1 = 0, coverage4 = 0;
    for (int y = 0; y < image.height; ++y) {
        column0 += image.halo[static_cast<std::size_t>(y) * image.width];
        column1 += image.halo[static_cast<std::size_t>(y) * image.width + 1];
        coverage4 += image.coverage[static_cast<std::size_t>(y) * image.width + 4];
    }
    EXPECT_EQ(column0, 0);
    EXPECT_GT(column1, 0);
    EXPECT_GT(coverage4, 0);
}

TEST(TextImage, ZeroRadiusHaloIsTheCoverage)
{
    GlyphAtlas atlas(findFontFile(), 16);
    const TextImage image = renderTextImage(atlas, atlas.layout("\xC3\x96sophagus"), 0.0f);
    EXPECT_EQ(image.halo, image.coverage);
    EXPECT_GT(inked(image.coverage), 0);
}

TEST(TextImage, DilationIsAnAntiAliasedDisc)
{
    std::vector<std::uint8_t> dot(9 * 9, 0);
    dot[4 * 9 + 4] = 255;
    const std::vector<std::uint8_t> halo = dilateCoverage(dot, 9, 9, 2.0f);
    auto at = [&](int x, int y) { return static_cast<int>(halo[static_cast<std::size_t>(y) * 9 + x]); };
    EXPECT_EQ(at(4, 4), 255);
    EXPECT_EQ(at(5, 4), 255);      // distance 1
    EXPECT_EQ(at(5, 5), 255);      // distance 1.41
    EXPECT_NEAR(at(6, 4), 128, 1); // distance 2: half covered by the rim
    EXPECT_EQ(at(7, 4), 0);        // distance 3
    EXPECT_EQ(at(6, 6), 0);        // distance 2.83
    EXPECT_EQ(at(2, 4), at(6, 4)); // symmetric
    EXPECT_THROW(dilateCoverage(dot, 8, 9, 1.0f), std::invalid_argument);
}

TEST(TextImage, RejectsStaleLayoutsAndBadRadii)
{
    GlyphAtlas atlas(findFontFile(), 16);
    const TextLayout layout = atlas.layout("ab");
    for (float r : {-1.0f, kMaxHaloRadius + 1.0f, std::numeric_limits<float>::quiet_NaN()})
        EXPECT_THROW(renderTextImage(atlas, layout, r), std::invalid_argument) << r;
    std::string many;
    for (char c = '!'; c <= '~'; ++c)
        many += std::string(1, c);
    atlas.layout(many + "\xC3\x80\xC3\x81\xC3\x82\xC3\x83\xC3\x84\xC3\x85\xC3\x86\xC3\x87\xC3\x88\xC3\x89");
    ASSERT_NE(atlas.generation(), layout.generation);
    EXPECT_THROW(renderTextImage(atlas, layout, 2.0f), std::invalid_argument);
}

TEST(TextImage, TextWithoutInkGivesAnEmptyImage)
{
    GlyphAtlas atlas(findFontFile(), 16);
    const TextImage image = renderTextImage(atlas, atlas.layout("   "), 2.0f);
    EXPECT_EQ(image.width, 0);
    EXPECT_EQ(image.height, 0);
    EXPECT_TRUE(image.halo.empty());
}
