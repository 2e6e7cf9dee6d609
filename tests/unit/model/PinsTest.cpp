// Pins (core/model/Pins.hpp): captions written out by hand (numbering, trimming, cutting at a
// UTF-8 character), and the geometry against a box whose faces and depths are worked out by hand:
// the front face seen from the front at depth 0, points inside at the depth along the ray, points
// behind the camera, outside the view or off the box refused; a rotated grid round trip.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/model/Pins.hpp"

using namespace ves;

namespace {

// Voxel centres at -4.5 .. 4.5 mm on every axis: the box is [-5, 5]^3.
VolumeGrid cube()
{
    VolumeGrid g;
    g.dims = {10, 10, 10};
    g.voxelToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(-4.5));
    return g;
}

// From the front (+y), 100 mm from the centre, looking along -y with +z up.
Camera front()
{
    Camera c;
    c.targetMm = {0, 0, 0};
    c.distanceMm = 100.0;
    c.orientation = standardViewCamera(StandardView::Anterior, {0, 0, 0}, 10.0).orientation;
    return c;
}

} // namespace

TEST(Pins, CaptionsAreNumberedTrimmedAndCut)
{
    EXPECT_EQ(pinCaption(0, ""), "1");
    EXPECT_EQ(pinCaption(2, "   "), "3");
    EXPECT_EQ(pinCaption(0, "  Portal vein\nenters here "), "1: Portal vein enters here");
    EXPECT_EQ(pinCaption(11, "a\tb"), "12: a b");
    const std::string forty(40, 'x');
    EXPECT_EQ(pinCaption(0, forty), "1: " + forty); // exactly the limit: whole
    EXPECT_EQ(pinCaption(0, forty + "y"), "1: " + forty + "...");
    // 39 ASCII characters and then "ö" (two bytes) and more: the cut keeps the whole "ö".
    const std::string umlaut = std::string(39, 'a') + "\xc3\xb6" + "bc";
    EXPECT_EQ(pinCaption(0, umlaut), "1: " + std::string(39, 'a') + "\xc3\xb6...");
}

TEST(Pins, DepthsAlongThePixelsRayFromTheBoxEntry)
{
    const VolumeGrid grid = cube();
    const Camera camera = front();
    EXPECT_NEAR(sceneRadiusMm(grid), std::sqrt(3.0) * 5.0, 1e-9); // half the cube's diagonal
    // The centre of the view: the ray enters at the front face, y = +5, and depth 3 is y = 2.
    const std::optional<glm::dvec3> p = pointAtDepth(camera, 1.0, grid, {0.0, 0.0}, 3.0);
    ASSERT_TRUE(p);
    EXPECT_NEAR(glm::distance(*p, glm::dvec3(0, 2, 0)), 0.0, 1e-9);
    const std::optional<ScreenPoint> s = projectToScreen(camera, 1.0, grid, {0, 2, 0});
    ASSERT_TRUE(s);
    EXPECT_NEAR(glm::length(s->ndc), 0.0, 1e-12);
    EXPECT_NEAR(s->depthMm, 3.0, 1e-9);
    // Any point on the front face is where its ray enters: depth 0.
    const std::optional<ScreenPoint> onFace = projectToScreen(camera, 1.0, grid, {2, 5, 1});
    ASSERT_TRUE(onFace);
    EXPECT_NEAR(onFace->depthMm, 0.0, 1e-9);
    EXPECT_LT(onFace->ndc.x, 0.0); // +x, the patient's right, is on the viewer's left
    EXPECT_GT(onFace->ndc.y, 0.0); // +z up
    // Back through pointAtDepth: the same point.
    const std::optional<glm::dvec3> back = pointAtDepth(camera, 1.0, grid, onFace->ndc, onFace->depthMm);
    ASSERT_TRUE(back);
    EXPECT_NEAR(glm::distance(*back, glm::dvec3(2, 5, 1)), 0.0, 1e-9);
}

TEST(Pins, WhatCannotBeSeenIsRefused)
{
    const VolumeGrid grid = cube();
    const Camera camera = front();
    EXPECT_FALSE(pointAtDepth(camera, 1.0, grid, {0.0, 0.0}, -1.0)); // the ID map's "nothing"
    EXPECT_FALSE(pointAtDepth(camera, 1.0, grid, {0.0, 0.0}, std::nan("")));
    EXPECT_FALSE(pointAtDepth(camera, 1.0, grid, {0.99, 0.99}, 1.0)); // a corner ray misses the box
    EXPECT_FALSE(projectToScreen(camera, 1.0, grid, {0, 200, 0}));    // behind the camera
    EXPECT_FALSE(projectToScreen(camera, 1.0, grid, {500, 0, 0}));    // outside the view
    EXPECT_TRUE(projectToScreen(camera, 1.0, grid, {0, 0, 0}));
}

TEST(Pins, ARotatedGridRoundTrips)
{
    VolumeGrid grid;
    grid.dims = {20, 12, 8};
    grid.voxelToWorld = glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, 3))) *
                        glm::scale(glm::dmat4(1.0), glm::dvec3(0.8, 1.5, 2.5));
    Camera camera = front();
    camera.targetMm = grid.worldOf(glm::dvec3(9.5, 5.5, 3.5));
    camera.orbit({0, 0, 1}, 35.0);
    camera.orbit({1, 0, 0}, 20.0);
    int checked = 0;
    for (int i = 1; i < 19; i += 3)
        for (int j = 1; j < 11; j += 3)
            for (int k = 1; k < 7; k += 2) {
                const glm::dvec3 p = grid.worldOf(glm::dvec3(i, j, k));
                const std::optional<ScreenPoint> s = projectToScreen(camera, 1.6, grid, p);
                if (!s)
                    continue;
                ASSERT_GE(s->depthMm, -1e-9);
                const std::optional<glm::dvec3> q = pointAtDepth(camera, 1.6, grid, s->ndc, s->depthMm);
                ASSERT_TRUE(q);
                EXPECT_NEAR(glm::distance(*q, p), 0.0, 1e-6);
                ++checked;
            }
    EXPECT_GT(checked, 50);
}

TEST(Pins, APinIsSeenUnlessSomethingLiesInFront)
{
    EXPECT_TRUE(pinSeen(30.0, 30.0, 5.0));
    EXPECT_TRUE(pinSeen(30.0, 25.0, 5.0));  // a surface within the tolerance in front
    EXPECT_FALSE(pinSeen(30.0, 24.9, 5.0)); // beyond it: hidden
    EXPECT_TRUE(pinSeen(30.0, 80.0, 5.0));  // what is shown lies behind the pin
    EXPECT_TRUE(pinSeen(30.0, -1.0, 5.0));  // nothing shown there
}
