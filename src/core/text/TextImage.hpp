#pragma once
// Standalone images of a laid-out label: the text coverage and a halo (the coverage dilated by a
// disc), in the same frame, so a caller draws "text with halo" as two textures at one position:
// first the halo in the halo colour, then the text. Independent of the atlas's later growth.
//
// The halo is a max filter over a disc with an anti-aliased rim rather than FreeType's stroker:
// it guarantees halo >= coverage at every pixel whatever the outline orientation or overlaps of
// the glyphs, and works on any coverage. Cost is O(ink pixels * radius^2), small for labels.
#include <cstdint>
#include <vector>

#include "core/text/GlyphAtlas.hpp"

namespace ves {

struct TextImage {
    int width = 0, height = 0; // device px; 0 x 0 when the text has no ink
    // Pen origin (start of the first baseline) in image px from the top-left corner: the image's
    // top-left goes at (labelOrigin.x - originX, labelOrigin.y - originY) on screen.
    int originX = 0, originY = 0;
    float haloRadius = 0;
    std::vector<std::uint8_t> coverage; // text coverage, width*height, row 0 = top
    std::vector<std::uint8_t> halo;     // dilated coverage, same size; halo >= coverage everywhere
};

inline constexpr float kMaxHaloRadius = 32.0f; // device px

// Copies the layout's glyphs out of `atlas` and adds a halo of `haloRadius` device px, with a
// margin so the halo is never clipped. The layout must be current (layout.generation ==
// atlas.generation()) and haloRadius finite in [0, kMaxHaloRadius]; else std::invalid_argument.
TextImage renderTextImage(const GlyphAtlas& atlas, const TextLayout& layout, float haloRadius);

// out(p) = max over offsets d of in(p + d) * w(|d|), w = clamp(radius + 0.5 - |d|, 0, 1) and
// w(0) = 1, so radius 0 returns the input unchanged. Pixels outside the image count as 0.
std::vector<std::uint8_t> dilateCoverage(const std::vector<std::uint8_t>& coverage, int width, int height,
                                         float radius);

} // namespace ves
