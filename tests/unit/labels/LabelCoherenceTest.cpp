#include <gtest/gtest.h>

#include <cstdio>

#include "LabelTestScenes.hpp"
#include "core/labels/LabelCoherence.hpp"
#include "core/labels/LabelLayoutCheck.hpp"

using namespace ves;
using namespace ves::test;

namespace {
struct SequenceStats {
    double meanPxPerDegree = 0.0;
    int sideChanges = 0;
    int labelFrames = 0; // labels compared over all frame pairs
};

// Blobs rotating about the image centre by `stepDegrees` per frame; each frame laid out with or
// without the previous frame's layout.
SequenceStats runSequence(bool withPrevious, std::uint32_t seed, double stepDegrees, int frames)
{
    const Scene scene = organScene(640, 400, 20, seed);
    const auto requests = requestsFor(20, seed);
    LabelLayoutSettings settings;
    SequenceStats stats;
    LabelLayout previous;
    double sumPx = 0.0;
    for (int f = 0; f < frames; ++f) {
        const IdImage image = render(scene, f * stepDegrees * 3.141592653589793 / 180.0);
        LabelLayout layout = layoutLabels(image, requests, settings, withPrevious && f > 0 ? &previous : nullptr);
        EXPECT_TRUE(checkLabelLayout(image, layout, settings).empty());
        if (f > 0) {
            const LayoutDisplacement d = compareLayouts(previous, layout);
            sumPx += d.meanBoxDisplacementPx * d.labelsInBoth;
            stats.labelFrames += d.labelsInBoth;
            stats.sideChanges += d.sideChanges;
        }
        previous = std::move(layout);
    }
    stats.meanPxPerDegree = stats.labelFrames > 0 ? sumPx / stats.labelFrames / stepDegrees : 0.0;
    return stats;
}
} // namespace

TEST(LabelCoherence, CompareLayoutsMatchesBySegment)
{
    LabelLayout a, b;
    PlacedLabel l;
    l.segment = 1;
    l.boxPx = {{0, 0}, {10, 10}};
    a.labels.push_back(l);
    l.boxPx = {{3, 4}, {13, 14}};
    l.side = LabelSide::Right;
    b.labels.push_back(l);
    l.segment = 2;
    b.labels.push_back(l);
    const LayoutDisplacement d = compareLayouts(a, b);
    EXPECT_EQ(d.labelsInBoth, 1);
    EXPECT_DOUBLE_EQ(d.meanBoxDisplacementPx, 5.0);
    EXPECT_EQ(d.sideChanges, 1);
    EXPECT_EQ(compareLayouts(LabelLayout{}, b).meanBoxDisplacementPx, 0.0);
}

TEST(LabelCoherence, PreviousLayoutKeepsSidesAndReducesDisplacement)
{
    const double step = 2.0;
    const int frames = 30;
    double withSum = 0.0, withoutSum = 0.0;
    int withSides = 0, withoutSides = 0, labelFrames = 0;
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        const SequenceStats with = runSequence(true, seed, step, frames);
        const SequenceStats without = runSequence(false, seed, step, frames);
        std::printf("[ coherence] seed %u: %.3f px/deg with previous layout, %.3f px/deg without; "
                    "side changes %d vs %d over %d label-frames\n",
                    seed, with.meanPxPerDegree, without.meanPxPerDegree, with.sideChanges, without.sideChanges,
                    with.labelFrames);
        withSum += with.meanPxPerDegree;
        withoutSum += without.meanPxPerDegree;
        withSides += with.sideChanges;
        withoutSides += without.sideChanges;
        labelFrames += with.labelFrames;
    }
    EXPECT_LT(withSum, withoutSum);
    EXPECT_LE(withSides, withoutSides);
    EXPECT_LE(withSides, labelFrames / 50); // sides kept: at most 2 % of label-frames change side
}

namespace {
// A 300 x 200 image: a body rectangle with one organ square of side `organSide` px in its middle.
IdImage bodyWithOrgan(int bodyLeft, int bodyRight, int organSide)
{
    IdImage image;
    image.width = 300;
    image.height = 200;
    image.segmentIds.assign(300 * 200, 0);
    image.foreground.assign(300 * 200, 0);
    for (int y = 60; y < 140; ++y)
        for (int x = bodyLeft; x < bodyRight; ++x) {
            const auto i = static_cast<std::size_t>(y * 300 + x);
            image.foreground[i] = 1;
            const bool organ = std::abs(x - 150) < organSide / 2 + 1 && x - 150 >= -organSide / 2 &&
                               std::abs(y - 100) < organSide / 2 + 1 && y - 100 >= -organSide / 2;
            image.segmentIds[i] = organ ? 7 : 0;
        }
    return image;
}
} // namespace

TEST(LabelCoherence, ALabelNearTheAreaThresholdDoesNotFlicker)
{
    LabelLayoutSettings settings;
    settings.minVisibleAreaPx = 100;
    const std::vector<LabelRequest> requests{{7, "Organ", {40, 12}, 1.0, false}};
    const LabelLayout shown = layoutLabels(bodyWithOrgan(100, 200, 10), requests, settings); // 100 px
    ASSERT_EQ(shown.labels.size(), 1u);
    const IdImage smaller = bodyWithOrgan(100, 200, 8); // 64 px: above 0.6 * 100, below 100
    EXPECT_TRUE(layoutLabels(smaller, requests, settings).labels.empty()) << "a new label needs the full area";
    EXPECT_EQ(layoutLabels(smaller, requests, settings, &shown).labels.size(), 1u) << "a shown label stays";
    EXPECT_TRUE(layoutLabels(bodyWithOrgan(100, 200, 6), requests, settings, &shown).labels.empty())
        << "36 px is below the hysteresis";
}

