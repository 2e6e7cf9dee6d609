#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "core/text/FontLocator.hpp"
#include "core/text/GlyphAtlas.hpp"
#include "core/text/Utf8.hpp"

using namespace ves;

namespace {

const std::string& font()
{
    static const std::string file = findFontFile();
    return file;
}

// The atlas texels under a quad, row by row.
std::vector<std::uint8_t> texels(const GlyphAtlas& atlas, const GlyphQuad& q)
{
    std::vector<std::uint8_t> out;
    for (int r = 0; r < q.atlasHeight; ++r)
        for (int c = 0; c < q.atlasWidth; ++c)
            out.push_back(atlas.pixels()[static_cast<std::size_t>(q.atlasY + r) * atlas.width() + q.atlasX + c]);
    return out;
}

// Every quad's atlas rectangle lies inside the atlas and its UVs are that rectangle normalised.
void expectConsistent(const GlyphAtlas& atlas, const TextLayout& layout)
{
    EXPECT_EQ(layout.generation, atlas.generation());
    for (const GlyphQuad& q : layout.quads) {
        if (q.empty())
            continue;
        EXPECT_GE(q.atlasX, GlyphAtlas::kPadding);
        EXPECT_GE(q.atlasY, GlyphAtlas::kPadding);
        EXPECT_LE(q.atlasX + q.atlasWidth + GlyphAtlas::kPadding, atlas.width());
        EXPECT_LE(q.atlasY + q.atlasHeight + GlyphAtlas::kPadding, atlas.height());
        EXPECT_FLOAT_EQ(q.u0, static_cast<float>(q.atlasX) / atlas.width());
        EXPECT_FLOAT_EQ(q.v0, static_cast<float>(q.atlasY) / atlas.height());
        EXPECT_FLOAT_EQ(q.u1, static_cast<float>(q.atlasX + q.atlasWidth) / atlas.width());
        EXPECT_FLOAT_EQ(q.v1, static_cast<float>(q.atlasY + q.atlasHeight) / atlas.height());
        EXPECT_EQ(q.x1 - q.x0, static_cast<float>(q.atlasWidth));
        EXPECT_EQ(q.y1 - q.y0, static_cast<float>(q.atlasHeight));
    }
}

std::string range(char32_t first, char32_t last)
{
    std::u32string s;
    for (char32_t c = first; c <= last; ++c)
        s.push_back(c);
    return encodeUtf8(s);
}

void expectThrowsNaming(const std::string& path)
{
    try {
        GlyphAtlas atlas(path, 16);
        FAIL() << "expected std::runtime_error for " << path;
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

} // namespace

TEST(GlyphAtlas, LaysOutOesophagusWithNineRealGlyphs)
{
    GlyphAtlas atlas(font(), 24);
    const TextLayout layout = atlas.layout("\xC3\x96sophagus");
    ASSERT_EQ(layout.quads.size(), 9u);
    EXPECT_EQ(layout.quads[0].codePoint, U'\u00D6');
    for (std::size_t i = 0; i < layout.quads.size(); ++i) {
        const GlyphQuad& q = layout.quads[i];
        EXPECT_NE(q.glyphIndex, 0u) << "glyph " << i << " is .notdef";
        EXPECT_FALSE(q.empty());
        EXPECT_GT(q.x1, q.x0);
        EXPECT_GT(q.y1, q.y0);
        if (i > 0) {
            EXPECT_GT(q.penX, layout.quads[i - 1].penX);
        }
        EXPECT_EQ(q.penY, 0.0f);
    }
    expectConsistent(atlas, layout);
    // y down, baseline at 0: the Ö and the h rise above it, the p and g hang below it.
    EXPECT_LT(layout.quads[0].y0, -0.6f * 24);
    EXPECT_LT(layout.quads[4].y0, -0.6f * 24);
    EXPECT_GT(layout.quads[3].y1, 0.15f * 24);
    EXPECT_GT(layout.quads[6].y1, 0.15f * 24);
    const TextMetrics& m = layout.metrics;
    EXPECT_GT(m.advance, layout.quads.back().penX);
    EXPECT_GT(m.ascender, 0.0f);
    EXPECT_GT(m.descender, 0.0f);
    EXPECT_GE(m.lineHeight, m.ascender + m.descender);
    EXPECT_EQ(m.lines, 1);
    EXPECT_LE(-m.ascender, layout.quads[0].y0); // the Ö fits in the line box
}

TEST(GlyphAtlas, MissingGlyphsFallBackToNotdefButAdvance)
{
    GlyphAtlas atlas(font(), 20); // DejaVu Sans has no CJK
    const TextLayout layout = atlas.layout("a\xE9\xA3\x9F\xE9\x81\x93"
                                           "b");
    ASSERT_EQ(layout.quads.size(), 4u);
    EXPECT_NE(layout.quads[0].glyphIndex, 0u);
    EXPECT_EQ(layout.quads[1].glyphIndex, 0u);
    EXPECT_EQ(layout.quads[2].glyphIndex, 0u);
    EXPECT_NE(layout.quads[3].glyphIndex, 0u);
    EXPECT_FALSE(layout.quads[1].empty()); // the .notdef box is visible
    EXPECT_GT(layout.quads[2].penX, layout.quads[1].penX);
    EXPECT_GT(layout.quads[3].penX, layout.quads[2].penX);
    // Both .notdef quads share one atlas slot.
    EXPECT_EQ(layout.quads[1].atlasX, layout.quads[2].atlasX);
    EXPECT_EQ(layout.quads[1].atlasY, layout.quads[2].atlasY);
}

TEST(GlyphAtlas, MeasureMatchesLayoutAndGrowsWithTheText)
{
    GlyphAtlas atlas(font(), 18);
    const std::uint64_t revision = atlas.revision();
    const TextMetrics shortText = atlas.measure("Vertebra");
    const TextMetrics longText = atlas.measure("Vertebra L3");
    EXPECT_EQ(atlas.revision(), revision); // measuring rasterizes nothing
    EXPECT_EQ(atlas.glyphCount(), 0u);
    EXPECT_GT(shortText.advance, 0.0f);
    EXPECT_GT(longText.advance, shortText.advance);
    EXPECT_GT(atlas.measure("Matstrupe/Buksp\xC3\xB6ttk\xC3\xB6rtel").advance, atlas.measure("Matstrupe").advance);
    const TextLayout layout = atlas.layout("Vertebra L3");
    EXPECT_EQ(layout.metrics.advance, longText.advance);
    EXPECT_EQ(layout.metrics.ascender, longText.ascender);
    EXPECT_EQ(layout.metrics.lineHeight, longText.lineHeight);
    ASSERT_EQ(layout.quads.size(), 11u);
    EXPECT_TRUE(layout.quads[8].empty()); // the space has no ink but advances
    EXPECT_GT(layout.quads[9].penX, layout.quads[7].penX);

    const TextMetrics empty = atlas.measure("");
    EXPECT_EQ(empty.advance, 0.0f);
    EXPECT_EQ(empty.lines, 0);
}

TEST(GlyphAtlas, NewlinesStartLinesAndControlCharactersAreDropped)
{
    GlyphAtlas atlas(font(), 16);
    const TextLayout layout = atlas.layout("Left\nRight\tX\x01");
    ASSERT_EQ(layout.quads.size(), 10u); // "Left" + "Right" + "X"
    EXPECT_EQ(layout.metrics.lines, 2);
    EXPECT_EQ(layout.quads[4].codePoint, U'R');
    EXPECT_EQ(layout.quads[4].penX, 0.0f);
    EXPECT_EQ(layout.quads[4].penY, std::round(layout.metrics.lineHeight));
    EXPECT_EQ(layout.metrics.advance, atlas.measure("RightX").advance);
}

TEST(GlyphAtlas, KerningTightensPairs)
{
    GlyphAtlas atlas(font(), 32);
    if (!atlas.hasKerning())
        GTEST_SKIP() << font() << " has no legacy kern table FreeType applies";
    const float separate = atlas.measure("A").advance + atlas.measure("V").advance;
    EXPECT_LT(atlas.measure("AV").advance, separate - 0.5f);
    const TextLayout layout = atlas.layout("AV");
    EXPECT_LT(layout.quads[1].penX, atlas.measure("A").advance);
}

TEST(GlyphAtlas, GrowsForManyGlyphsAndKeepsTexelPositions)
{
    GlyphAtlas atlas(font(), 32);
    const TextLayout before = atlas.layout("\xC3\x96sophagus");
    const int width = atlas.width(), height = atlas.height();
    const std::uint64_t revision = atlas.revision(), generation = atlas.generation();
    std::vector<std::vector<std::uint8_t>> ink;
    for (const GlyphQuad& q : before.quads)
        ink.push_back(texels(atlas, q));

    // All of Latin-1, Greek and Cyrillic.
    const TextLayout many = atlas.layout(range(0xA0, 0xFF) + range(0x370, 0x3FF) + range(0x400, 0x4FF));
    EXPECT_GT(atlas.glyphCount(), 300u);
    EXPECT_EQ(atlas.width(), width);
    EXPECT_GT(atlas.height(), height);
    EXPECT_EQ(atlas.pixels().size(), static_cast<std::size_t>(atlas.width()) * atlas.height());
    EXPECT_GT(atlas.revision(), revision);
    EXPECT_GT(atlas.generation(), generation); // earlier layouts are stale: their v coordinates changed
    expectConsistent(atlas, many);

    // Re-laying out returns the same texel rectangles with the same pixels and fresh UVs.
    const TextLayout after = atlas.layout("\xC3\x96sophagus");
    expectConsistent(atlas, after);
    ASSERT_EQ(after.quads.size(), before.quads.size());
    for (std::size_t i = 0; i < after.quads.size(); ++i) {
        EXPECT_EQ(after.quads[i].atlasX, before.quads[i].atlasX);
        EXPECT_EQ(after.quads[i].atlasY, before.quads[i].atlasY);
        EXPECT_EQ(after.quads[i].x0, before.quads[i].x0);
        EXPECT_EQ(after.quads[i].u0, before.quads[i].u0);
        EXPECT_LT(after.quads[i].v1, before.quads[i].v1);
        EXPECT_EQ(texels(atlas, after.quads[i]), ink[i]);
    }
}

TEST(GlyphAtlas, RevisionCountsBitmapChangesOnly)
{
    GlyphAtlas atlas(font(), 16);
    atlas.layout("ab");
    const std::uint64_t revision = atlas.revision(), generation = atlas.generation();
    atlas.layout("ba ab");
    EXPECT_EQ(atlas.revision(), revision); // the space has no ink, a and b are cached
    atlas.layout("c");
    EXPECT_EQ(atlas.revision(), revision + 1);
    EXPECT_EQ(atlas.generation(), generation); // a new glyph in free space invalidates nothing
}

TEST(GlyphAtlas, CoverageIsAntiAliasedGrayscale)
{
    GlyphAtlas atlas(font(), 48);
    const TextLayout layout = atlas.layout("O");
    ASSERT_EQ(layout.quads.size(), 1u);
    const std::vector<std::uint8_t> ink = texels(atlas, layout.quads[0]);
    int zeros = 0, full = 0, partial = 0;
    for (std::uint8_t v : ink) {
        zeros += v == 0;
        full += v >= 250;
        partial += v > 0 && v < 250;
    }
    EXPECT_GT(zeros, 0);   // the counter of the O (and corners)
    EXPECT_GT(full, 0);    // the stroke
    EXPECT_GT(partial, 0); // anti-aliased edges
    // The padding ring around the glyph is empty, so bilinear sampling never bleeds.
    const GlyphQuad& q = layout.quads[0];
    for (int c = -1; c <= q.atlasWidth; ++c) {
        EXPECT_EQ(atlas.pixels()[static_cast<std::size_t>(q.atlasY - 1) * atlas.width() + q.atlasX + c], 0);
        EXPECT_EQ(atlas.pixels()[static_cast<std::size_t>(q.atlasY + q.atlasHeight) * atlas.width() + q.atlasX + c], 0);
    }
}

TEST(GlyphAtlas, RandomBytesNeverCrash)
{
    GlyphAtlas atlas(font(), 14);
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> byte(0, 255), length(0, 48);
    for (int i = 0; i < 1000; ++i) {
        std::string s(static_cast<std::size_t>(length(rng)), '\0');
        for (char& ch : s)
            ch = static_cast<char>(byte(rng));
        const TextLayout layout = atlas.layout(s);
        expectConsistent(atlas, layout);
        EXPECT_EQ(atlas.measure(s).advance, layout.metrics.advance);
        for (const GlyphQuad& q : layout.quads) {
            EXPECT_GE(q.u0, 0.0f);
            EXPECT_LE(q.u1, 1.0f);
            EXPECT_GE(q.v0, 0.0f);
            EXPECT_LE(q.v1, 1.0f);
        }
    }
}

TEST(GlyphAtlas, BadFontFilesThrowNamingThePath)
{
    const auto dir = std::filesystem::temp_directory_path() / "ves_glyph_atlas_test";
    std::filesystem::create_directories(dir);
    const std::string text = (dir / "notes.ttf").string(), empty = (dir / "empty.ttf").string();
    std::ofstream(text) << "This is not a font.\n";
    std::ofstream{empty};
    expectThrowsNaming(text);
    expectThrowsNaming(empty);
    expectThrowsNaming((dir / "missing.ttf").string());
    expectThrowsNaming(dir.string()); // a directory
    std::filesystem::remove_all(dir);
}

TEST(GlyphAtlas, InvalidPixelSizesAreRejected)
{
    for (double size :
         {0.0, -12.0, 0.5, 10000.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
        EXPECT_THROW(GlyphAtlas(font(), size), std::invalid_argument) << size;
    EXPECT_NO_THROW(GlyphAtlas(font(), GlyphAtlas::kMinPixelSize));
    EXPECT_NO_THROW(GlyphAtlas(font(), 13.5)); // fractional sizes (device pixel ratio 1.5 x 9 px)
}

TEST(GlyphAtlas, DoublingThePixelSizeDoublesTheWidth)
{
    const std::string text = "Matstrupe/Buksp\xC3\xB6ttk\xC3\xB6rtel";
    GlyphAtlas small(font(), 16), large(font(), 32);
    const TextLayout a = small.layout(text), b = large.layout(text);
    EXPECT_NEAR(b.metrics.advance / a.metrics.advance, 2.0, 0.2);
    // Ink extent, not only advances: the glyphs themselves scale.
    const float inkA = a.quads.back().x1 - a.quads.front().x0, inkB = b.quads.back().x1 - b.quads.front().x0;
    EXPECT_NEAR(inkB / inkA, 2.0, 0.2);
    EXPECT_NEAR(b.metrics.lineHeight / a.metrics.lineHeight, 2.0, 0.2);
}

TEST(GlyphAtlas, IsMovable)
{
    GlyphAtlas atlas(font(), 16);
    const TextLayout first = atlas.layout("L3");
    GlyphAtlas moved(std::move(atlas));
    EXPECT_EQ(moved.layout("L3").quads.size(), first.quads.size());
    GlyphAtlas other(font(), 20);
    other = std::move(moved);
    EXPECT_EQ(other.pixelSize(), 16.0);
    EXPECT_EQ(other.layout("L3").quads[0].atlasX, first.quads[0].atlasX);
}

TEST(GlyphAtlas, FullAtlasIsClearedAndTheNewTextStillFits)
{
    // At the largest size only some dozens of glyphs fit in kMaxAtlasHeight, so adding Latin-1
    // letters two at a time must eventually clear the atlas.
    GlyphAtlas atlas(font(), GlyphAtlas::kMaxPixelSize);
    std::uint64_t clears = 0;
    for (char32_t c = 0xC0; c <= 0xFE && clears == 0; c += 2) {
        const std::uint64_t generation = atlas.generation();
        const std::size_t glyphs = atlas.glyphCount();
        const TextLayout layout = atlas.layout(encodeUtf8(std::u32string{c, c + 1}));
        expectConsistent(atlas, layout);
        EXPECT_LE(atlas.height(), GlyphAtlas::kMaxAtlasHeight);
        for (const GlyphQuad& q : layout.quads)
            EXPECT_FALSE(q.empty()) << static_cast<unsigned>(q.codePoint);
        if (atlas.glyphCount() < glyphs) {
            clears = atlas.generation() - generation;
            EXPECT_EQ(atlas.glyphCount(), 2u);
            EXPECT_EQ(atlas.height(), GlyphAtlas::kMaxAtlasHeight); // clearing keeps the size
        }
    }
    EXPECT_GT(clears, 0u);
}
