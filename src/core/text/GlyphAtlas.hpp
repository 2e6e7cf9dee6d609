#pragma once
// Glyph atlas and single-font text layout for on-screen labels (no GL, no Qt). Glyphs are
// rasterized on demand by FreeType (grayscale anti-aliasing, light hinting) into one 8-bit
// coverage bitmap that the GL side uploads as a single-channel texture.
//
// Units: all sizes and positions are device pixels (logical size times device pixel ratio).
// Screen convention: y grows down, the baseline of the first line is y = 0, so glyph tops above
// the baseline are negative. Glyph rectangles are pixel-aligned, so a label drawn at an integer
// device-pixel origin maps atlas texels 1:1.
//
// Layout is deliberately simple: one font, no shaping (no ligatures, no combining-mark
// positioning, no bidi), legacy 'kern' table kerning only, '\n' starts a new line, other
// control characters are dropped. Code points the font lacks use its .notdef glyph (index 0),
// which has an advance, so a missing glyph stays visible as a box instead of vanishing.
//
// Atlas invariants: the width is fixed at construction; the height starts small and doubles
// when a glyph does not fit (shelf packing, existing glyphs keep their pixel positions); each
// glyph has a 1 px empty border (2 px between neighbours), so bilinear sampling of a quad never
// reads a neighbour. At kMaxAtlasHeight a full atlas is cleared and refilled with the glyphs of
// the string being laid out.
//
// Validity for callers:
//   revision()   changes whenever the bitmap changes (size or pixels): re-upload the texture.
//   generation() changes whenever earlier layouts become stale (the atlas grew, so UVs changed,
//                or it was cleared, so atlas rectangles changed): lay every label out again.
// Not thread-safe: use an atlas from one thread (the GL thread).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ves {

struct GlyphQuad {
    char32_t codePoint = 0;
    unsigned glyphIndex = 0;  // 0 = .notdef: the font has no glyph for codePoint
    float penX = 0, penY = 0; // pen position (baseline point) this glyph was placed at, device px
    // Screen rectangle relative to the string origin, device px, y down, integral values. Empty
    // (x0 == x1) for glyphs without ink such as the space; skip those when drawing.
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int atlasX = 0, atlasY = 0, atlasWidth = 0, atlasHeight = 0; // texel rectangle, stable until cleared
    // Atlas rectangle normalised by the atlas size at layout time, in [0,1]; v0 is the top row.
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;

    bool empty() const { return atlasWidth == 0 || atlasHeight == 0; }
};

struct TextMetrics {
    float advance = 0;    // pen advance of the longest line, device px (kerning included)
    float ascender = 0;   // font ascender above the baseline, device px, > 0 (top of line box at -ascender)
    float descender = 0;  // font descender below the baseline, device px, >= 0
    float lineHeight = 0; // baseline-to-baseline distance, device px
    int lines = 0;        // 0 for empty text, else 1 + number of '\n'
};

struct TextLayout {
    std::vector<GlyphQuad> quads; // one per laid-out code point, in text order
    TextMetrics metrics;
    std::uint64_t generation = 0; // atlas generation the quads belong to
};

class GlyphAtlas {
public:
    static constexpr double kMinPixelSize = 1.0;
    static constexpr double kMaxPixelSize = 1024.0;
    static constexpr int kPadding = 1; // empty texels around each glyph
    static constexpr int kMaxAtlasHeight = 8192;

    // pixelSize: em size (like CSS font-size) in device px, including the device pixel ratio;
    // must be finite and within [kMinPixelSize, kMaxPixelSize], else std::invalid_argument.
    // Font problems (missing, unreadable, not a font, not scalable, no Unicode map) throw
    // std::runtime_error naming the file and the FreeType error.
    GlyphAtlas(const std::string& fontFile, double pixelSize);
    ~GlyphAtlas();
    GlyphAtlas(const GlyphAtlas&) = delete;
    GlyphAtlas& operator=(const GlyphAtlas&) = delete;
    // A moved-from atlas may only be destroyed or assigned to.
    GlyphAtlas(GlyphAtlas&&) noexcept;
    GlyphAtlas& operator=(GlyphAtlas&&) noexcept;

    // Lays out UTF-8 text (invalid bytes become U+FFFD), rasterizing glyphs not yet in the atlas.
    TextLayout layout(std::string_view utf8);
    // Same positions and metrics as layout() without touching the atlas.
    TextMetrics measure(std::string_view utf8);

    const std::string& fontFile() const { return m_fontFile; }
    double pixelSize() const { return m_pixelSize; }
    bool hasKerning() const; // the face has a legacy 'kern' table FreeType applies

    int width() const { return m_width; }
    int height() const { return m_height; }
    const std::vector<std::uint8_t>& pixels() const { return m_pixels; } // width*height, row 0 = top
    std::uint64_t revision() const { return m_revision; }
    std::uint64_t generation() const { return m_generation; }
    std::size_t glyphCount() const { return m_slots.size(); }

private:
    // FT_Library and its FT_Face, released face first; defined in the .cpp to keep FreeType's
    // headers out of this one.
    struct FreeType;
    struct FreeTypeDeleter {
        void operator()(FreeType* freeType) const;
    };
    // Where a rasterized glyph lives in the atlas and how it sits relative to the pen (px).
    struct Slot {
        int x = 0, y = 0, width = 0, height = 0;
        int left = 0, top = 0; // bitmap origin relative to the pen: left bearing, rise above baseline
    };
    struct Shelf {
        int y = 0, height = 0, nextX = 0;
    };
    struct Placement {
        char32_t codePoint;
        unsigned glyphIndex;
        double penX, penY;
    };

    std::vector<Placement> place(std::string_view utf8, TextMetrics& metrics);
    double advanceOf(unsigned glyphIndex);
    // Nullptr when the glyph cannot be stored (atlas at its maximum height and full).
    const Slot* slotFor(unsigned glyphIndex);
    bool allocate(int width, int height, int& x, int& y);
    void clear();

    std::unique_ptr<FreeType, FreeTypeDeleter> m_freeType;
    std::string m_fontFile;
    double m_pixelSize = 0;
    double m_ascender = 0, m_descender = 0, m_lineHeight = 0; // device px; > 0, >= 0, >= their sum

    int m_width = 0, m_height = 0;
    std::vector<std::uint8_t> m_pixels;
    std::vector<Shelf> m_shelves;
    std::unordered_map<unsigned, Slot> m_slots;      // glyph index -> atlas slot
    std::unordered_map<unsigned, double> m_advances; // glyph index -> unhinted advance, device px
    std::uint64_t m_revision = 0, m_generation = 0;
};

} // namespace ves
