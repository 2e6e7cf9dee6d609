#include "core/raycast/LabelSmoothing.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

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

SmoothWordFormat smoothWordFormat(const std::vector<std::uint16_t>& labels)
{
    const auto highest = std::max_element(labels.begin(), labels.end());
    return highest == labels.end() || *highest < kCompactSmoothLabels ? SmoothWordFormat::Compact
                                                                      : SmoothWordFormat::Wide;
}

std::uint32_t compactShareCode(int share)
{
    // The inverse of compactShare over its 30 codes, once: packing asks for every voxel off the interior.
    static const std::array<std::int8_t, 256> kCodeOfShare = [] {
        std::array<std::int8_t, 256> codes;
        codes.fill(-1);
        for (std::uint32_t code = 0; code < 30; ++code)
            codes[static_cast<std::size_t>(compactShare(code))] = static_cast<std::int8_t>(code);
        return codes;
    }();
    if (share < 0 || share > 255 || kCodeOfShare[static_cast<std::size_t>(share)] < 0)
        throw std::invalid_argument("compactShareCode: " + std::to_string(share) +
                                    " is not a share ownLabelShare gives");
    return static_cast<std::uint32_t>(kCodeOfShare[static_cast<std::size_t>(share)]);
}

SmoothVoxel decodeSmoothVoxel(const std::uint32_t* words, SmoothWordFormat format)
{
    SmoothVoxel v;
    if (format == SmoothWordFormat::Wide) {
        v.label = smoothWordLabel(words[0], format);
        v.share = static_cast<int>((words[0] >> kSmoothShareShift) & 0xffu);
        v.interior = (words[0] & kSmoothInteriorBit) != 0;
        for (int a = 0; a < 3; ++a)
            v.difference[a] = smoothShareDifference(words[1], a);
        return v;
    }
    const std::uint32_t code = (words[0] >> kCompactShareShift) & 31u;
    v.label = smoothWordLabel(words[0], format);
    v.share = compactShare(code);
    v.interior = code == kCompactInteriorCode;
    for (int a = 0; a < 3; ++a) {
        // The 6-bit field sign-extended: shifted to the top, then arithmetically back down.
        const int top = 32 - kCompactDifferenceShift - kCompactDifferenceBits * (a + 1);
        const int steps = static_cast<std::int32_t>(words[0] << top) >> (32 - kCompactDifferenceBits);
        v.difference[a] = steps * (255.0 / kCompactDifferenceSteps);
    }
    return v;
}

