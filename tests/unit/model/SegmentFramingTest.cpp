// The framing of one structure: its bounding box from the label map in world
// millimetres, and the camera that fits it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/model/Camera.hpp"
#include "core/model/SegmentFraming.hpp"

using namespace ves;

TEST(SegmentFraming, BoundsOfEachSegmentInWorldMillimetres)
{
    VolumeGrid g;
    g.dims = {4, 3, 2};
    // Spacing 2 x 3 x 5 mm, origin (10, 20, 30), and the x axis flipped (as in LPS-derived grids).
    g.voxelToWorld = glm::dmat4(1.0);
    g.voxelToWorld[0][0] = -2.0;
    g.voxelToWorld[1][1] = 3.0;
    g.voxelToWorld[2][2] = 5.0;
    g.voxelToWorld[3] = glm::dvec4(10.0, 20.0, 30.0, 1.0);
    std::vector<std::int64_t> raw(24, 0);
    const auto at = [&](int x, int y, int z) -> std::int64_t& {
        return raw[static_cast<std::size_t>(x + 4 * (y + 3 * z))];
    };
    at(1, 0, 0) = 7;
    at(2, 2, 1) = 7;
    at(3, 1, 1) = 9;
    const LabelMap map = makeLabelMap(g, ScalarType::UInt8, raw, "m");
    const std::vector<WorldBox> boxes = segmentWorldBounds(map);
    ASSERT_EQ(boxes.size(), 3u);
    const WorldBox& seven = boxes[static_cast<std::size_t>(1)]; // labelValues sorted: 0, 7, 9
    ASSERT_FALSE(seven.empty());
    // Voxels x 1..2 -> cells 0.5..2.5 -> world x 10 - 2 * 2.5 .. 10 - 2 * 0.5 = 5..9.
    EXPECT_DOUBLE_EQ(seven.min.x, 5.0);
    EXPECT_DOUBLE_EQ(seven.max.x, 9.0);
    EXPECT_DOUBLE_EQ(seven.min.y, 20.0 - 1.5);
    EXPECT_DOUBLE_EQ(seven.max.y, 20.0 + 7.5);
    EXPECT_DOUBLE_EQ(seven.min.z, 30.0 - 2.5);
    EXPECT_DOUBLE_EQ(seven.max.z, 30.0 + 7.5);
    const WorldBox& nine = boxes[2];
    EXPECT_DOUBLE_EQ(nine.min.x, 10.0 - 7.0);
    EXPECT_DOUBLE_EQ(nine.max.x, 10.0 - 5.0);
    EXPECT_DOUBLE_EQ(nine.size().z, 5.0);
    EXPECT_FALSE(boxes[0].empty()); // the unlabelled voxels
}

TEST(SegmentFraming, FramedBoxFitsTheViewAndKeepsTheDirection)
{
    Camera camera = standardViewCamera(StandardView::Left, {0, 0, 0}, 300.0);
    WorldBox box;
    box.extend({40, -10, 100});
    box.extend({70, 30, 160});
    for (const double aspect : {0.5, 1.0, 1.6}) {
        const Camera framed = frameBox(camera, box, aspect, 0.6);
        EXPECT_EQ(framed.orientation, camera.orientation);
        EXPECT_NEAR(glm::length(framed.targetMm - box.centre()), 0.0, 1e-9);
        // Every corner projects inside the central 60 % of the view, and one touches its edge.
        const glm::dmat4 clip = framed.projectionMatrix(aspect, 400.0) * framed.viewMatrix();
        double extent = 0.0;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                               (c & 4) ? box.max.z : box.min.z);
            const glm::dvec4 q = clip * glm::dvec4(p, 1.0);
            extent = std::max({extent, std::abs(q.x / q.w), std::abs(q.y / q.w)});
        }
        EXPECT_LE(extent, 0.6 + 1e-9) << aspect;
        EXPECT_GE(extent, 0.6 - 1e-6) << aspect;
    }
    EXPECT_EQ(frameBox(camera, WorldBox{}, 1.0).distanceMm, camera.distanceMm); // empty box: unchanged
}

TEST(SegmentFraming, OccludersAndThePixelTarget)
{
    EXPECT_EQ(revealPixelTarget(320, 240), 768);
    EXPECT_EQ(revealPixelTarget(100, 100), 400);
    IdImage alone, full;
    alone.width = full.width = 4;
    alone.height = full.height = 1;
    alone.segmentIds = {5, 5, 5, 0};
    alone.foreground = {1, 1, 1, 0};
    full.segmentIds = {3, 3, 0, 8};
    full.foreground = {1, 1, 1, 1};
    EXPECT_EQ(occludersOf(alone, full, 5), (std::vector<int>{3})); // not 0 (context), not 8 (beside it)
    full.segmentIds = {2, 3, 3, 3};
    EXPECT_EQ(occludersOf(alone, full, 5), (std::vector<int>{3, 2})); // most pixels first
    full.width = 2;
    EXPECT_THROW(occludersOf(alone, full, 5), std::invalid_argument);
}
