// The cuts of the scene model (core/model/Cuts.hpp): which half-space each plane and the crop box
// remove for a camera, and the messages for cuts that cannot be rendered.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/model/Cuts.hpp"

using namespace ves;

TEST(Cuts, AxisPlanesKnowTheirAxisAndPosition)
{
    const CutPlane coronal = CutPlane::alongWorldAxis(1, -12.5);
    EXPECT_EQ(coronal.normal, glm::dvec3(0, 1, 0));
    EXPECT_EQ(coronal.worldAxis(), 1);
    EXPECT_DOUBLE_EQ(coronal.positionMm(), -12.5);
    CutPlane oblique;
    oblique.normal = glm::normalize(glm::dvec3(1, 1, 0));
    EXPECT_EQ(oblique.worldAxis(), -1);
    CutPlane flipped = CutPlane::alongWorldAxis(2, 3.0);
    flipped.normal = {0, 0, -1};
    EXPECT_EQ(flipped.worldAxis(), 2);
}

TEST(Cuts, AFacingCameraPlaneRemovesTheCamerasSide)
{
    Cuts cuts;
    cuts.planes = {CutPlane::alongWorldAxis(1, 10.0)};
    // Camera in front (y = 500): the anterior side, dot((0,1,0), x) > 10, goes.
    std::vector<RemovedHalfSpace> removed = removedHalfSpaces(cuts, {0, 500, 0});
    ASSERT_EQ(removed.size(), 1u);
    EXPECT_EQ(removed[0].normal, glm::dvec3(0, 1, 0));
    EXPECT_DOUBLE_EQ(removed[0].offsetMm, 10.0);
    // Camera behind: the posterior side, dot((0,-1,0), x) > -10, that is y < 10.
    removed = removedHalfSpaces(cuts, {0, -500, 0});
    EXPECT_EQ(removed[0].normal, glm::dvec3(0, -1, 0));
    EXPECT_DOUBLE_EQ(removed[0].offsetMm, -10.0);
    // On the plane (seen edge-on): the + side, by the documented convention.
    removed = removedHalfSpaces(cuts, {40, 10, -3});
    EXPECT_EQ(removed[0].normal, glm::dvec3(0, 1, 0));
    // Fixed sides ignore the camera.
    cuts.planes[0].removes = CutSide::Negative;
    EXPECT_EQ(removedHalfSpaces(cuts, {0, 500, 0})[0].normal, glm::dvec3(0, -1, 0));
    cuts.planes[0].removes = CutSide::Positive;
    EXPECT_EQ(removedHalfSpaces(cuts, {0, -500, 0})[0].normal, glm::dvec3(0, 1, 0));
    // A normal that is not unit length is normalized; the offset stays in mm.
    cuts.planes[0] = {{0, 0, 4}, {0, 0, 2}, CutSide::Positive};
    removed = removedHalfSpaces(cuts, {});
    EXPECT_EQ(removed[0].normal, glm::dvec3(0, 0, 1));
    EXPECT_DOUBLE_EQ(removed[0].offsetMm, 4.0);
}

TEST(Cuts, TheCropBoxRemovesSixHalfSpaces)
{
    Cuts cuts;
    cuts.crop = {true, {-10, -20, -30}, {10, 20, 30}};
    const std::vector<RemovedHalfSpace> removed = removedHalfSpaces(cuts, {0, 500, 0});
    ASSERT_EQ(removed.size(), 6u);
    const auto isRemoved = [&](const glm::dvec3& p) {
        for (const RemovedHalfSpace& h : removed)
            if (glm::dot(h.normal, p) > h.offsetMm)
                return true;
        return false;
    };
    EXPECT_FALSE(isRemoved({0, 0, 0}));
    EXPECT_FALSE(isRemoved({10, 20, 30})); // the faces are kept
    EXPECT_FALSE(isRemoved({-10, -20, -30}));
    EXPECT_TRUE(isRemoved({10.01, 0, 0}));
    EXPECT_TRUE(isRemoved({0, -20.01, 0}));
    EXPECT_TRUE(isRemoved({0, 0, 30.01}));
    cuts.crop.enabled = false;
    EXPECT_TRUE(removedHalfSpaces(cuts, {}).empty());
    EXPECT_FALSE(cuts.active());
}

TEST(Cuts, CutsThatCannotBeRenderedSayWhy)
{
    Cuts cuts;
    EXPECT_EQ(invalidReason(cuts), "");
    cuts.planes.assign(kMaxCutPlanes + 1, CutPlane{});
    EXPECT_NE(invalidReason(cuts).find("at most 3"), std::string::npos) << invalidReason(cuts);
    cuts.planes = {CutPlane{{0, 0, 0}, {0, 0, 0}, CutSide::FacingCamera}};
    EXPECT_NE(invalidReason(cuts).find("normal has length 0"), std::string::npos) << invalidReason(cuts);
    cuts.planes = {CutPlane{{std::numeric_limits<double>::quiet_NaN(), 0, 0}, {0, 0, 1}, CutSide::FacingCamera}};
    EXPECT_NE(invalidReason(cuts).find("not a finite number"), std::string::npos) << invalidReason(cuts);
    cuts.planes.clear();
    cuts.crop = {true, {0, 5, 0}, {1, -5, 1}};
    EXPECT_NE(invalidReason(cuts).find("inverted along y"), std::string::npos) << invalidReason(cuts);
    cuts.crop = {true, {0, 0, 2}, {1, 1, 2}};
    EXPECT_NE(invalidReason(cuts).find("empty along z"), std::string::npos) << invalidReason(cuts);
    cuts.crop = {false, {0, 0, 2}, {1, 1, 2}}; // a disabled box is not checked
    EXPECT_EQ(invalidReason(cuts), "");
    cuts.window.widthHu = 0.0;
    EXPECT_NE(invalidReason(cuts).find("width"), std::string::npos) << invalidReason(cuts);
}

TEST(Cuts, SidesAndFacesHaveNames)
{
    for (CutSide s : {CutSide::FacingCamera, CutSide::Positive, CutSide::Negative})
        EXPECT_EQ(cutSideFromString(toString(s)), s);
    EXPECT_EQ(cutFaceFromString("ct"), CutFace::Ct);
    EXPECT_EQ(cutFaceFromString("labels"), CutFace::Labels);
    EXPECT_FALSE(cutFaceFromString("CT"));
    EXPECT_FALSE(cutSideFromString("front"));
}