std::vector<std::uint32_t> packSmoothLabels(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims,
                                            SmoothWordOrder order, SmoothWordFormat format)
{
    checkGrid(labels, dims, "packSmoothLabels");
    const bool compact = format == SmoothWordFormat::Compact;
    if (compact && smoothWordFormat(labels) != SmoothWordFormat::Compact)
        throw std::invalid_argument("packSmoothLabels: a label of " + std::to_string(kCompactSmoothLabels) +
                                    " or more needs the wide words");
    // Radius 2: the 3x3x3 neighbours' own 3x3x3 neighbourhoods all lie in the 5x5x5 box.
    const std::vector<std::uint8_t> masks = uniformMasks(labels, dims, true);
    const std::vector<std::uint8_t> share = ownLabelShare(labels, dims, masks);
    const auto index = [&dims](int x, int y, int z) {
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(dims.x) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims.y) * z);
    };
    const bool bricked = order == SmoothWordOrder::Bricked;
    // Words per slot: two, except the compact x-fastest order's one.
    const std::size_t perSlot = compact && !bricked ? 1 : 2;
    std::vector<std::uint32_t> packed(perSlot * (bricked ? smoothBrickedVoxelCount(dims) : labels.size()), 0u);
    // The bricked index's x terms, once (its y and z terms once per row).
    std::vector<std::size_t> xTerms(static_cast<std::size_t>(dims.x));
    for (int x = 0; x < dims.x; ++x)
        xTerms[static_cast<std::size_t>(x)] = bricked ? static_cast<std::size_t>(smoothBrickTerm(0, x, dims)) : 0;
    parallelFor(0, dims.z, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < dims.y; ++y) {
                const std::size_t yzTerm =
                    bricked ? static_cast<std::size_t>(smoothBrickTerm(1, y, dims) + smoothBrickTerm(2, z, dims)) : 0;
                for (int x = 0; x < dims.x; ++x) {
                    const std::size_t i = index(x, y, z);
                    const std::size_t to = bricked ? xTerms[static_cast<std::size_t>(x)] + yzTerm : i;
                    const std::uint16_t own = labels[i];
                    const bool interior = (masks[i] & kUniform2) != 0;
                    // The share of this voxel's label at a neighbour (clamped at the faces), 0..255.
                    const auto ownShareAt = [&](int xn, int yn, int zn) {
                        const std::size_t n = index(std::clamp(xn, 0, dims.x - 1), std::clamp(yn, 0, dims.y - 1),
                                                    std::clamp(zn, 0, dims.z - 1));
                        return labels[n] == own ? int(share[n]) : 255 - int(share[n]);
                    };
                    const int difference[3] = {ownShareAt(x + 1, y, z) - ownShareAt(x - 1, y, z),
                                               ownShareAt(x, y + 1, z) - ownShareAt(x, y - 1, z),
                                               ownShareAt(x, y, z + 1) - ownShareAt(x, y, z - 1)};
                    if (!compact) {
                        packed[2 * to] = own | (static_cast<std::uint32_t>(share[i]) << kSmoothShareShift) |
                                         (interior ? kSmoothInteriorBit : 0u);
                        std::uint32_t word = 0;
                        for (int a = 0; a < 3; ++a)
                            word |= static_cast<std::uint32_t>(difference[a] + kSmoothDifferenceOffset)
                                    << (kSmoothDifferenceBits * a);
                        packed[2 * to + 1] = word;
                        continue;
                    }
                    std::uint32_t word = own | (interior ? kCompactInteriorCode : compactShareCode(share[i]))
                                                   << kCompactShareShift;
                    for (int a = 0; a < 3; ++a) {
                        const long steps = std::lround(difference[a] * double(kCompactDifferenceSteps) / 255.0);
                        word |= (static_cast<std::uint32_t>(steps) & ((1u << kCompactDifferenceBits) - 1u))
                                << (kCompactDifferenceShift + kCompactDifferenceBits * a);
                    }
                    if (!bricked) {
                        packed[to] = word;
                        continue;
                    }
                    // Slot v: v's word, then its +x neighbour's (v's own again at the last x).
                    packed[2 * to] = word;
                    if (x > 0)
                        packed[2 * (xTerms[static_cast<std::size_t>(x - 1)] + yzTerm) + 1] = word;
                    if (x == dims.x - 1)
                        packed[2 * to + 1] = word;
                }
            }
    });
    return packed;
}

glm::ivec3 smoothBrickCounts(const glm::ivec3& dims)
{
    return (dims + (kSmoothBrickVoxels - 1)) / kSmoothBrickVoxels;
}

std::uint64_t smoothBrickedVoxelCount(const glm::ivec3& dims)
{
    const glm::ivec3 bricks = smoothBrickCounts(dims);
    return std::uint64_t(bricks.x) * std::uint64_t(bricks.y) * std::uint64_t(bricks.z) *
           std::uint64_t(kSmoothBrickVoxels * kSmoothBrickVoxels * kSmoothBrickVoxels);
}

std::uint64_t smoothBrickTerm(int axis, int v, const glm::ivec3& dims)
{
    assert(axis >= 0 && axis < 3);
    constexpr std::uint64_t brickVoxels = kSmoothBrickVoxels * kSmoothBrickVoxels * kSmoothBrickVoxels;
    const glm::ivec3 bricks = smoothBrickCounts(dims);
    // Per axis: the stride of a whole brick and of one voxel inside a brick.
    const std::uint64_t brickStride[3] = {brickVoxels, brickVoxels * std::uint64_t(bricks.x),
                                          brickVoxels * std::uint64_t(bricks.x) * std::uint64_t(bricks.y)};
    const std::uint64_t voxelStride[3] = {1, kSmoothBrickVoxels, kSmoothBrickVoxels * kSmoothBrickVoxels};
    return std::uint64_t(v >> kSmoothBrickShift) * brickStride[axis] +
           std::uint64_t(v & (kSmoothBrickVoxels - 1)) * voxelStride[axis];
}

std::uint64_t smoothBrickedIndex(const glm::ivec3& v, const glm::ivec3& dims)
{
    return smoothBrickTerm(0, v.x, dims) + smoothBrickTerm(1, v.y, dims) + smoothBrickTerm(2, v.z, dims);
}

} // namespace ves
