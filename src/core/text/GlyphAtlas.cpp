#include "core/text/GlyphAtlas.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_ADVANCES_H

#include "core/text/FreeTypeError.hpp"
#include "core/text/Utf8.hpp"

namespace ves {

namespace {

constexpr int kInitialAtlasHeight = 64;
constexpr int kMinAtlasWidth = 256;
constexpr int kMaxAtlasWidth = 4096;
// Light hinting snaps vertically only, so glyph shapes and advances scale with the pixel size;
// outlines are always rendered (never embedded bitmaps) so every glyph is grayscale coverage.
constexpr FT_Int32 kRenderFlags = FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT | FT_LOAD_NO_BITMAP;

int nextPowerOfTwo(int v)
{
    int p = 1;
    while (p < v)
        p *= 2;
    return p;
}

std::string formatSize(double pixelSize)
{
    std::ostringstream s;
    s << pixelSize;
    return s.str();
}

[[noreturn]] void fontError(const std::string& file, const std::string& what, FT_Error error)
{
    throw std::runtime_error("GlyphAtlas: font '" + file + "': " + what + ": " + freeTypeErrorMessage(error));
}

// C0 and C1 controls, DEL and the byte-order mark have no visible form in a label.
bool isDropped(char32_t c)
{
    return c < 0x20 || (c >= 0x7F && c < 0xA0) || c == 0xFEFF;
}

} // namespace

// One library per atlas: FreeType objects are not thread-safe across a shared library, so
// separate atlases stay independent.
struct GlyphAtlas::FreeType {
    FT_Library library = nullptr;
    FT_Face face = nullptr;

    FreeType() = default;
    FreeType(const FreeType&) = delete;
    FreeType& operator=(const FreeType&) = delete;
    ~FreeType()
    {
        if (face)
            FT_Done_Face(face);
        if (library)
            FT_Done_FreeType(library);
    }
};

void GlyphAtlas::FreeTypeDeleter::operator()(FreeType* freeType) const
{
    delete freeType;
}

GlyphAtlas::GlyphAtlas(const std::string& fontFile, double pixelSize) : m_fontFile(fontFile), m_pixelSize(pixelSize)
{
    if (!std::isfinite(pixelSize) || pixelSize < kMinPixelSize || pixelSize > kMaxPixelSize)
        throw std::invalid_argument("GlyphAtlas: pixel size " + formatSize(pixelSize) + " is not in [" +
                                    formatSize(kMinPixelSize) + ", " + formatSize(kMaxPixelSize) +
                                    "] device px (font '" + fontFile + "')");
    m_freeType.reset(new FreeType);
    if (FT_Error error = FT_Init_FreeType(&m_freeType->library))
        fontError(fontFile, "cannot initialise FreeType", error);

    std::error_code ec;
    if (!std::filesystem::is_regular_file(fontFile, ec))
        throw std::runtime_error("GlyphAtlas: font '" + fontFile + "' does not exist or is not a regular file");
    if (FT_Error error = FT_New_Face(m_freeType->library, fontFile.c_str(), 0, &m_freeType->face))
        fontError(fontFile, "cannot open as a font", error);
    FT_Face face = m_freeType->face;
    if (!FT_IS_SCALABLE(face))
        throw std::runtime_error("GlyphAtlas: font '" + fontFile +
                                 "' is not scalable (bitmap-only fonts are not supported)");
    if (FT_Error error = FT_Select_Charmap(face, FT_ENCODING_UNICODE))
        fontError(fontFile, "has no Unicode character map", error);
    // 72 dpi makes one point one pixel, so the 26.6 char size is the em size in device px.
    if (FT_Error error = FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(std::lround(pixelSize * 64.0)), 72, 72))
        fontError(fontFile, "cannot set the size " + formatSize(pixelSize) + " px", error);

    const FT_Size_Metrics& metrics = face->size->metrics;
    m_ascender = metrics.ascender / 64.0;
    m_descender = std::max(0.0, -metrics.descender / 64.0);
    m_lineHeight = std::max(metrics.height / 64.0, m_ascender + m_descender);

    m_width = std::clamp(nextPowerOfTwo(static_cast<int>(std::ceil(pixelSize * 16.0))), kMinAtlasWidth, kMaxAtlasWidth);
    m_height = kInitialAtlasHeight;
    m_pixels.assign(static_cast<std::size_t>(m_width) * m_height, 0);
}

