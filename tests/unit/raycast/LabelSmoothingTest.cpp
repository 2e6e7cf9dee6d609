#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/raycast/LabelSmoothing.hpp"

using namespace ves;

TEST(LabelSmoothing, OwnShareFallsOffBinomiallyAtAPlanarBoundary)
{
    const glm::ivec3 dims(6, 4, 3);
    std::vector<std::uint16_t> labels(6 * 4 * 3, 0);
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 3; x < 6; ++x)
                labels[static_cast<std::size_t>(x + 6 * (y + 4 * z))] = 5;
    const std::vector<std::uint8_t> share = ownLabelShare(labels, dims);
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 4; ++y) {
            const auto at = [&](int x) { return share[static_cast<std::size_t>(x + 6 * (y + 4 * z))]; };
            EXPECT_EQ(at(0), 255); // the face clamp repeats the own label
            EXPECT_EQ(at(1), 255); // the 1-2-1 weights do not reach the other side
            EXPECT_EQ(at(2), 191); // 3/4 of the weights on its own side
            EXPECT_EQ(at(3), 191);
            EXPECT_EQ(at(4), 255);
            EXPECT_EQ(at(5), 255);
        }
}

TEST(LabelSmoothing, SingleVoxelAndUniformVolumes)
{
    EXPECT_EQ(ownLabelShare({7}, {1, 1, 1}), std::vector<std::uint8_t>{255});
    std::vector<std::uint16_t> labels(27, 0);
    labels[13] = 1; // the centre voxel alone
    const std::vector<std::uint8_t> share = ownLabelShare(labels, {3, 3, 3});
    // (2/4)^3 of the weight is its own, raised to the minimum: a lone voxel keeps its surface.
    EXPECT_EQ(share[13], kMinOwnShare);
    EXPECT_GT(kMinOwnShare, 128);
    EXPECT_THROW(ownLabelShare(labels, {3, 3, 2}), std::invalid_argument);
    EXPECT_THROW(ownLabelShare({}, {0, 1, 1}), std::invalid_argument);
}

namespace {

// Random blobs of a few labels: boundaries in every direction, thin parts, faces touched.
std::vector<std::uint16_t> randomLabels(const glm::ivec3& dims, unsigned seed)
{
    std::vector<std::uint16_t> labels(static_cast<std::size_t>(dims.x) * dims.y * dims.z, 0);
    unsigned state = seed;
    const auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return state >> 8;
    };
    for (int blob = 0; blob < 6; ++blob) {
        const glm::vec3 c(next() % dims.x, next() % dims.y, next() % dims.z);
        const float r = 1.0f + static_cast<float>(next() % 40) / 10.0f;
        const auto label = static_cast<std::uint16_t>(1 + next() % 4);
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x)
                    if (glm::length(glm::vec3(x, y, z) - c) <= r)
                        labels[static_cast<std::size_t>(x + dims.x * (y + dims.y * z))] = label;
    }
    return labels;
}

} // namespace

// The separable box test against the definition: every voxel within the radius, clamped.
TEST(LabelSmoothing, UniformNeighbourhoodMatchesBruteForce)
{
    const glm::ivec3 dims(13, 9, 11);
    const std::vector<std::uint16_t> labels = randomLabels(dims, 7);
    const auto at = [&](int x, int y, int z) {
        return labels[static_cast<std::size_t>(
            std::clamp(x, 0, dims.x - 1) +
            dims.x * (std::clamp(y, 0, dims.y - 1) + dims.y * std::clamp(z, 0, dims.z - 1)))];
    };
    for (int radius : {0, 1, 2, 3}) {
        const std::vector<bool> uniform = uniformNeighbourhood(labels, dims, radius);
        int uniformCount = 0, mixedCount = 0;
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    bool expected = true;
                    for (int k = -radius; k <= radius; ++k)
                        for (int j = -radius; j <= radius; ++j)
                            for (int i = -radius; i <= radius; ++i)
                                expected = expected && at(x + i, y + j, z + k) == at(x, y, z);
                    const bool got = uniform[static_cast<std::size_t>(x + dims.x * (y + dims.y * z))];
                    ASSERT_EQ(got, expected) << "radius " << radius << " at " << x << "," << y << "," << z;
                    (expected ? uniformCount : mixedCount)++;
                }
        if (radius > 0) {
            EXPECT_GT(uniformCount, 0) << radius; // the volume tests both answers
            EXPECT_GT(mixedCount, 0) << radius;
        }
    }
}

