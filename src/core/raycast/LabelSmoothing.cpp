#include "core/raycast/LabelSmoothing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/raycast/BoxFilter.hpp"
#include "core/util/ParallelFor.hpp"

namespace ves {

namespace {

void checkGrid(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims, const char* what)
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0 ||
        labels.size() != static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * dims.z)
        throw std::invalid_argument(std::string(what) + ": label count does not match the dimensions");
}

// Per voxel, bit 0: every voxel within Chebyshev distance 1 has its label; bit 1: within 2 (clamped
// at the faces). The box minimum equals the maximum exactly where the box holds one label; the
// radius-2 boxes are radius-1 boxes filtered once more.
constexpr std::uint8_t kUniform1 = 1, kUniform2 = 2;

std::vector<std::uint8_t> uniformMasks(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims, bool radius2)
{
    std::vector<std::uint16_t> low = labels, high = labels;
    std::vector<std::uint8_t> masks(labels.size(), 0);
    const auto mark = [&](std::uint8_t bit) {
        parallelFor(0, dims.z, [&](int z0, int z1) {
            const std::size_t plane = static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y);
            for (std::size_t i = plane * static_cast<std::size_t>(z0); i < plane * static_cast<std::size_t>(z1); ++i)
                masks[i] |= low[i] == high[i] ? bit : 0;
        });
    };
    boxfilter::filterInPlace(low, dims, 1, boxfilter::Min<std::uint16_t>{});
    boxfilter::filterInPlace(high, dims, 1, boxfilter::Max<std::uint16_t>{});
    mark(kUniform1);
    if (radius2) {
        boxfilter::filterInPlace(low, dims, 1, boxfilter::Min<std::uint16_t>{});
        boxfilter::filterInPlace(high, dims, 1, boxfilter::Max<std::uint16_t>{});
        mark(kUniform2);
    }
    return masks;
}

// ownLabelShare given the radius-1 uniformity (bit 0 of `masks`).
std::vector<std::uint8_t> ownLabelShare(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims,
                                        const std::vector<std::uint8_t>& masks)
{
    const auto index = [&dims](int x, int y, int z) {
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(dims.x) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims.y) * z);
    };
    static constexpr int kWeights[3] = {1, 2, 1}; // total 4 per axis, 64 in all
    // A voxel whose whole 3x3x3 neighbourhood is its own has share 255 without the weighted sum;
    // only the voxels next to a boundary pay for the 27 terms.
    std::vector<std::uint8_t> share(labels.size(), 255);
    parallelFor(0, dims.z, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    if (masks[index(x, y, z)] & kUniform1)
                        continue;
                    const std::uint16_t own = labels[index(x, y, z)];
                    int same = 0;
                    for (int k = -1; k <= 1; ++k)
                        for (int j = -1; j <= 1; ++j)
                            for (int i = -1; i <= 1; ++i) {
                                const int xi = std::clamp(x + i, 0, dims.x - 1);
                                const int yj = std::clamp(y + j, 0, dims.y - 1);
                                const int zk = std::clamp(z + k, 0, dims.z - 1);
                                if (labels[index(xi, yj, zk)] == own)
                                    same += kWeights[i + 1] * kWeights[j + 1] * kWeights[k + 1];
                            }
                    // At least kMinOwnShare: a voxel always stays inside its own label's 0.5 surface,
                    // so structures one voxel thin do not vanish in the blur.
                    share[index(x, y, z)] =
                        static_cast<std::uint8_t>(std::max<long>(std::lround(same * 255.0 / 64.0), kMinOwnShare));
                }
    });
    return share;
}

} // namespace

std::vector<bool> uniformNeighbourhood(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims, int radius)
{
    checkGrid(labels, dims, "uniformNeighbourhood");
    std::vector<std::uint16_t> low = labels, high = labels;
    boxfilter::filterInPlace(low, dims, radius, boxfilter::Min<std::uint16_t>{});
    boxfilter::filterInPlace(high, dims, radius, boxfilter::Max<std::uint16_t>{});
    std::vector<bool> uniform(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i)
        uniform[i] = low[i] == high[i];
    return uniform;
}

std::vector<std::uint8_t> ownLabelShare(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims)
{
    checkGrid(labels, dims, "ownLabelShare");
    return ownLabelShare(labels, dims, uniformMasks(labels, dims, false));
}

std::vector<std::uint32_t> packSmoothLabels(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims)
{
    checkGrid(labels, dims, "packSmoothLabels");
    // Radius 2: the 3x3x3 neighbours' own 3x3x3 neighbourhoods all lie in the 5x5x5 box.
    const std::vector<std::uint8_t> masks = uniformMasks(labels, dims, true);
    const std::vector<std::uint8_t> share = ownLabelShare(labels, dims, masks);
    const auto index = [&dims](int x, int y, int z) {
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(dims.x) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims.y) * z);
    };
    std::vector<std::uint32_t> packed(2 * labels.size());
    parallelFor(0, dims.z, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    const std::size_t i = index(x, y, z);
                    const std::uint16_t own = labels[i];
                    packed[2 * i] = own | (static_cast<std::uint32_t>(share[i]) << kSmoothShareShift) |
                                    ((masks[i] & kUniform2) ? kSmoothInteriorBit : 0u);
                    // The share of this voxel's label at a neighbour (clamped at the faces), 0..255.
                    const auto ownShareAt = [&](int xn, int yn, int zn) {
                        const std::size_t n = index(std::clamp(xn, 0, dims.x - 1), std::clamp(yn, 0, dims.y - 1),
                                                    std::clamp(zn, 0, dims.z - 1));
                        return labels[n] == own ? int(share[n]) : 255 - int(share[n]);
                    };
                    const int difference[3] = {ownShareAt(x + 1, y, z) - ownShareAt(x - 1, y, z),
                                               ownShareAt(x, y + 1, z) - ownShareAt(x, y - 1, z),
                                               ownShareAt(x, y, z + 1) - ownShareAt(x, y, z - 1)};
                    std::uint32_t word = 0;
                    for (int a = 0; a < 3; ++a)
                        word |= static_cast<std::uint32_t>(difference[a] + kSmoothDifferenceOffset)
                                << (kSmoothDifferenceBits * a);
                    packed[2 * i + 1] = word;
                }
    });
    return packed;
}

} // namespace ves
