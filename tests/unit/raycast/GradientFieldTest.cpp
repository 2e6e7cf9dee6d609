// packCentralDifferences (core/raycast/GradientField.hpp) against differences worked out by hand,
// and the identity the shader's one-fetch gradient rests on: inside the volume, the trilinear
// blend of the voxels' central differences equals T(p + e) - T(p - e) of the trilinear CT, checked
// with a trilinear interpolation written out here (not the renderer's).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/raycast/GradientField.hpp"

namespace ves {
namespace {

TEST(GradientField, DifferencesOfARampAndItsClampedEdges)
{
    // One row of 4 voxels along x: 0, 1000, 3000, 6000 (uint16 units), 1 voxel in y and z.
    const std::vector<std::uint16_t> v = {0, 1000, 3000, 6000};
    const std::vector<std::int16_t> d = packCentralDifferences(v, {4, 1, 1});
    ASSERT_EQ(d.size(), 12u);
    const auto k = [](int units) { return static_cast<std::int16_t>(std::lround(units * 32767.0 / 65535.0)); };
    EXPECT_EQ(d[0], k(1000 - 0));    // the left edge: v[1] - v[0] (v[-1] clamps to v[0])
    EXPECT_EQ(d[3], k(3000 - 0));    // v[2] - v[0]
    EXPECT_EQ(d[6], k(6000 - 1000)); // v[3] - v[1]
    EXPECT_EQ(d[9], k(6000 - 3000)); // the right edge: v[3] - v[2]
    for (int i = 0; i < 4; ++i) {    // one voxel thick in y and z: no difference there
        EXPECT_EQ(d[3 * i + 1], 0);
        EXPECT_EQ(d[3 * i + 2], 0);
    }
}

TEST(GradientField, FullRangeStepsReachMinusAndPlusOne)
{
    const std::vector<std::uint16_t> v = {65535, 65535, 0, 0, 65535, 65535};
    const std::vector<std::int16_t> d = packCentralDifferences(v, {6, 1, 1});
    EXPECT_EQ(d[3 * 1], -32767); // 0 - 65535
    EXPECT_EQ(d[3 * 3], 32767);  // 65535 - 0
    EXPECT_DOUBLE_EQ(centralDifferenceValue(d[3 * 1]), -1.0);
    EXPECT_DOUBLE_EQ(centralDifferenceValue(d[3 * 3]), 1.0);
    EXPECT_DOUBLE_EQ(centralDifferenceValue(-32768), -1.0); // GL's snorm rule: -32768 reads as -1
    EXPECT_DOUBLE_EQ(centralDifferenceValue(0), 0.0);
}

TEST(GradientField, AGridThatDoesNotMatchTheValuesIsRefused)
{
    EXPECT_THROW(packCentralDifferences(std::vector<std::uint16_t>(5), {2, 2, 1}), std::invalid_argument);
    EXPECT_THROW(packCentralDifferences({}, {0, 1, 1}), std::invalid_argument);
    EXPECT_THROW(packCentralDifferences(std::vector<std::uint16_t>(4), {-2, -2, 1}), std::invalid_argument);
}

TEST(GradientField, FilteredDifferencesAreTheCentralDifferenceOfTheTrilinearField)
{
    const glm::ivec3 dims(9, 7, 8);
    std::mt19937 random(7);
    std::uniform_int_distribution<int> value(0, 65535);
    std::vector<std::uint16_t> v(static_cast<std::size_t>(dims.x * dims.y * dims.z));
    for (std::uint16_t& x : v)
        x = static_cast<std::uint16_t>(value(random));
    const std::vector<std::int16_t> d = packCentralDifferences(v, dims);
    const auto at = [&](int x, int y, int z) { return static_cast<std::size_t>(x + dims.x * (y + dims.y * z)); };
    // Trilinear interpolation at a point in voxel coordinates (voxel centres at integers), of
    // f(i, j, k); the points used below stay inside, so no clamping is involved.
    const auto trilinear = [](auto f, double x, double y, double z) {
        const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y)),
                  k = static_cast<int>(std::floor(z));
        const double fx = x - i, fy = y - j, fz = z - k;
        double sum = 0.0;
        for (int c = 0; c < 8; ++c) {
            const int a = c & 1, b = (c >> 1) & 1, e = (c >> 2) & 1;
            sum += (a ? fx : 1 - fx) * (b ? fy : 1 - fy) * (e ? fz : 1 - fz) * f(i + a, j + b, k + e);
        }
        return sum;
    };
    for (int trial = 0; trial < 200; ++trial) {
        // At least one voxel from every face, so that p +- one voxel needs no clamping.
        const double x = std::uniform_real_distribution<double>(1.0, dims.x - 2.0)(random);
        const double y = std::uniform_real_distribution<double>(1.0, dims.y - 2.0)(random);
        const double z = std::uniform_real_distribution<double>(1.0, dims.z - 2.0)(random);
        const auto intensity = [&](int i, int j, int k) { return v[at(i, j, k)] / 65535.0; };
        for (int axis = 0; axis < 3; ++axis) {
            const double ex = axis == 0, ey = axis == 1, ez = axis == 2;
            const double central =
                trilinear(intensity, x + ex, y + ey, z + ez) - trilinear(intensity, x - ex, y - ey, z - ez);
            const auto packed = [&](int i, int j, int k) { return centralDifferenceValue(d[3 * at(i, j, k) + axis]); };
            // Equal up to the 16-bit rounding of each voxel's difference (half a step of 1/32767).
            EXPECT_NEAR(trilinear(packed, x, y, z), central, 0.5 / 32767.0 + 1e-12)
                << "axis " << axis << " at " << x << ", " << y << ", " << z;
        }
    }
}

TEST(GradientField, CtTexelsHoldTheCtAndDifferencesTheShaderDecodes)
{
    // A random CT of odd size, packed in two slabs as the renderer uploads it; each texel decoded by the shader's
    // formula (worldGradient, sampleAt) gives the CT exactly and the difference the GPU read before as snorm16.
    const glm::ivec3 dims(5, 4, 3);
    std::vector<std::uint16_t> intensity(60);
    std::uint32_t seed = 5;
    for (std::uint16_t& v : intensity)
        v = static_cast<std::uint16_t>((seed = seed * 1664525u + 1013904223u) >> 16);
    intensity[7] = 0;
    intensity[8] = 65535; // the full range: differences of -32767 and 32767 near it
    const std::vector<std::int16_t> differences = packCentralDifferences(intensity, dims);
    std::vector<std::uint16_t> texels(240), slab(4 * 20 * 2);
    for (const auto& [first, planes] : {std::pair{0, 2}, std::pair{2, 1}}) {
        packCtTexels(intensity, differences, dims, first, planes, slab);
        std::copy_n(slab.begin(), 4 * 20 * planes, texels.begin() + 4 * 20 * first);
    }
    for (std::size_t v = 0; v < intensity.size(); ++v) {
        EXPECT_EQ(texels[4 * v + 3], intensity[v]) << v;
        for (std::size_t c = 0; c < 3; ++c) {
            const double t = texels[4 * v + c] / 65535.0;
            EXPECT_NEAR(t * (65535.0 / 32767.0) - 32768.0 / 32767.0, centralDifferenceValue(differences[3 * v + c]),
                        1e-12)
                << v << ", axis " << c;
        }
    }
}

} // namespace
} // namespace ves