// The shortcut for uniform neighbourhoods changes no share: the full weighted sum, written out.
TEST(LabelSmoothing, OwnShareMatchesTheWeightedSumEverywhere)
{
    const glm::ivec3 dims(12, 10, 9);
    const std::vector<std::uint16_t> labels = randomLabels(dims, 11);
    const std::vector<std::uint8_t> share = ownLabelShare(labels, dims);
    const int w[3] = {1, 2, 1};
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                const std::size_t c = static_cast<std::size_t>(x + dims.x * (y + dims.y * z));
                double same = 0;
                for (int k = 0; k < 3; ++k)
                    for (int j = 0; j < 3; ++j)
                        for (int i = 0; i < 3; ++i) {
                            const int xi = std::clamp(x + i - 1, 0, dims.x - 1),
                                      yj = std::clamp(y + j - 1, 0, dims.y - 1),
                                      zk = std::clamp(z + k - 1, 0, dims.z - 1);
                            if (labels[static_cast<std::size_t>(xi + dims.x * (yj + dims.y * zk))] == labels[c])
                                same += w[i] * w[j] * w[k];
                        }
                const long expected = std::max<long>(std::lround(same / 64.0 * 255.0), kMinOwnShare);
                ASSERT_EQ(share[c], expected) << x << "," << y << "," << z;
            }
}

// The interior bit promises that a sample whose nearest voxel carries it has membership exactly 1:
// all 27 neighbours hold the same label with share 255. Voxels next to another label never carry it.
TEST(LabelSmoothing, InteriorBitOnlyWhereTheNeighbourhoodIsWhole)
{
    const glm::ivec3 dims(16, 14, 12);
    const std::vector<std::uint16_t> labels = randomLabels(dims, 3);
    const std::vector<std::uint32_t> packed =
        packSmoothLabels(labels, dims, SmoothWordOrder::XFastest, SmoothWordFormat::Wide);
    const auto word = [&](int x, int y, int z) {
        return packed[2 * static_cast<std::size_t>(
                              std::clamp(x, 0, dims.x - 1) +
                              dims.x * (std::clamp(y, 0, dims.y - 1) + dims.y * std::clamp(z, 0, dims.z - 1)))];
    };
    int interior = 0;
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                const std::uint32_t w = word(x, y, z);
                EXPECT_EQ(w & kSmoothLabelMask, labels[static_cast<std::size_t>(x + dims.x * (y + dims.y * z))]);
                bool whole = true;
                for (int k = -1; k <= 1; ++k)
                    for (int j = -1; j <= 1; ++j)
                        for (int i = -1; i <= 1; ++i) {
                            const std::uint32_t n = word(x + i, y + j, z + k);
                            whole = whole && (n & kSmoothLabelMask) == (w & kSmoothLabelMask) &&
                                    ((n >> kSmoothShareShift) & 0xffu) == 255u;
                        }
                if (w & kSmoothInteriorBit) {
                    ++interior;
                    EXPECT_TRUE(whole) << x << "," << y << "," << z;
                }
            }
    EXPECT_GT(interior, 0);
    // A single voxel of another label removes the bit from its 5x5x5 box and nowhere else.
    std::vector<std::uint16_t> one(static_cast<std::size_t>(9 * 9 * 9), 2);
    one[static_cast<std::size_t>(4 + 9 * (4 + 9 * 4))] = 3;
    const std::vector<std::uint32_t> p =
        packSmoothLabels(one, {9, 9, 9}, SmoothWordOrder::XFastest, SmoothWordFormat::Wide);
    EXPECT_FALSE(p[2 * static_cast<std::size_t>(2 + 9 * (2 + 9 * 2))] & kSmoothInteriorBit);
    EXPECT_FALSE(p[2 * static_cast<std::size_t>(6 + 9 * (4 + 9 * 3))] & kSmoothInteriorBit);
    EXPECT_TRUE(p[2 * static_cast<std::size_t>(1 + 9 * (4 + 9 * 4))] & kSmoothInteriorBit);
}

