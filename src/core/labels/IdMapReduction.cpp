#include "core/labels/IdMapReduction.hpp"

#include <stdexcept>
#include <string>
#include <unordered_map>

namespace ves {

namespace {

// `uniform`: every pixel of the block is foreground with id `firstId`; `any`: some pixel is
// foreground. Branch-free over the block.
struct BlockScan {
    bool uniform = true;
    bool any = false;
};

BlockScan scanBlock(const std::uint8_t* fg, const std::uint32_t* ids, std::size_t stride, int width, int height,
                    std::uint32_t firstId)
{
    unsigned uniform = 1, any = 0;
    for (int y = 0; y < height; ++y, fg += stride, ids += stride)
        for (int x = 0; x < width; ++x) {
            const unsigned f = fg[x] != 0;
            uniform &= f & static_cast<unsigned>(ids[x] == firstId);
            any |= f;
        }
    return {uniform != 0, any != 0};
}

template <int F>
BlockScan scanFixedBlock(const std::uint8_t* fg, const std::uint32_t* ids, std::size_t stride, std::uint32_t firstId)
{
    unsigned uniform = 1, any = 0;
    for (int y = 0; y < F; ++y, fg += stride, ids += stride)
        for (int x = 0; x < F; ++x) {
            const unsigned f = fg[x] != 0;
            uniform &= f & static_cast<unsigned>(ids[x] == firstId);
            any |= f;
        }
    return {uniform != 0, any != 0};
}

// Full factor x factor block; the common factors get unrolled loops.
BlockScan scanFullBlock(const std::uint8_t* fg, const std::uint32_t* ids, std::size_t stride, int factor,
                        std::uint32_t firstId)
{
    switch (factor) {
    case 1:
        return {fg[0] != 0, fg[0] != 0};
    case 2:
        return scanFixedBlock<2>(fg, ids, stride, firstId);
    case 4:
        return scanFixedBlock<4>(fg, ids, stride, firstId);
    default:
        return scanBlock(fg, ids, stride, factor, factor, firstId);
    }
}

} // namespace

ReducedIdMap reduceIdMap(const IdImage& image, const std::vector<std::uint32_t>& segments, int factor)
{
    validateIdImage(image, "reduceIdMap");
    if (factor < 1 || factor > 64)
        throw std::invalid_argument("reduceIdMap: reduction factor " + std::to_string(factor) + " outside [1, 64]");
    std::unordered_map<std::uint32_t, std::uint32_t> indexOf;
    indexOf.reserve(segments.size() * 2);
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (!indexOf.emplace(segments[i], static_cast<std::uint32_t>(i)).second)
            throw std::invalid_argument("reduceIdMap: segment " + std::to_string(segments[i]) + " requested twice");

    ReducedIdMap map;
    map.factor = factor;
    map.width = (image.width + factor - 1) / factor;
    map.height = (image.height + factor - 1) / factor;
    map.cells.assign(static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height),
                     ReducedIdMap::kBackground);
    map.areaPx.assign(segments.size(), 0);
    map.firstPixelPx.assign(segments.size(), glm::ivec2(-1));

    // Id -> dense value, with a one-entry cache: neighbouring pixels almost always share an id.
    std::uint32_t cachedId = 0, cachedValue = ReducedIdMap::kOtherTissue;
    bool cacheValid = false;
    const auto valueOf = [&](std::uint32_t id) {
        if (!cacheValid || id != cachedId) {
            const auto it = indexOf.find(id);
            cachedId = id;
            cachedValue = it == indexOf.end() ? ReducedIdMap::kOtherTissue : it->second;
            cacheValid = true;
        }
        return cachedValue;
    };
    const std::size_t w = static_cast<std::size_t>(image.width);
    std::vector<std::uint32_t> blockIds;
    std::vector<glm::ivec2> blockPixels;
    blockIds.reserve(static_cast<std::size_t>(factor) * factor);
    blockPixels.reserve(blockIds.capacity());
    for (int cy = 0; cy < map.height; ++cy) {
        const int y0 = cy * factor, y1 = std::min(image.height, y0 + factor);
        for (int cx = 0; cx < map.width; ++cx) {
            const int x0 = cx * factor, x1 = std::min(image.width, x0 + factor);
            // Fast path first: most blocks are all background or all one foreground id. Branch-free
            // scan: `uniform` = every pixel foreground with the first pixel's id, `any` = some foreground.
            const std::size_t first = static_cast<std::size_t>(y0) * w + static_cast<std::size_t>(x0);
            const std::uint32_t firstId = image.segmentIds[first];
            const BlockScan scan = x1 - x0 == factor && y1 - y0 == factor
                                       ? scanFullBlock(image.foreground.data() + first, image.segmentIds.data() + first,
                                                       w, factor, firstId)
                                       : scanBlock(image.foreground.data() + first, image.segmentIds.data() + first, w,
                                                   x1 - x0, y1 - y0, firstId);
            const bool uniform = scan.uniform, any = scan.any;
            if (!any)
                continue;
            const glm::ivec2 firstPx{x0, y0}; // foreground when uniform
            const std::size_t fgCount = static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0);
            blockIds.clear();
            blockPixels.clear();
            if (!uniform)
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x) {
                        const std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
                        if (image.foreground[i]) {
                            blockIds.push_back(image.segmentIds[i]);
                            blockPixels.push_back({x, y});
                        }
                    }
            std::uint32_t modeId = firstId; // replaced by the mode below when not uniform
            if (uniform) {
                const std::uint32_t v = valueOf(modeId);
                if (v < segments.size()) {
                    if (map.areaPx[v] == 0)
                        map.firstPixelPx[v] = firstPx;
                    map.areaPx[v] += static_cast<std::int64_t>(fgCount);
                }
            } else {
                // Mode; counting only later occurrences peaks at an id's first occurrence, so ties
                // go to the id met first in row-major order.
                std::size_t best = 0;
                for (std::size_t a = 0; a < blockIds.size(); ++a) {
                    std::size_t count = 0;
                    for (std::size_t b = a; b < blockIds.size(); ++b)
                        count += blockIds[b] == blockIds[a];
                    if (count > best) {
                        best = count;
                        modeId = blockIds[a];
                    }
                    const std::uint32_t v = valueOf(blockIds[a]);
                    if (v < segments.size()) {
                        if (map.areaPx[v] == 0)
                            map.firstPixelPx[v] = blockPixels[a];
                        ++map.areaPx[v];
                    }
                }
            }
            map.cells[static_cast<std::size_t>(cy) * static_cast<std::size_t>(map.width) +
                      static_cast<std::size_t>(cx)] = valueOf(modeId);
        }
    }
    return map;
}

} // namespace ves