TEST(LabelCoherence, ColumnsStayWhileTheHullShrinksALittle)
{
    LabelLayoutSettings settings;
    settings.minVisibleAreaPx = 10;
    const std::vector<LabelRequest> requests{{7, "Organ", {40, 12}, 1.0, false}};
    const LabelLayout wide = layoutLabels(bodyWithOrgan(100, 200, 10), requests, settings);
    ASSERT_EQ(wide.labels.size(), 1u);
    // The body narrows by 4 px per side (less than 15 % of its width): the column keeps its x.
    const IdImage narrower = bodyWithOrgan(104, 196, 10);
    const LabelLayout kept = layoutLabels(narrower, requests, settings, &wide);
    ASSERT_EQ(kept.labels.size(), 1u);
    EXPECT_EQ(kept.labels[0].side, wide.labels[0].side);
    EXPECT_DOUBLE_EQ(kept.labels[0].boxPx.min.x, wide.labels[0].boxPx.min.x);
    EXPECT_TRUE(checkLabelLayout(narrower, kept, settings).empty());
    // Without the previous layout the column hugs the narrower hull.
    const LabelLayout fresh = layoutLabels(narrower, requests, settings);
    ASSERT_EQ(fresh.labels.size(), 1u);
    EXPECT_NE(fresh.labels[0].boxPx.min.x, wide.labels[0].boxPx.min.x);
}

TEST(LabelCoherence, ChangingOnlyTheSelectionKeepsTheOtherBoxes)
{
    // The figure has just turned (the previous frame is 3 degrees away), then only the selection
    // changes, several times: every other label keeps its box within a pixel.
    const Scene scene = organScene(800, 600, 14, 21);
    std::vector<LabelRequest> requests = requestsFor(14, 21);
    LabelLayoutSettings settings;
    const LabelLayout turning = layoutLabels(render(scene, 0.0), requests, settings);
    const IdImage image = render(scene, 3.0 * 3.141592653589793 / 180.0);
    LabelLayout last = layoutLabels(image, requests, settings, &turning);
    ASSERT_GE(last.labels.size(), 8u);
    int compared = 0;
    std::uint32_t previouslySelected = 0;
    for (std::size_t pick = 0; pick < 4; ++pick) {
        const std::uint32_t selected = last.labels[pick * 2].segment;
        for (LabelRequest& r : requests) {
            r.selected = r.segment == selected;
            r.priority = std::floor(r.priority) + (r.selected ? 1e6 : 0.0) - (r.priority >= 1e6 ? 1e6 : 0.0);
        }
        const LabelLayout now = layoutLabels(image, requests, settings, &last);
        EXPECT_TRUE(checkLabelLayout(image, now, settings).empty());
        for (const PlacedLabel& before : last.labels) {
            if (before.segment == selected || before.segment == previouslySelected)
                continue;
            const auto it = std::find_if(now.labels.begin(), now.labels.end(),
                                         [&](const PlacedLabel& l) { return l.segment == before.segment; });
            ASSERT_NE(it, now.labels.end()) << "selecting " << selected << " dropped " << before.segment;
            EXPECT_LE(glm::length(it->boxPx.centre() - before.boxPx.centre()), 1.0)
                << "selecting " << selected << " moved " << before.segment;
            ++compared;
        }
        previouslySelected = selected;
        last = now;
    }
    EXPECT_GT(compared, 20);
}

TEST(LabelCoherence, LabelsFollowTheirAnchorsSideAfterAViewChange)
{
    // A wide, flat figure as seen from below, its organs spread across it; the previous frame (a
    // view from elsewhere) had every label in the left column. Labels go to their anchor's side
    // (both sides used), except those within a small band around the centre.
    Scene scene{800, 600, {}};
    scene.ellipses.push_back({{0.0, 0.0}, {240.0, 100.0}, 0.0, 1000});
    for (int i = 0; i < 12; ++i)
        scene.ellipses.push_back(
            {{-209.0 + 38.0 * i, (i % 3 - 1) * 30.0}, {14.0, 12.0}, 0.0, static_cast<std::uint32_t>(i + 1)});
    const IdImage image = render(scene);
    const auto requests = requestsFor(12, 3);
    LabelLayoutSettings settings;
    LabelLayout previous = layoutLabels(image, requests, settings);
    ASSERT_EQ(previous.labels.size(), 12u);
    for (PlacedLabel& l : previous.labels) {
        l.side = LabelSide::Left;
        l.boxPx = {{20.0, l.boxPx.min.y}, {20.0 + l.boxPx.width(), l.boxPx.max.y}};
    }
    const LabelLayout layout = layoutLabels(image, requests, settings, &previous);
    EXPECT_TRUE(checkLabelLayout(image, layout, settings).empty());
    double hullLeft = 800.0, hullRight = 0.0;
    for (const glm::ivec2& v : layout.hullPx) {
        hullLeft = std::min(hullLeft, double(v.x));
        hullRight = std::max(hullRight, double(v.x));
    }
    int left = 0, right = 0;
    for (const PlacedLabel& l : layout.labels) {
        left += l.side == LabelSide::Left;
        right += l.side == LabelSide::Right;
        const double across = (l.anchorPx.x - 0.5 * (hullLeft + hullRight)) / (hullRight - hullLeft);
        if (std::abs(across) > 0.1) {
            EXPECT_EQ(l.side, across < 0 ? LabelSide::Left : LabelSide::Right) << l.caption;
        }
    }
    EXPECT_GE(left, 5);
    EXPECT_GE(right, 5);
}
