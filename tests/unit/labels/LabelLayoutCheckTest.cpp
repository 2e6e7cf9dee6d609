// The layout checker on deliberately bad layouts: a hand-made layout that keeps
// every guarantee passes, and each way of breaking one is flagged with its kind and the labels
// involved.
#include <gtest/gtest.h>

#include <algorithm>

#include "LabelTestScenes.hpp"
#include "core/labels/LabelLayoutCheck.hpp"

using namespace ves;
using namespace ves::test;

namespace {

// 400 x 200: segment 1 at x 180..189, segment 2 at x 210..219, both y 90..109; the hull is their
// bounding rectangle. Label 0 (segment 1) sits in the left column, label 1 (segment 2) in the right.
struct LabelLayoutCheck : ::testing::Test {
    IdImage image = emptyImage(400, 200);
    LabelLayout layout;
    const double margin = LabelLayoutSettings{}.boxMarginPx;

    void SetUp() override
    {
        for (int y = 90; y < 110; ++y)
            for (int x = 0; x < 10; ++x) {
                paint(image, 180 + x, y, 1);
                paint(image, 210 + x, y, 2);
            }
        layout.hullPx = {{180, 90}, {220, 90}, {220, 110}, {180, 110}};
        layout.labels.push_back(label(1, {185, 100}, {{20.0, 80.0}, {120.0, 95.0}}, LabelSide::Left));
        layout.labels.push_back(label(2, {215, 100}, {{280.0, 80.0}, {380.0, 95.0}}, LabelSide::Right));
    }

    // A label whose leader meets the middle of the box edge facing the hull.
    static PlacedLabel label(std::uint32_t segment, glm::ivec2 anchorPixel, RectPx box, LabelSide side)
    {
        PlacedLabel l;
        l.segment = segment;
        l.caption = "segment " + std::to_string(segment);
        l.anchorPixel = anchorPixel;
        l.anchorPx = glm::dvec2(anchorPixel) + 0.5;
        l.boxPx = box;
        l.side = side;
        switch (side) {
        case LabelSide::Left:
            l.leaderEndPx = {box.max.x, box.centre().y};
            break;
        case LabelSide::Right:
            l.leaderEndPx = {box.min.x, box.centre().y};
            break;
        case LabelSide::Top:
            l.leaderEndPx = {box.centre().x, box.max.y};
            break;
        case LabelSide::Bottom:
            l.leaderEndPx = {box.centre().x, box.min.y};
            break;
        }
        return l;
    }

    // The violations of `kind`, as (first, second) label pairs.
    std::vector<std::pair<int, int>> flagged(LayoutViolationKind kind, double clearancePx = 0.0) const
    {
        std::vector<std::pair<int, int>> out;
        for (const LayoutViolation& v : checkLabelLayout(image, layout, margin, clearancePx))
            if (v.kind == kind)
                out.emplace_back(v.first, v.second);
        return out;
    }

    bool clean(double clearancePx = 0.0) const { return checkLabelLayout(image, layout, margin, clearancePx).empty(); }
};

} // namespace

TEST_F(LabelLayoutCheck, AGoodLayoutPasses)
{
    for (const LayoutViolation& v : checkLabelLayout(image, layout, margin, 5.0))
        ADD_FAILURE() << toString(v);
}

TEST_F(LabelLayoutCheck, OverlappingBoxesAreFlagged)
{
    // A third label in the left column, its box over label 0's (y 90..105 against 80..95); its
    // leader stays below label 0's box and leader.
    paint(image, 195, 110, 3);
    layout.labels.push_back(label(3, {195, 110}, {{20.0, 90.0}, {120.0, 105.0}}, LabelSide::Left));
    EXPECT_EQ(flagged(LayoutViolationKind::BoxesTooClose), (std::vector<std::pair<int, int>>{{0, 2}}));
    EXPECT_TRUE(flagged(LayoutViolationKind::LeadersTouch).empty());
    // Closer than the margin without overlapping is flagged too; the margin apart is not.
    layout.labels[2].boxPx = {{20.0, 95.0 + margin - 1.0}, {120.0, 110.0}};
    layout.labels[2].leaderEndPx = {120.0, layout.labels[2].boxPx.centre().y};
    EXPECT_EQ(flagged(LayoutViolationKind::BoxesTooClose).size(), 1u);
    layout.labels[2].boxPx = {{20.0, 95.0 + margin}, {120.0, 110.0 + margin}};
    layout.labels[2].leaderEndPx = {120.0, layout.labels[2].boxPx.centre().y};
    EXPECT_TRUE(clean()) << toString(checkLabelLayout(image, layout, margin).front());
}

TEST_F(LabelLayoutCheck, CrossingLeadersAreFlagged)
{
    // Label 2's leader climbs from below label 0's anchor to above label 0's leader end.
    paint(image, 195, 110, 3);
    layout.labels.push_back(label(3, {195, 110}, {{20.0, 60.0}, {120.0, 75.0}}, LabelSide::Left));
    EXPECT_EQ(flagged(LayoutViolationKind::LeadersTouch), (std::vector<std::pair<int, int>>{{0, 2}}));
    EXPECT_TRUE(flagged(LayoutViolationKind::BoxesTooClose).empty());
    // The same two leaders, the boxes swapped: no crossing.
    std::swap(layout.labels[0].boxPx, layout.labels[2].boxPx);
    std::swap(layout.labels[0].leaderEndPx, layout.labels[2].leaderEndPx);
    EXPECT_TRUE(flagged(LayoutViolationKind::LeadersTouch).empty());
}

