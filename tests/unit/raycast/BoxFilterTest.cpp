// The separable in-place box filters against a brute-force oracle that takes the minimum or
// maximum over the whole clamped box of each voxel, on grids chosen to hit the slab splits of the
// z pass: fewer planes than slabs, one plane, a radius wider than a slab or the grid.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "core/raycast/BoxFilter.hpp"

namespace {

template <typename T, typename Pick>
std::vector<T> bruteForce(const std::vector<T>& in, const glm::ivec3& dims, int radius, Pick pick)
{
    const auto at = [&](int x, int y, int z) { return in[static_cast<std::size_t>(x + dims.x * (y + dims.y * z))]; };
    std::vector<T> out(in.size());
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                T m = at(x, y, z);
                for (int k = std::max(0, z - radius); k <= std::min(dims.z - 1, z + radius); ++k)
                    for (int j = std::max(0, y - radius); j <= std::min(dims.y - 1, y + radius); ++j)
                        for (int i = std::max(0, x - radius); i <= std::min(dims.x - 1, x + radius); ++i)
                            m = pick(m, at(i, j, k));
                out[static_cast<std::size_t>(x + dims.x * (y + dims.y * z))] = m;
            }
    return out;
}

std::vector<std::uint16_t> randomValues(const glm::ivec3& dims, unsigned seed, int distinct)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> value(0, distinct - 1);
    std::vector<std::uint16_t> v(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
    for (auto& x : v)
        x = static_cast<std::uint16_t>(value(random));
    return v;
}

} // namespace

TEST(BoxFilter, MinAndMaxMatchTheWholeBoxOnEveryGridShape)
{
    const glm::ivec3 shapes[] = {{1, 1, 1}, {5, 4, 1}, {3, 7, 2}, {6, 5, 7}, {4, 3, 9}, {9, 8, 17}, {2, 2, 40}};
    unsigned seed = 1;
    for (const glm::ivec3& dims : shapes)
        for (int radius = 1; radius <= 3; ++radius) {
            const auto input = randomValues(dims, seed++, 7);
            auto low = input, high = input;
            ves::boxfilter::filterInPlace(low, dims, radius, ves::boxfilter::Min<std::uint16_t>{});
            ves::boxfilter::filterInPlace(high, dims, radius, ves::boxfilter::Max<std::uint16_t>{});
            EXPECT_EQ(low, bruteForce(input, dims, radius, ves::boxfilter::Min<std::uint16_t>{}))
                << dims.x << "x" << dims.y << "x" << dims.z << " radius " << radius;
            EXPECT_EQ(high, bruteForce(input, dims, radius, ves::boxfilter::Max<std::uint16_t>{}))
                << dims.x << "x" << dims.y << "x" << dims.z << " radius " << radius;
        }
}

TEST(BoxFilter, OneVoxelSpikeSpreadsToExactlyItsBox)
{
    const glm::ivec3 dims(9, 9, 9);
    std::vector<float> v(9 * 9 * 9, 0.0f);
    v[4 + 9 * (4 + 9 * 4)] = 2.5f;
    ves::boxfilter::filterInPlace(v, dims, 2, ves::boxfilter::Max<float>{});
    for (int z = 0; z < 9; ++z)
        for (int y = 0; y < 9; ++y)
            for (int x = 0; x < 9; ++x) {
                const bool inside = std::abs(x - 4) <= 2 && std::abs(y - 4) <= 2 && std::abs(z - 4) <= 2;
                EXPECT_EQ(v[static_cast<std::size_t>(x + 9 * (y + 9 * z))], inside ? 2.5f : 0.0f)
                    << x << "," << y << "," << z;
            }
}

TEST(BoxFilter, TwoPassesOfRadiusOneEqualOneOfRadiusTwo)
{
    const glm::ivec3 dims(11, 6, 13);
    const auto input = randomValues(dims, 99, 50);
    auto twice = input, once = input;
    ves::boxfilter::filterInPlace(twice, dims, 1, ves::boxfilter::Min<std::uint16_t>{});
    ves::boxfilter::filterInPlace(twice, dims, 1, ves::boxfilter::Min<std::uint16_t>{});
    ves::boxfilter::filterInPlace(once, dims, 2, ves::boxfilter::Min<std::uint16_t>{});
    EXPECT_EQ(twice, once);
}

TEST(BoxFilter, RadiusZeroAndEmptyInputChangeNothing)
{
    const glm::ivec3 dims(3, 3, 3);
    const auto input = randomValues(dims, 5, 9);
    auto v = input;
    ves::boxfilter::filterInPlace(v, dims, 0, ves::boxfilter::Max<std::uint16_t>{});
    EXPECT_EQ(v, input);
    std::vector<std::uint16_t> empty;
    ves::boxfilter::filterInPlace(empty, glm::ivec3(0), 1, ves::boxfilter::Max<std::uint16_t>{});
    EXPECT_TRUE(empty.empty());
}