// The second word holds, per axis, the central difference of the voxel's own label's share over its
// two neighbours, in 1/255 units. The oracle recomputes the shares from their definition
// (ownLabelShare) and takes the differences here, with the other label's share as 255 - its own.
TEST(LabelSmoothing, SecondWordHoldsOwnShareDifferences)
{
    const glm::ivec3 dims(11, 9, 7);
    const std::vector<std::uint16_t> labels = randomLabels(dims, 4);
    const std::vector<std::uint8_t> share = ownLabelShare(labels, dims);
    const std::vector<std::uint32_t> packed =
        packSmoothLabels(labels, dims, SmoothWordOrder::XFastest, SmoothWordFormat::Wide);
    ASSERT_EQ(packed.size(), 2 * labels.size());
    const auto at = [&](int x, int y, int z) {
        return static_cast<std::size_t>(std::clamp(x, 0, dims.x - 1) +
                                        dims.x *
                                            (std::clamp(y, 0, dims.y - 1) + dims.y * std::clamp(z, 0, dims.z - 1)));
    };
    int nonZero = 0;
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                const std::size_t i = at(x, y, z);
                const auto ownShare = [&](std::size_t n) {
                    return labels[n] == labels[i] ? int(share[n]) : 255 - int(share[n]);
                };
                const int expected[3] = {ownShare(at(x + 1, y, z)) - ownShare(at(x - 1, y, z)),
                                         ownShare(at(x, y + 1, z)) - ownShare(at(x, y - 1, z)),
                                         ownShare(at(x, y, z + 1)) - ownShare(at(x, y, z - 1))};
                EXPECT_EQ(packed[2 * i] >> kSmoothShareShift & 0xffu, share[i]);
                for (int a = 0; a < 3; ++a) {
                    ASSERT_EQ(smoothShareDifference(packed[2 * i + 1], a), expected[a]) << x << "," << y << "," << z;
                    nonZero += expected[a] != 0;
                }
                EXPECT_EQ(packed[2 * i + 1] >> (3 * kSmoothDifferenceBits), 0u);
            }
    EXPECT_GT(nonZero, 0);
    // The extremes fit: a share step from 0 to 255 across a voxel (a 1-voxel sheet between two
    // labels cannot reach it, but the field is clamped to 9 bits either way).
    for (int d : {-255, -1, 0, 1, 255}) {
        const std::uint32_t word = static_cast<std::uint32_t>(d + kSmoothDifferenceOffset) << kSmoothDifferenceBits;
        EXPECT_EQ(smoothShareDifference(word, 1), d);
        EXPECT_EQ(smoothShareDifference(word, 0), -kSmoothDifferenceOffset);
    }
}

// The GPU's bricked order against indices worked out by hand: a 20x9x17 grid is 3x2x3 bricks of
// 8^3 voxels (9216 slots; different brick counts along x and y, so that a stride taken from the
// wrong axis shows); voxel (19, 8, 16) is voxel (3, 0, 0) of brick (2, 1, 2), brick 17.
TEST(LabelSmoothing, BrickedIndexMatchesHandWorkedIndices)
{
    const glm::ivec3 dims(20, 9, 17);
    EXPECT_EQ(smoothBrickCounts(dims), glm::ivec3(3, 2, 3));
    EXPECT_EQ(smoothBrickedVoxelCount(dims), 9216u);
    EXPECT_EQ(smoothBrickedIndex({0, 0, 0}, dims), 0u);
    EXPECT_EQ(smoothBrickedIndex({3, 5, 7}, dims), 3u + 8 * 5 + 64 * 7);
    EXPECT_EQ(smoothBrickedIndex({8, 0, 0}, dims), 512u);
    EXPECT_EQ(smoothBrickedIndex({0, 8, 0}, dims), 3u * 512);
    EXPECT_EQ(smoothBrickedIndex({0, 0, 8}, dims), 6u * 512);
    EXPECT_EQ(smoothBrickedIndex({19, 8, 16}, dims), (2u + 3 * (1 + 2 * 2)) * 512 + 3);
    EXPECT_EQ(smoothBrickedIndex({12, 3, 9}, dims), (1u + 3 * (0 + 2 * 1)) * 512 + 4 + 8 * 3 + 64 * 1);
    EXPECT_EQ(smoothBrickedVoxelCount({16, 16, 8}), 16u * 16 * 8); // whole bricks: no padding
    EXPECT_EQ(smoothBrickedVoxelCount({1, 1, 1}), 512u);
}

