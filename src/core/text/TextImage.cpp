#include "core/text/TextImage.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ves {

namespace {
struct Tap {
    int dx, dy;
    int weight; // 0..256
};
} // namespace

std::vector<std::uint8_t> dilateCoverage(const std::vector<std::uint8_t>& coverage, int width, int height, float radius)
{
    if (width < 0 || height < 0 || coverage.size() != static_cast<std::size_t>(width) * height)
        throw std::invalid_argument("dilateCoverage: coverage size does not match " + std::to_string(width) + " x " +
                                    std::to_string(height));
    if (!std::isfinite(radius) || radius < 0.0f || radius > kMaxHaloRadius)
        throw std::invalid_argument("dilateCoverage: halo radius " + std::to_string(radius) + " is not in [0, " +
                                    std::to_string(kMaxHaloRadius) + "] device px");
    std::vector<std::uint8_t> out = coverage;
    const int reach = static_cast<int>(std::ceil(radius + 0.5f));
    std::vector<Tap> taps;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            if (dx == 0 && dy == 0)
                continue;
            const float w = std::clamp(radius + 0.5f - std::hypot(float(dx), float(dy)), 0.0f, 1.0f);
            if (w > 0.0f)
                taps.push_back({dx, dy, static_cast<int>(std::lround(w * 256.0f))});
        }
    if (taps.empty())
        return out;
    // Splat each inked pixel over the disc: text is sparse, so this beats gathering at every pixel.
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int c = coverage[static_cast<std::size_t>(y) * width + x];
            if (c == 0)
                continue;
            for (const Tap& t : taps) {
                const int tx = x + t.dx, ty = y + t.dy;
                if (tx < 0 || ty < 0 || tx >= width || ty >= height)
                    continue;
                std::uint8_t& o = out[static_cast<std::size_t>(ty) * width + tx];
                o = std::max(o, static_cast<std::uint8_t>((c * t.weight + 128) >> 8));
            }
        }
    return out;
}

TextImage renderTextImage(const GlyphAtlas& atlas, const TextLayout& layout, float haloRadius)
{
    if (layout.generation != atlas.generation())
        throw std::invalid_argument("renderTextImage: the layout is stale (atlas generation " +
                                    std::to_string(atlas.generation()) + ", layout " +
                                    std::to_string(layout.generation) + "); lay the text out again");
    if (!std::isfinite(haloRadius) || haloRadius < 0.0f || haloRadius > kMaxHaloRadius)
        throw std::invalid_argument("renderTextImage: halo radius " + std::to_string(haloRadius) + " is not in [0, " +
                                    std::to_string(kMaxHaloRadius) + "] device px");
    TextImage image;
    image.haloRadius = haloRadius;
    int minX = INT_MAX, minY = INT_MAX, maxX = INT_MIN, maxY = INT_MIN;
    for (const GlyphQuad& q : layout.quads)
        if (!q.empty()) {
            minX = std::min(minX, static_cast<int>(q.x0));
            minY = std::min(minY, static_cast<int>(q.y0));
            maxX = std::max(maxX, static_cast<int>(q.x1));
            maxY = std::max(maxY, static_cast<int>(q.y1));
        }
    if (minX > maxX)
        return image;
    const int margin = static_cast<int>(std::ceil(haloRadius + 0.5f));
    image.width = maxX - minX + 2 * margin;
    image.height = maxY - minY + 2 * margin;
    image.originX = margin - minX;
    image.originY = margin - minY;
    image.coverage.assign(static_cast<std::size_t>(image.width) * image.height, 0);
    const std::vector<std::uint8_t>& atlasPixels = atlas.pixels();
    for (const GlyphQuad& q : layout.quads) {
        if (q.empty())
            continue;
        const int ox = static_cast<int>(q.x0) + image.originX, oy = static_cast<int>(q.y0) + image.originY;
        for (int r = 0; r < q.atlasHeight; ++r)
            for (int c = 0; c < q.atlasWidth; ++c) {
                const std::uint8_t src =
                    atlasPixels[static_cast<std::size_t>(q.atlasY + r) * atlas.width() + q.atlasX + c];
                std::uint8_t& dst = image.coverage[static_cast<std::size_t>(oy + r) * image.width + ox + c];
                dst = std::max(dst, src); // overlapping glyphs (kerned pairs) take the larger coverage
            }
    }
    image.halo = dilateCoverage(image.coverage, image.width, image.height, haloRadius);
    return image;
}

} // namespace ves
