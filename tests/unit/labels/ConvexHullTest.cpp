#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "core/labels/ConvexHull.hpp"

using namespace ves;

namespace {
std::int64_t cross(const glm::ivec2& o, const glm::ivec2& a, const glm::ivec2& b)
{
    return static_cast<std::int64_t>(a.x - o.x) * (b.y - o.y) - static_cast<std::int64_t>(a.y - o.y) * (b.x - o.x);
}

bool onSegment(const glm::ivec2& p, const glm::ivec2& a, const glm::ivec2& b)
{
    return cross(a, b, p) == 0 && p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) && p.y >= std::min(a.y, b.y) &&
           p.y <= std::max(a.y, b.y);
}

bool inTriangle(const glm::ivec2& p, const glm::ivec2& a, const glm::ivec2& b, const glm::ivec2& c)
{
    const std::int64_t d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
    return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

// p is a vertex of conv(points) iff it is not in the convex hull of the other (distinct) points,
// which is the union of their triangles and segments (Caratheodory).
bool isExtreme(const glm::ivec2& p, const std::vector<glm::ivec2>& distinct)
{
    std::vector<glm::ivec2> others;
    for (const auto& q : distinct)
        if (q != p)
            others.push_back(q);
    for (std::size_t i = 0; i < others.size(); ++i)
        for (std::size_t j = i + 1; j < others.size(); ++j) {
            if (onSegment(p, others[i], others[j]))
                return false;
            for (std::size_t k = j + 1; k < others.size(); ++k)
                if (cross(others[i], others[j], others[k]) != 0 && inTriangle(p, others[i], others[j], others[k]))
                    return false;
        }
    return true;
}

void expectValidHull(const std::vector<glm::ivec2>& points, const std::vector<glm::ivec2>& hull)
{
    std::vector<glm::ivec2> distinct = points;
    const auto less = [](const glm::ivec2& a, const glm::ivec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
    std::sort(distinct.begin(), distinct.end(), less);
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::vector<glm::ivec2> expected;
    for (const auto& p : distinct)
        if (isExtreme(p, distinct))
            expected.push_back(p);
    std::vector<glm::ivec2> got = hull;
    std::sort(got.begin(), got.end(), less);
    ASSERT_EQ(got, expected) << "hull vertices must be exactly the extreme input points";
    if (hull.size() >= 3) {
        for (std::size_t i = 0; i < hull.size(); ++i) {
            // Strictly convex, counter-clockwise (y up): no collinear vertices.
            ASSERT_GT(cross(hull[i], hull[(i + 1) % hull.size()], hull[(i + 2) % hull.size()]), 0);
            for (const auto& p : points)
                ASSERT_GE(cross(hull[i], hull[(i + 1) % hull.size()], p), 0) << "every point inside or on the hull";
        }
    } else if (hull.size() == 2) {
        for (const auto& p : points)
            ASSERT_TRUE(onSegment(p, hull[0], hull[1]));
    }
}
} // namespace

TEST(ConvexHull, DegenerateInputs)
{
    EXPECT_TRUE(convexHull({}).empty());
    EXPECT_EQ(convexHull({{3, 4}}), (std::vector<glm::ivec2>{{3, 4}}));
    EXPECT_EQ(convexHull({{3, 4}, {3, 4}, {3, 4}}), (std::vector<glm::ivec2>{{3, 4}}));
    EXPECT_EQ(convexHull({{5, 1}, {2, 2}}), (std::vector<glm::ivec2>{{2, 2}, {5, 1}}));
    EXPECT_EQ(convexHull({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 1}}), (std::vector<glm::ivec2>{{0, 0}, {3, 3}}));
    // Square with points on its edges and duplicates: the four corners, counter-clockwise.
    EXPECT_EQ(convexHull({{0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}, {2, 4}, {0, 4}, {0, 2}, {2, 2}, {0, 0}, {4, 4}}),
              (std::vector<glm::ivec2>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
}

TEST(ConvexHull, MatchesBruteForceOnRandomPoints)
{
    for (std::uint32_t seed = 0; seed < 1500; ++seed) {
        std::mt19937 rng(seed);
        const int n = static_cast<int>(rng() % 14);
        const int range = 1 + static_cast<int>(rng() % 6); // small range: many duplicates, collinear points
        std::vector<glm::ivec2> points;
        for (int i = 0; i < n; ++i) {
            if (seed % 5 == 0) {
                const int t = static_cast<int>(rng() % 7); // all on one line
                points.push_back({2 * t - 3, -t + 1});
            } else {
                points.push_back({static_cast<int>(rng() % (2 * range + 1)) - range,
                                  static_cast<int>(rng() % (2 * range + 1)) - range});
            }
        }
        SCOPED_TRACE("seed " + std::to_string(seed));
        expectValidHull(points, convexHull(points));
    }
}

TEST(ConvexHull, ForegroundHullContainsEveryPixelEntirely)
{
    for (std::uint32_t seed = 0; seed < 300; ++seed) {
        std::mt19937 rng(seed);
        const int w = 1 + static_cast<int>(rng() % 15), h = 1 + static_cast<int>(rng() % 15);
        std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
        const int fillPercent = static_cast<int>(rng() % 30);
        std::vector<glm::ivec2> corners;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (static_cast<int>(rng() % 100) < fillPercent) {
                    mask[static_cast<std::size_t>(y) * w + x] = 1;
                    corners.insert(corners.end(), {{x, y}, {x + 1, y}, {x, y + 1}, {x + 1, y + 1}});
                }
        const auto hull = foregroundHullPx(mask, w, h);
        SCOPED_TRACE("seed " + std::to_string(seed));
        // Same hull as the one of all pixel corners (convexHull is checked against brute force
        // above), so it holds every pixel entirely.
        EXPECT_EQ(hull, convexHull(corners));
        for (std::size_t i = 0; i < hull.size() && hull.size() >= 3; ++i)
            for (const auto& c : corners)
                ASSERT_GE(cross(hull[i], hull[(i + 1) % hull.size()], c), 0);
    }
    EXPECT_TRUE(foregroundHullPx({}, 0, 0).empty());
    EXPECT_EQ(foregroundHullPx({0, 1, 0, 0}, 2, 2), (std::vector<glm::ivec2>{{1, 0}, {2, 0}, {2, 1}, {1, 1}}));
    EXPECT_THROW(foregroundHullPx({0, 1, 0}, 2, 2), std::invalid_argument);
}