GlyphAtlas::~GlyphAtlas() = default;
GlyphAtlas::GlyphAtlas(GlyphAtlas&&) noexcept = default;
GlyphAtlas& GlyphAtlas::operator=(GlyphAtlas&&) noexcept = default;

bool GlyphAtlas::hasKerning() const
{
    return FT_HAS_KERNING(m_freeType->face);
}

double GlyphAtlas::advanceOf(unsigned glyphIndex)
{
    if (auto it = m_advances.find(glyphIndex); it != m_advances.end())
        return it->second;
    // Unhinted advance (16.16 px): positions scale exactly with the pixel size; hinting only
    // snaps each glyph's placement to whole pixels.
    FT_Fixed advance = 0;
    if (FT_Get_Advance(m_freeType->face, glyphIndex, FT_LOAD_NO_HINTING, &advance) != 0)
        advance = 0;
    const double px = advance / 65536.0;
    m_advances.emplace(glyphIndex, px);
    return px;
}

std::vector<GlyphAtlas::Placement> GlyphAtlas::place(std::string_view utf8, TextMetrics& metrics)
{
    const std::u32string text = decodeUtf8(utf8);
    std::vector<Placement> placements;
    placements.reserve(text.size());
    FT_Face face = m_freeType->face;
    const bool kerning = FT_HAS_KERNING(face);
    double penX = 0, widest = 0;
    int line = 0;
    unsigned previous = 0;
    for (char32_t c : text) {
        if (c == U'\n') {
            widest = std::max(widest, penX);
            penX = 0;
            ++line;
            previous = 0;
            continue;
        }
        if (isDropped(c))
            continue;
        const unsigned glyph = FT_Get_Char_Index(face, c);
        if (kerning && previous != 0 && glyph != 0) {
            FT_Vector delta{0, 0};
            if (FT_Get_Kerning(face, previous, glyph, FT_KERNING_UNFITTED, &delta) == 0)
                penX += delta.x / 64.0;
        }
        placements.push_back({c, glyph, penX, std::round(line * m_lineHeight)});
        penX += advanceOf(glyph);
        previous = glyph;
    }
    metrics.advance = static_cast<float>(std::max(widest, penX));
    metrics.ascender = static_cast<float>(m_ascender);
    metrics.descender = static_cast<float>(m_descender);
    metrics.lineHeight = static_cast<float>(m_lineHeight);
    metrics.lines = text.empty() ? 0 : line + 1;
    return placements;
}

TextMetrics GlyphAtlas::measure(std::string_view utf8)
{
    TextMetrics metrics;
    place(utf8, metrics);
    return metrics;
}

bool GlyphAtlas::allocate(int width, int height, int& x, int& y)
{
    if (width > m_width)
        return false;
    // Prefer a shelf that wastes little height, then a new shelf in the current height, then any
    // shelf with room, and grow the atlas only when none fits.
    Shelf* best = nullptr;
    for (Shelf& shelf : m_shelves)
        if (shelf.height >= height && shelf.height <= height + height / 3 + 2 && shelf.nextX + width <= m_width &&
            (!best || shelf.height < best->height))
            best = &shelf;
    const int bottom = m_shelves.empty() ? 0 : m_shelves.back().y + m_shelves.back().height;
    if (!best && bottom + height > m_height)
        for (Shelf& shelf : m_shelves)
            if (shelf.height >= height && shelf.nextX + width <= m_width && (!best || shelf.height < best->height))
                best = &shelf;
    if (!best) {
        if (bottom + height > m_height) {
            int grown = m_height;
            while (bottom + height > grown)
                grown *= 2;
            if (grown > kMaxAtlasHeight)
                return false;
            // Rows are appended at the bottom, so existing glyphs keep their texel positions.
            m_height = grown;
            m_pixels.resize(static_cast<std::size_t>(m_width) * m_height, 0);
            ++m_revision;
            ++m_generation;
        }
        m_shelves.push_back({bottom, height, 0});
        best = &m_shelves.back();
    }
    x = best->nextX;
    y = best->y;
    best->nextX += width;
    return true;
}