// The bricked words are the x-fastest words, each voxel's two moved to its bricked slot, the
// padding 0; both orders refuse a label count that does not match the grid.
TEST(LabelSmoothing, BrickedWordsAreTheXFastestWordsPermuted)
{
    const glm::ivec3 dims(20, 9, 17);
    std::vector<std::uint16_t> labels(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
    for (std::size_t i = 0; i < labels.size(); ++i)
        labels[i] = static_cast<std::uint16_t>((i * 7919u) % 5u); // many boundaries, every word different
    const std::vector<std::uint32_t> words =
        packSmoothLabels(labels, dims, SmoothWordOrder::XFastest, SmoothWordFormat::Wide);
    const std::vector<std::uint32_t> bricked =
        packSmoothLabels(labels, dims, SmoothWordOrder::Bricked, SmoothWordFormat::Wide);
    ASSERT_EQ(words.size(), 2 * labels.size());
    ASSERT_EQ(bricked.size(), 2 * smoothBrickedVoxelCount(dims));
    std::vector<bool> used(smoothBrickedVoxelCount(dims), false);
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                const std::size_t from = static_cast<std::size_t>(x + dims.x * (y + dims.y * z));
                const std::uint64_t to = smoothBrickedIndex({x, y, z}, dims);
                ASSERT_LT(to, used.size());
                EXPECT_FALSE(used[to]) << "two voxels in one slot at " << x << "," << y << "," << z;
                used[to] = true;
                EXPECT_EQ(bricked[2 * to], words[2 * from]);
                EXPECT_EQ(bricked[2 * to + 1], words[2 * from + 1]);
            }
    for (std::size_t slot = 0; slot < used.size(); ++slot)
        if (!used[slot]) {
            EXPECT_EQ(bricked[2 * slot], 0u);
            EXPECT_EQ(bricked[2 * slot + 1], 0u);
        }
    labels.pop_back();
    EXPECT_THROW(packSmoothLabels(labels, dims, SmoothWordOrder::Bricked, SmoothWordFormat::Wide),
                 std::invalid_argument);
    EXPECT_THROW(packSmoothLabels({}, {0, 1, 1}, SmoothWordOrder::Bricked, SmoothWordFormat::Compact),
                 std::invalid_argument);
}

// The format rule: compact while every dense label fits its 9 bits.
TEST(LabelSmoothing, CompactWordsWhileEveryLabelIsBelow512)
{
    EXPECT_EQ(smoothWordFormat({0, 3, 511}), SmoothWordFormat::Compact);
    EXPECT_EQ(smoothWordFormat({0, 512, 3}), SmoothWordFormat::Wide);
    EXPECT_EQ(smoothWordFormat({}), SmoothWordFormat::Compact);
    const std::vector<std::uint16_t> tooMany = {512, 0};
    EXPECT_THROW(packSmoothLabels(tooMany, {2, 1, 1}, SmoothWordOrder::XFastest, SmoothWordFormat::Compact),
                 std::invalid_argument);
    EXPECT_NO_THROW(packSmoothLabels(tooMany, {2, 1, 1}, SmoothWordOrder::XFastest, SmoothWordFormat::Wide));
}

// Every share ownLabelShare can give (round(n * 255 / 64) for n own weights of 64, at least
// kMinOwnShare) has its own code, and the code gives it back; nothing else has a code.
TEST(LabelSmoothing, CompactShareCodesAreLossless)
{
    std::vector<int> shares;
    for (int n = 0; n <= 64; ++n)
        shares.push_back(std::max(static_cast<int>(std::lround(n * 255.0 / 64.0)), kMinOwnShare));
    std::sort(shares.begin(), shares.end());
    shares.erase(std::unique(shares.begin(), shares.end()), shares.end());
    ASSERT_EQ(shares.size(), 30u);
    std::vector<std::uint32_t> codes;
    for (const int share : shares) {
        const std::uint32_t code = compactShareCode(share);
        EXPECT_LT(code, kCompactInteriorCode);
        EXPECT_EQ(compactShare(code), share) << "code " << code;
        codes.push_back(code);
    }
    EXPECT_EQ(std::set<std::uint32_t>(codes.begin(), codes.end()).size(), shares.size());
    EXPECT_EQ(compactShare(kCompactInteriorCode), 255);
    for (const int other : {0, 139, 141, 142, 144, 254, 256})
        EXPECT_THROW(compactShareCode(other), std::invalid_argument) << other;
}

