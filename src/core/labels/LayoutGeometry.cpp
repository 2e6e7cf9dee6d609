#include "core/labels/LayoutGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ves {

namespace {

// Sign of the orientation of (o, a, b): +1 counter-clockwise (y up), -1 clockwise, 0 when within
// the tolerance of collinear. The tolerance is relative to the lengths so that it means a
// distance of about kGeometryEpsilonPx from b to the line (o, a).
int orientation(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b)
{
    const double c = (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    const double scale = std::max(glm::length(a - o), 1.0);
    if (c > kGeometryEpsilonPx * scale)
        return 1;
    if (c < -kGeometryEpsilonPx * scale)
        return -1;
    return 0;
}

// p within the tolerance of the bounding box of [a, b] (used once p is known to be on the line).
bool inBox(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b)
{
    return p.x >= std::min(a.x, b.x) - kGeometryEpsilonPx && p.x <= std::max(a.x, b.x) + kGeometryEpsilonPx &&
           p.y >= std::min(a.y, b.y) - kGeometryEpsilonPx && p.y <= std::max(a.y, b.y) + kGeometryEpsilonPx;
}

bool pointOnSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b)
{
    return orientation(a, b, p) == 0 && inBox(p, a, b);
}

} // namespace

bool segmentsIntersect(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0, const glm::dvec2& b1)
{
    const int d1 = orientation(b0, b1, a0);
    const int d2 = orientation(b0, b1, a1);
    const int d3 = orientation(a0, a1, b0);
    const int d4 = orientation(a0, a1, b1);
    if (d1 * d2 < 0 && d3 * d4 < 0)
        return true;
    // Touching or collinear cases: some endpoint (near) on the other segment. A degenerate segment
    // has orientation 0 with everything, so it is handled here too.
    return (d1 == 0 && inBox(a0, b0, b1) && pointOnSegment(a0, b0, b1)) ||
           (d2 == 0 && inBox(a1, b0, b1) && pointOnSegment(a1, b0, b1)) ||
           (d3 == 0 && inBox(b0, a0, a1) && pointOnSegment(b0, a0, a1)) ||
           (d4 == 0 && inBox(b1, a0, a1) && pointOnSegment(b1, a0, a1));
}

double pointSegmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b)
{
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(a + t * ab - p);
}

bool rectInside(const RectPx& inner, const RectPx& outer)
{
    return inner.min.x >= outer.min.x && inner.min.y >= outer.min.y && inner.max.x <= outer.max.x &&
           inner.max.y <= outer.max.y;
}

bool segmentIntersectsRect(const glm::dvec2& p0, const glm::dvec2& p1, const RectPx& rect)
{
    const RectPx grown{rect.min - kGeometryEpsilonPx, rect.max + kGeometryEpsilonPx};
    const auto inside = [&grown](const glm::dvec2& p) {
        return p.x >= grown.min.x && p.x <= grown.max.x && p.y >= grown.min.y && p.y <= grown.max.y;
    };
    if (inside(p0) || inside(p1))
        return true;
    if (std::max(p0.x, p1.x) < grown.min.x || std::min(p0.x, p1.x) > grown.max.x ||
        std::max(p0.y, p1.y) < grown.min.y || std::min(p0.y, p1.y) > grown.max.y)
        return false;
    const glm::dvec2 c00 = rect.min, c10{rect.max.x, rect.min.y}, c11 = rect.max, c01{rect.min.x, rect.max.y};
    return segmentsIntersect(p0, p1, c00, c10) || segmentsIntersect(p0, p1, c10, c11) ||
           segmentsIntersect(p0, p1, c11, c01) || segmentsIntersect(p0, p1, c01, c00);
}

bool rectsOverlap(const RectPx& a, const RectPx& b, double marginPx)
{
    const double need = marginPx - kGeometryEpsilonPx;
    const bool apartX = b.min.x - a.max.x >= need || a.min.x - b.max.x >= need;
    const bool apartY = b.min.y - a.max.y >= need || a.min.y - b.max.y >= need;
    if (marginPx > 0.0)
        return !(apartX || apartY);
    // Without a margin, touching is allowed but the tolerance must not let interiors overlap.
    const bool touchX = b.min.x - a.max.x >= 0.0 || a.min.x - b.max.x >= 0.0;
    const bool touchY = b.min.y - a.max.y >= 0.0 || a.min.y - b.max.y >= 0.0;
    return !(touchX || touchY);
}

bool rectIntersectsConvexPolygon(const RectPx& rect, const std::vector<glm::dvec2>& polygon)
{
    if (polygon.empty())
        return false;
    const glm::dvec2 corners[4] = {rect.min, {rect.max.x, rect.min.y}, rect.max, {rect.min.x, rect.max.y}};
    // Projections on one axis are separated by more than the tolerance (scaled by the axis length).
    const auto separatedOn = [&](const glm::dvec2& axis) {
        double rLo = std::numeric_limits<double>::infinity(), rHi = -rLo, pLo = rLo, pHi = -rLo;
        for (const glm::dvec2& c : corners) {
            const double t = glm::dot(c, axis);
            rLo = std::min(rLo, t);
            rHi = std::max(rHi, t);
        }
        for (const glm::dvec2& v : polygon) {
            const double t = glm::dot(v, axis);
            pLo = std::min(pLo, t);
            pHi = std::max(pHi, t);
        }
        const double eps = kGeometryEpsilonPx * glm::length(axis);
        return rLo > pHi + eps || pLo > rHi + eps;
    };
    if (separatedOn({1.0, 0.0}) || separatedOn({0.0, 1.0}))
        return false;
    if (polygon.size() >= 3) {
        // Convex polygon: it lies on one side of each edge's line, so that edge separates exactly
        // when all four corners lie strictly (beyond the tolerance) on the other side. O(n).
        double area2 = 0.0;
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const glm::dvec2& a = polygon[i];
            const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
            area2 += a.x * b.y - a.y * b.x;
        }
        const double outward = area2 > 0.0 ? -1.0 : 1.0; // sign of cross(edge, p - a) outside
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const glm::dvec2& a = polygon[i];
            const glm::dvec2 edge = polygon[(i + 1) % polygon.size()] - a;
            const double eps = kGeometryEpsilonPx * glm::length(edge);
            if (eps == 0.0)
                continue;
            bool allOutside = true;
            for (const glm::dvec2& c : corners)
                allOutside = allOutside && outward * (edge.x * (c.y - a.y) - edge.y * (c.x - a.x)) > eps;
            if (allOutside)
                return false;
        }
        return true;
    }
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 edge = polygon[(i + 1) % polygon.size()] - polygon[i];
        if (edge != glm::dvec2(0.0) && separatedOn({-edge.y, edge.x}))
            return false;
    }
    return true;
}

bool pointInPolygon(const glm::dvec2& p, const std::vector<glm::dvec2>& polygon)
{
    const std::size_t n = polygon.size();
    if (n == 0)
        return false;
    if (n == 1)
        return glm::length(p - polygon[0]) <= kGeometryEpsilonPx;
    bool inside = false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[j];
        if (pointOnSegment(p, a, b))
            return true;
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            inside = !inside;
    }
    return inside;
}

} // namespace ves