const GlyphAtlas::Slot* GlyphAtlas::slotFor(unsigned glyphIndex)
{
    if (auto it = m_slots.find(glyphIndex); it != m_slots.end())
        return &it->second;
    Slot slot;
    FT_Face face = m_freeType->face;
    // A glyph FreeType cannot load (corrupt font data) is kept as an empty slot: it still advances.
    if (FT_Load_Glyph(face, glyphIndex, kRenderFlags) == 0) {
        const FT_Bitmap& bitmap = face->glyph->bitmap;
        const int w = static_cast<int>(bitmap.width), h = static_cast<int>(bitmap.rows);
        const bool supported = bitmap.pixel_mode == FT_PIXEL_MODE_GRAY || bitmap.pixel_mode == FT_PIXEL_MODE_MONO;
        // A glyph wider than the atlas (not possible with the width chosen per pixel size, but
        // cheap to guard) stays empty rather than forcing the atlas to be cleared.
        if (w > 0 && h > 0 && supported && w + 2 * kPadding <= m_width) {
            int x = 0, y = 0;
            if (!allocate(w + 2 * kPadding, h + 2 * kPadding, x, y))
                return nullptr;
            slot = {x + kPadding, y + kPadding, w, h, face->glyph->bitmap_left, face->glyph->bitmap_top};
            const int pitch = std::abs(bitmap.pitch);
            for (int r = 0; r < h; ++r) {
                // Negative pitch means the buffer starts with the bottom row.
                const std::ptrdiff_t row = bitmap.pitch > 0 ? r : h - 1 - r;
                const unsigned char* src = bitmap.buffer + row * pitch;
                std::uint8_t* dst = &m_pixels[static_cast<std::size_t>(slot.y + r) * m_width + slot.x];
                if (bitmap.pixel_mode == FT_PIXEL_MODE_GRAY) {
                    const int levels = std::max(1, bitmap.num_grays - 1);
                    for (int c = 0; c < w; ++c)
                        dst[c] = static_cast<std::uint8_t>(src[c] * 255 / levels);
                } else {
                    for (int c = 0; c < w; ++c)
                        dst[c] = (src[c / 8] & (0x80 >> (c % 8))) ? 255 : 0;
                }
            }
            ++m_revision;
        }
    }
    return &m_slots.emplace(glyphIndex, slot).first->second;
}

void GlyphAtlas::clear()
{
    m_slots.clear();
    m_shelves.clear();
    std::fill(m_pixels.begin(), m_pixels.end(), std::uint8_t{0});
    ++m_revision;
    ++m_generation;
}

TextLayout GlyphAtlas::layout(std::string_view utf8)
{
    TextLayout out;
    const std::vector<Placement> placements = place(utf8, out.metrics);
    std::vector<Slot> slots(placements.size());
    // A full atlas is cleared once and refilled with this string's glyphs; whatever still does
    // not fit (only possible for absurdly long strings at huge sizes) is laid out without ink.
    for (int attempt = 0; attempt < 2; ++attempt) {
        bool overflow = false;
        for (std::size_t i = 0; i < placements.size(); ++i) {
            const Slot* slot = slotFor(placements[i].glyphIndex);
            if (!slot) {
                overflow = true;
                if (attempt == 0)
                    break;
                slots[i] = Slot{};
            } else {
                slots[i] = *slot;
            }
        }
        if (!overflow)
            break;
        if (attempt == 0)
            clear();
    }
    // UVs are computed last: the atlas may have grown while this string's glyphs were added.
    const float invW = 1.0f / static_cast<float>(m_width), invH = 1.0f / static_cast<float>(m_height);
    out.quads.reserve(placements.size());
    for (std::size_t i = 0; i < placements.size(); ++i) {
        const Placement& p = placements[i];
        const Slot& s = slots[i];
        GlyphQuad q;
        q.codePoint = p.codePoint;
        q.glyphIndex = p.glyphIndex;
        q.penX = static_cast<float>(p.penX);
        q.penY = static_cast<float>(p.penY);
        const double originX = std::round(p.penX);
        q.x0 = static_cast<float>(originX + s.left);
        q.y0 = static_cast<float>(p.penY - s.top);
        q.x1 = q.x0 + static_cast<float>(s.width);
        q.y1 = q.y0 + static_cast<float>(s.height);
        if (s.width == 0 || s.height == 0) {
            q.x0 = q.x1 = static_cast<float>(originX);
            q.y0 = q.y1 = static_cast<float>(p.penY);
        } else {
            q.atlasX = s.x;
            q.atlasY = s.y;
            q.atlasWidth = s.width;
            q.atlasHeight = s.height;
            q.u0 = static_cast<float>(s.x) * invW;
            q.v0 = static_cast<float>(s.y) * invH;
            q.u1 = static_cast<float>(s.x + s.width) * invW;
            q.v1 = static_cast<float>(s.y + s.height) * invH;
        }
        out.quads.push_back(q);
    }
    out.generation = m_generation;
    return out;
}

} // namespace ves