// A compact word assembled by hand from the layout: label, share code, then the three 6-bit
// differences in two's complement, x lowest.
TEST(LabelSmoothing, CompactWordDecodesByItsLayout)
{
    const std::uint32_t word = 300u | (5u << 9) | ((64u - 31u) << 14) | (17u << 20) | (31u << 26);
    const SmoothVoxel v = decodeSmoothVoxel(&word, SmoothWordFormat::Compact);
    EXPECT_EQ(v.label, 300);
    EXPECT_EQ(v.share, 159); // round(40 * 255 / 64) = round(159.375)
    EXPECT_FALSE(v.interior);
    EXPECT_DOUBLE_EQ(v.difference.x, -255.0);
    EXPECT_DOUBLE_EQ(v.difference.y, 17.0 * 255.0 / 31.0);
    EXPECT_DOUBLE_EQ(v.difference.z, 255.0);
    const std::uint32_t interior = 511u | (31u << 9);
    const SmoothVoxel inside = decodeSmoothVoxel(&interior, SmoothWordFormat::Compact);
    EXPECT_EQ(inside.label, 511);
    EXPECT_EQ(inside.share, 255);
    EXPECT_TRUE(inside.interior);
    EXPECT_EQ(inside.difference, glm::dvec3(0.0));
}

// The compact words say what the wide ones say (the wide ones are checked against the definition
// above): the same label, share and interior flag, the differences within half a step of 255/31.
TEST(LabelSmoothing, CompactWordsAreTheWideWordsRounded)
{
    const glm::ivec3 dims(19, 14, 11);
    std::vector<std::uint16_t> labels = randomLabels(dims, 7u);
    labels[5] = 511; // the largest compact label, next to others
    const std::vector<std::uint32_t> wide =
        packSmoothLabels(labels, dims, SmoothWordOrder::XFastest, SmoothWordFormat::Wide);
    const std::vector<std::uint32_t> compact =
        packSmoothLabels(labels, dims, SmoothWordOrder::XFastest, SmoothWordFormat::Compact);
    ASSERT_EQ(compact.size(), labels.size());
    int rounded = 0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const SmoothVoxel a = decodeSmoothVoxel(&wide[2 * i], SmoothWordFormat::Wide);
        const SmoothVoxel b = decodeSmoothVoxel(&compact[i], SmoothWordFormat::Compact);
        ASSERT_EQ(a.label, labels[i]);
        EXPECT_EQ(b.label, a.label) << i;
        EXPECT_EQ(b.share, a.share) << i;
        EXPECT_EQ(b.interior, a.interior) << i;
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_LE(std::abs(b.difference[axis] - a.difference[axis]), 0.5 * 255.0 / 31.0 + 1e-9) << i;
            rounded += b.difference[axis] != a.difference[axis];
        }
    }
    EXPECT_GT(rounded, 0); // the grid has boundaries whose differences are not multiples of 255/31
}

// The GPU's compact texels: at each voxel's bricked slot its word and its +x neighbour's (its own
// again at the last x), so that one fetch gives a sample's two x corners; the padding is 0.
TEST(LabelSmoothing, CompactBrickedTexelsHoldAVoxelAndItsXNeighbour)
{
    const glm::ivec3 dims(20, 9, 17);
    std::vector<std::uint16_t> labels(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
    for (std::size_t i = 0; i < labels.size(); ++i)
        labels[i] = static_cast<std::uint16_t>((i * 7919u) % 5u);
    const std::vector<std::uint32_t> words =
        packSmoothLabels(labels, dims, SmoothWordOrder::XFastest, SmoothWordFormat::Compact);
    const std::vector<std::uint32_t> bricked =
        packSmoothLabels(labels, dims, SmoothWordOrder::Bricked, SmoothWordFormat::Compact);
    ASSERT_EQ(bricked.size(), 2 * smoothBrickedVoxelCount(dims));
    std::vector<bool> used(smoothBrickedVoxelCount(dims), false);
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                const auto at = [&](int xi) { return words[static_cast<std::size_t>(xi + dims.x * (y + dims.y * z))]; };
                const std::uint64_t slot = smoothBrickedIndex({x, y, z}, dims);
                used[slot] = true;
                EXPECT_EQ(bricked[2 * slot], at(x)) << x << "," << y << "," << z;
                EXPECT_EQ(bricked[2 * slot + 1], at(std::min(x + 1, dims.x - 1))) << x << "," << y << "," << z;
            }
    for (std::size_t slot = 0; slot < used.size(); ++slot)
        if (!used[slot]) {
            EXPECT_EQ(bricked[2 * slot], 0u);
            EXPECT_EQ(bricked[2 * slot + 1], 0u);
        }
}