TEST_F(LabelLayoutCheck, ALeaderThroughAnotherLabelsBoxIsFlagged)
{
    // A small box between label 0's box and the hull, on label 0's leader (which is at y 91..97
    // for x 140..170); its own leader comes from above and stays above label 0's.
    paint(image, 190, 92, 3);
    layout.labels.push_back(label(3, {190, 92}, {{140.0, 85.0}, {170.0, 95.0}}, LabelSide::Left));
    EXPECT_EQ(flagged(LayoutViolationKind::LeaderTouchesBox), (std::vector<std::pair<int, int>>{{0, 2}}));
    EXPECT_TRUE(flagged(LayoutViolationKind::LeadersTouch).empty());
}

TEST_F(LabelLayoutCheck, AnAnchorOutsideItsSegmentIsFlagged)
{
    layout.labels[0].anchorPixel = {215, 100}; // a pixel of segment 2
    layout.labels[0].anchorPx = glm::dvec2(215.5, 100.5);
    layout.labels[0].leaderEndPx = {120.0, 87.5};
    const auto onOther = flagged(LayoutViolationKind::AnchorOutsideSegment);
    EXPECT_EQ(onOther, (std::vector<std::pair<int, int>>{{0, -1}}));
    layout.labels[0].anchorPixel = {150, 10}; // background
    EXPECT_EQ(flagged(LayoutViolationKind::AnchorOutsideSegment).size(), 1u);
    layout.labels[0].anchorPixel = {400, 10}; // outside the image
    EXPECT_EQ(flagged(LayoutViolationKind::AnchorOutsideSegment).size(), 1u);
}

TEST_F(LabelLayoutCheck, ABoxOutsideTheViewIsFlagged)
{
    layout.labels[1].boxPx = {{330.0, 80.0}, {410.0, 95.0}}; // 10 px beyond the right edge
    layout.labels[1].leaderEndPx = {330.0, 87.5};
    EXPECT_EQ(flagged(LayoutViolationKind::BoxOutsideImage), (std::vector<std::pair<int, int>>{{1, -1}}));
    layout.labels[1].boxPx = {{280.0, -2.0}, {380.0, 13.0}}; // above the top
    layout.labels[1].leaderEndPx = {280.0, 5.5};
    EXPECT_EQ(flagged(LayoutViolationKind::BoxOutsideImage).size(), 1u);
}

TEST_F(LabelLayoutCheck, ABoxOnTheHullIsFlagged)
{
    layout.labels[0].boxPx = {{90.0, 80.0}, {182.0, 95.0}}; // reaches 2 px into the hull
    layout.labels[0].leaderEndPx = {182.0, 87.5};
    EXPECT_EQ(flagged(LayoutViolationKind::BoxTouchesHull), (std::vector<std::pair<int, int>>{{0, -1}}));
}

TEST_F(LabelLayoutCheck, ALeaderThroughAnotherLabelsDotIsFlaggedWithAClearance)
{
    // A dot 2 px below the middle of label 0's leader, its label in the bottom row.
    const glm::dvec2 a = layout.labels[0].anchorPx, e = layout.labels[0].leaderEndPx;
    const glm::dvec2 mid = 0.5 * (a + e), normal = glm::normalize(glm::dvec2(-(e - a).y, (e - a).x));
    const glm::dvec2 dot = mid + 2.0 * (normal.y > 0 ? normal : -normal);
    const glm::ivec2 pixel(glm::floor(dot));
    paint(image, pixel.x, pixel.y, 3);
    layout.labels.push_back(label(3, pixel, {{130.0, 170.0}, {190.0, 185.0}}, LabelSide::Bottom));
    // Within the dot's radius: flagged with a clearance, and (the leaders not touching) not without.
    EXPECT_EQ(flagged(LayoutViolationKind::LeaderNearAnchor, 5.0), (std::vector<std::pair<int, int>>{{0, 2}}));
    EXPECT_TRUE(flagged(LayoutViolationKind::LeaderNearAnchor, 0.0).empty());
    EXPECT_TRUE(flagged(LayoutViolationKind::LeadersTouch).empty());
    // Through the dot's centre: the leaders touch, flagged even without a clearance.
    layout.labels[2].anchorPx = mid;
    EXPECT_FALSE(flagged(LayoutViolationKind::LeadersTouch).empty());
}

TEST_F(LabelLayoutCheck, ALeaderOffItsBoxAndDuplicatesAreFlagged)
{
    layout.labels[0].leaderEndPx = {110.0, 87.5}; // inside its box, not on its edge
    EXPECT_EQ(flagged(LayoutViolationKind::LeaderOffBox), (std::vector<std::pair<int, int>>{{0, -1}}));
    layout.labels[0].leaderEndPx = {120.0, 87.5};
    layout.labels.push_back(layout.labels[0]);
    layout.labels.back().boxPx = {{20.0, 140.0}, {120.0, 155.0}};
    layout.labels.back().leaderEndPx = {120.0, 147.5};
    EXPECT_EQ(flagged(LayoutViolationKind::DuplicateSegment).size(), 1u);
}
