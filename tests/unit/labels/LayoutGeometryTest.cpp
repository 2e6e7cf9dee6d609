#include <gtest/gtest.h>

#include "core/labels/LayoutGeometry.hpp"

using namespace ves;

TEST(LayoutGeometry, SegmentsIntersect)
{
    using v = glm::dvec2;
    EXPECT_TRUE(segmentsIntersect(v(0, 0), v(4, 4), v(0, 4), v(4, 0)));  // proper crossing
    EXPECT_FALSE(segmentsIntersect(v(0, 0), v(1, 1), v(0, 4), v(4, 0))); // would cross when extended
    EXPECT_TRUE(segmentsIntersect(v(0, 0), v(2, 2), v(2, 2), v(5, 0)));  // shared endpoint
    EXPECT_TRUE(segmentsIntersect(v(0, 0), v(4, 0), v(2, 0), v(2, 3)));  // T junction
    EXPECT_TRUE(segmentsIntersect(v(0, 0), v(4, 0), v(3, 0), v(8, 0)));  // collinear overlap
    EXPECT_TRUE(segmentsIntersect(v(0, 0), v(4, 0), v(1, 0), v(2, 0)));  // collinear containment
    EXPECT_FALSE(segmentsIntersect(v(0, 0), v(4, 0), v(5, 0), v(8, 0))); // collinear, disjoint
    EXPECT_FALSE(segmentsIntersect(v(0, 0), v(4, 0), v(0, 1), v(4, 1))); // parallel
    EXPECT_TRUE(segmentsIntersect(v(2, 0), v(2, 0), v(0, 0), v(4, 0)));  // point on segment
    EXPECT_FALSE(segmentsIntersect(v(2, 1), v(2, 1), v(0, 0), v(4, 0))); // point off segment
    EXPECT_TRUE(segmentsIntersect(v(1, 1), v(1, 1), v(1, 1), v(1, 1)));  // equal points
}

TEST(LayoutGeometry, SegmentAndRect)
{
    using v = glm::dvec2;
    const RectPx r{{0, 0}, {4, 2}};
    EXPECT_TRUE(segmentIntersectsRect(v(1, 1), v(2, 1), r));   // inside
    EXPECT_TRUE(segmentIntersectsRect(v(-1, 1), v(5, 1), r));  // through
    EXPECT_TRUE(segmentIntersectsRect(v(-1, -1), v(0, 0), r)); // touches a corner
    EXPECT_TRUE(segmentIntersectsRect(v(4, 1), v(9, 1), r));   // starts on an edge
    EXPECT_FALSE(segmentIntersectsRect(v(5, 0), v(9, 3), r));
    EXPECT_FALSE(segmentIntersectsRect(v(-1, 1), v(1, 4), r)); // passes the corner outside
}

TEST(LayoutGeometry, RectsOverlapWithMargin)
{
    const RectPx a{{0, 0}, {10, 10}};
    EXPECT_TRUE(rectsOverlap(a, {{5, 5}, {15, 15}}, 0.0));
    EXPECT_FALSE(rectsOverlap(a, {{10, 0}, {20, 10}}, 0.0)); // touching is allowed without margin
    EXPECT_TRUE(rectsOverlap(a, {{10, 0}, {20, 10}}, 1.0));
    EXPECT_FALSE(rectsOverlap(a, {{13, 0}, {20, 10}}, 3.0));
    EXPECT_TRUE(rectsOverlap(a, {{12.9, 0}, {20, 10}}, 3.0));
    EXPECT_FALSE(rectsOverlap(a, {{12.9, 13}, {20, 20}}, 3.0)); // apart along y
}

TEST(LayoutGeometry, RectAndConvexPolygon)
{
    const std::vector<glm::dvec2> triangle{{0, 0}, {10, 0}, {0, 10}};
    EXPECT_TRUE(rectIntersectsConvexPolygon({{1, 1}, {2, 2}}, triangle));
    EXPECT_TRUE(rectIntersectsConvexPolygon({{-5, -5}, {20, 20}}, triangle)); // contains it
    EXPECT_FALSE(rectIntersectsConvexPolygon({{6, 6}, {9, 9}}, triangle));    // beyond the hypotenuse
    EXPECT_TRUE(rectIntersectsConvexPolygon({{5, 5}, {9, 9}}, triangle));     // touches it
    EXPECT_FALSE(rectIntersectsConvexPolygon({{11, 0}, {12, 1}}, triangle));
    // Clockwise order works too.
    EXPECT_FALSE(rectIntersectsConvexPolygon({{6, 6}, {9, 9}}, {{0, 0}, {0, 10}, {10, 0}}));
    EXPECT_FALSE(rectIntersectsConvexPolygon({{0, 0}, {1, 1}}, {}));
    EXPECT_TRUE(rectIntersectsConvexPolygon({{0, 0}, {1, 1}}, {{1, 1}}));
    EXPECT_FALSE(rectIntersectsConvexPolygon({{0, 0}, {1, 1}}, {{2, 0}, {0, 2.5}}));
}

TEST(LayoutGeometry, PointInPolygon)
{
    const std::vector<glm::dvec2> l{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}; // concave L
    EXPECT_TRUE(pointInPolygon({0.5, 3}, l));
    EXPECT_TRUE(pointInPolygon({3, 0.5}, l));
    EXPECT_FALSE(pointInPolygon({3, 3}, l));
    EXPECT_TRUE(pointInPolygon({4, 0.5}, l)); // on the boundary
    EXPECT_TRUE(pointInPolygon({1, 1}, l));   // on a vertex
    EXPECT_FALSE(pointInPolygon({5, 0}, l));
    EXPECT_FALSE(pointInPolygon({0, 0}, {}));
}
