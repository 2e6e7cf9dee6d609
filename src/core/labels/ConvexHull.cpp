#include "core/labels/ConvexHull.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ves {

namespace {
std::int64_t cross(const glm::ivec2& o, const glm::ivec2& a, const glm::ivec2& b)
{
    return static_cast<std::int64_t>(a.x - o.x) * (b.y - o.y) - static_cast<std::int64_t>(a.y - o.y) * (b.x - o.x);
}
} // namespace

std::vector<glm::ivec2> convexHull(std::vector<glm::ivec2> points)
{
    const auto less = [](const glm::ivec2& a, const glm::ivec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
    std::sort(points.begin(), points.end(), less);
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() <= 2)
        return points;
    // Lower chain left to right, then upper chain right to left; popping on cross <= 0 drops
    // collinear points, so every kept vertex is a strict turn.
    std::vector<glm::ivec2> hull(2 * points.size());
    std::size_t k = 0;
    for (const glm::ivec2& p : points) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0)
            --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1); // the last point repeats the first
    return hull;
}

std::vector<glm::ivec2> foregroundHullPx(const std::vector<std::uint8_t>& foreground, int width, int height)
{
    if (width < 0 || height < 0 ||
        foreground.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        throw std::invalid_argument("foregroundHullPx: " + std::to_string(width) + " x " + std::to_string(height) +
                                    " does not match " + std::to_string(foreground.size()) + " foreground flags");
    std::vector<glm::ivec2> corners;
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = foreground.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
        int left = 0;
        while (left < width && row[left] == 0)
            ++left;
        if (left == width)
            continue;
        int right = width - 1;
        while (row[right] == 0)
            --right;
        corners.push_back({left, y});
        corners.push_back({left, y + 1});
        corners.push_back({right + 1, y});
        corners.push_back({right + 1, y + 1});
    }
    return convexHull(std::move(corners));
}

} // namespace ves
