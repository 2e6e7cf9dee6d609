#pragma once
// 2D predicates for label layout, in double precision pixel coordinates (full-res px, y down).
// All shapes are closed: touching counts as intersecting. Predicates are conservative within
// kGeometryEpsilonPx: configurations that are that close to touching are reported as
// intersecting (and margins as violated), so a layout that passes them truly satisfies the
// guarantees; the price is that near-touching placements are rejected.
#include <vector>

#include <glm/glm.hpp>

namespace ves {

constexpr double kGeometryEpsilonPx = 1e-6;

// Axis-aligned rectangle [min.x, max.x] x [min.y, max.y] (px); min <= max componentwise.
struct RectPx {
    glm::dvec2 min{0.0};
    glm::dvec2 max{0.0};

    double width() const { return max.x - min.x; }
    double height() const { return max.y - min.y; }
    glm::dvec2 centre() const { return 0.5 * (min + max); }
};

// Closed segments [a0, a1] and [b0, b1] share a point (including collinear overlap and touching
// endpoints; a degenerate segment is a point).
bool segmentsIntersect(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0, const glm::dvec2& b1);

// Euclidean distance from p to the closed segment [a, b] (px; a degenerate segment is a point).
double pointSegmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b);

// Closed segment and closed rectangle share a point.
bool segmentIntersectsRect(const glm::dvec2& p0, const glm::dvec2& p1, const RectPx& rect);

// True unless the rectangles are at least `marginPx` apart along x or along y (the gap between
// boxes that a layout margin asks for). marginPx = 0: touching rectangles do not overlap.
bool rectsOverlap(const RectPx& a, const RectPx& b, double marginPx);

// `inner` lies entirely inside `outer` (boundary included).
bool rectInside(const RectPx& inner, const RectPx& outer);

// Closed rectangle and the closed CONVEX polygon `polygon` (any orientation; 1 vertex = a point,
// 2 = a segment, empty = nothing) share a point. Separating axis test.
bool rectIntersectsConvexPolygon(const RectPx& rect, const std::vector<glm::dvec2>& polygon);

// Point inside or on the boundary of the simple polygon `polygon` (any orientation, not
// necessarily convex). Crossing number plus an explicit on-edge test.
bool pointInPolygon(const glm::dvec2& p, const std::vector<glm::dvec2>& polygon);

} // namespace ves
