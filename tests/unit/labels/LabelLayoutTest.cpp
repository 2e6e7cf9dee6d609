#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "LabelTestScenes.hpp"
#include "core/labels/LabelLayout.hpp"
#include "core/labels/LabelLayoutCheck.hpp"

using namespace ves;
using namespace ves::test;

namespace {

struct Case {
    IdImage image;
    std::vector<LabelRequest> requests;
    LabelLayoutSettings settings;
    std::string kind;
};

// Random test case of one of several kinds (chosen by the seed).
Case randomCase(std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto range = [&rng](int lo, int hi) {
        return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1));
    };
    Case c;
    int count = range(1, 20);
    switch (seed % 8) {
    case 0: {
        c.kind = "organ blobs";
        c.image = render(organScene(range(40, 320), range(30, 220), count, seed, seed % 16 == 0), unit(rng) * 6.28);
        break;
    }
    case 1: {
        c.kind = "thin lines";
        c.image = emptyImage(range(20, 200), range(20, 150));
        for (int i = 1; i <= count; ++i) {
            const int x0 = range(0, c.image.width - 1), y0 = range(0, c.image.height - 1);
            const int len = range(1, 60), dir = range(0, 3);
            for (int t = 0; t < len; ++t)
                paint(c.image, x0 + (dir != 1 ? t : 0),
                      y0 + (dir == 1   ? t
                            : dir == 2 ? t
                            : dir == 3 ? -t
                                       : 0),
                      static_cast<std::uint32_t>(i));
        }
        break;
    }
    case 2: {
        c.kind = "border blobs";
        Scene scene{range(30, 250), range(30, 200), {}};
        for (int i = 1; i <= count; ++i) {
            const double x = (unit(rng) < 0.5 ? -0.5 : 0.5) * scene.width * (0.8 + 0.4 * unit(rng));
            const double y = (unit(rng) - 0.5) * scene.height * 1.2;
            scene.ellipses.push_back(
                {{x, y}, {3.0 + 30.0 * unit(rng), 3.0 + 30.0 * unit(rng)}, unit(rng), static_cast<std::uint32_t>(i)});
        }
        c.image = render(scene);
        break;
    }
    case 3: {
        c.kind = "whole image one segment";
        c.image = emptyImage(range(1, 200), range(1, 200));
        for (auto& f : c.image.foreground)
            f = 1;
        for (auto& id : c.image.segmentIds)
            id = 1;
        break;
    }
    case 4: {
        c.kind = "no segment";
        c.image = emptyImage(range(0, 120), range(0, 120));
        if (seed % 16 == 4) // only unlabelled tissue
            c.image = render(Scene{c.image.width, c.image.height, {{{0.0, 0.0}, {20.0, 15.0}, 0.3, 999}}});
        break;
    }
    case 5: {
        c.kind = "60 small segments";
        count = 60;
        c.image = render(organScene(range(200, 420), range(150, 300), count, seed, seed % 3 == 0));
        break;
    }
    case 6: {
        c.kind = "tiny viewport";
        c.image = render(organScene(range(1, 24), range(1, 24), count, seed));
        break;
    }
    default: {
        c.kind = "noise";
        c.image = emptyImage(range(5, 60), range(5, 60));
        for (std::size_t i = 0; i < c.image.foreground.size(); ++i) {
            c.image.foreground[i] = rng() % 3 != 0;
            c.image.segmentIds[i] = static_cast<std::uint32_t>(range(1, count));
        }
        break;
    }
    }
    std::uint32_t selected = rng() % 2 == 0 ? static_cast<std::uint32_t>(range(1, count)) : 0;
    c.requests = requestsFor(count, seed, selected);
    if (rng() % 4 == 0)
        for (auto& r : c.requests)
            r.textSizePx *= 0.3f; // small captions: many fit
    c.settings.reductionFactor = range(1, 4);
    c.settings.boxMarginPx = range(0, 6);
    c.settings.hullGapPx = range(0, 15);
    c.settings.viewportPaddingPx = range(0, 10);
    c.settings.boxPaddingPx = range(0, 3);
    c.settings.minVisibleAreaPx = range(0, 100);
    return c;
}

std::map<std::uint32_t, std::int64_t> areas(const IdImage& image)
{
    std::map<std::uint32_t, std::int64_t> a;
    for (std::size_t i = 0; i < image.foreground.size(); ++i)
        if (image.foreground[i])
            ++a[image.segmentIds[i]];
    return a;
}

// Every guarantee, checked here independently of layoutLabels' own check where cheap.
void expectGuarantees(const Case& c, const LabelLayout& layout)
{
    const auto violations = checkLabelLayout(c.image, layout, c.settings);
    for (const auto& v : violations)
        ADD_FAILURE() << toString(v);
    const auto area = areas(c.image);
    // Every request accounted for exactly once, with a consistent reason.
    std::map<std::uint32_t, int> seen;
    for (const PlacedLabel& l : layout.labels) {
        ++seen[l.segment];
        EXPECT_TRUE(inSegment(c.image, l.anchorPixel.x, l.anchorPixel.y, l.segment));
        EXPECT_EQ(l.anchorPx, glm::dvec2(l.anchorPixel) + 0.5);
        const auto it = area.find(l.segment);
        ASSERT_NE(it, area.end());
        EXPECT_TRUE(it->second >= c.settings.minVisibleAreaPx || l.selected) << "label for a too small segment";
        EXPECT_GE(l.boxPx.min.x, 0.0);
        EXPECT_GE(l.boxPx.min.y, 0.0);
        EXPECT_LE(l.boxPx.max.x, c.image.width);
        EXPECT_LE(l.boxPx.max.y, c.image.height);
    }
    for (const DroppedLabel& d : layout.dropped) {
        ++seen[d.segment];
        const auto it = area.find(d.segment);
        const std::int64_t a = it == area.end() ? 0 : it->second;
        EXPECT_EQ(d.reason == DropReason::NotVisible, a == 0);
        EXPECT_TRUE(d.reason != DropReason::TooSmall || a < c.settings.minVisibleAreaPx);
    }
    EXPECT_EQ(seen.size(), c.requests.size());
    for (const auto& [segment, n] : seen)
        EXPECT_EQ(n, 1) << "segment " << segment;
    // The hull holds every foreground pixel entirely (all four corners on the inner side).
    const auto& hull = layout.hullPx;
    const bool anyForeground =
        std::any_of(c.image.foreground.begin(), c.image.foreground.end(), [](auto f) { return f != 0; });
    EXPECT_EQ(hull.empty(), !anyForeground);
    if (hull.size() >= 3)
        for (int y = 0; y < c.image.height; ++y)
            for (int x = 0; x < c.image.width; ++x) {
                if (!c.image.foreground[static_cast<std::size_t>(y) * c.image.width + x])
                    continue;
                for (const glm::ivec2 corner :
                     {glm::ivec2(x, y), glm::ivec2(x + 1, y + 1), glm::ivec2(x + 1, y), glm::ivec2(x, y + 1)})
                    for (std::size_t i = 0; i < hull.size(); ++i) {
                        const glm::ivec2 a = hull[i], b = hull[(i + 1) % hull.size()];
                        ASSERT_GE(static_cast<std::int64_t>(b.x - a.x) * (corner.y - a.y) -
                                      static_cast<std::int64_t>(b.y - a.y) * (corner.x - a.x),
                                  0);
                    }
            }
}

} // namespace

TEST(LabelLayout, GuaranteesHoldOnThousandsOfRandomImages)
{
    std::map<std::string, std::pair<int, int>> placedPerKind; // labels placed, requests
    int selectedChecked = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::uint32_t seed = 0; seed < 3000; ++seed) {
        const Case c = randomCase(seed);
        SCOPED_TRACE("seed " + std::to_string(seed) + " (" + c.kind + ")");
        const LabelLayout layout = layoutLabels(c.image, c.requests, c.settings);
        expectGuarantees(c, layout);
        placedPerKind[c.kind].first += static_cast<int>(layout.labels.size());
        placedPerKind[c.kind].second += static_cast<int>(c.requests.size());
        // The selected label is present whenever it can be placed on its own.
        for (const LabelRequest& r : c.requests) {
            if (!r.selected)
                continue;
            const LabelLayout alone = layoutLabels(c.image, {r}, c.settings);
            if (alone.labels.empty())
                continue;
            ++selectedChecked;
            EXPECT_TRUE(std::any_of(layout.labels.begin(), layout.labels.end(),
                                    [&r](const PlacedLabel& l) { return l.segment == r.segment; }))
                << "selected segment " << r.segment << " missing";
        }
        if (seed % 50 == 0) { // deterministic
            const LabelLayout again = layoutLabels(c.image, c.requests, c.settings);
            ASSERT_EQ(again.labels.size(), layout.labels.size());
            for (std::size_t i = 0; i < layout.labels.size(); ++i)
                EXPECT_EQ(again.labels[i].boxPx.min, layout.labels[i].boxPx.min);
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& [kind, counts] : placedPerKind)
        std::printf("[ layout   ] %-24s %5d of %5d requests placed\n", kind.c_str(), counts.first, counts.second);
    std::printf("[ layout   ] selected label checked in %d cases; %.2f s\n", selectedChecked, seconds);
    EXPECT_GT(selectedChecked, 300);
}

TEST(LabelLayout, TextbookFigureKeepsEveryLabelWhenThereIsRoom)
{
    const IdImage image = render(organScene(800, 600, 12, 5));
    const auto requests = requestsFor(12, 5);
    const LabelLayout layout = layoutLabels(image, requests);
    EXPECT_TRUE(checkLabelLayout(image, layout, LabelLayoutSettings{}).empty());
    int placedOrTooSmall = static_cast<int>(layout.labels.size());
    for (const auto& d : layout.dropped)
        placedOrTooSmall += d.reason != DropReason::NoRoom;
    EXPECT_EQ(placedOrTooSmall, 12);
    for (const PlacedLabel& l : layout.labels) {
        // Columns beside the figure, on the side of the anchor.
        EXPECT_TRUE(l.side == LabelSide::Left || l.side == LabelSide::Right);
        if (l.side == LabelSide::Left) {
            EXPECT_LT(l.anchorPx.x, 400.0 + 150.0);
        } else {
            EXPECT_GT(l.anchorPx.x, 400.0 - 150.0);
        }
    }
}

TEST(LabelLayout, SelectedSegmentBelowTheAreaThresholdStillGetsALabel)
{
    IdImage image = render(organScene(400, 300, 3, 11));
    paint(image, 200, 150, 77); // one pixel of segment 77
    std::vector<LabelRequest> requests = requestsFor(3, 11);
    requests.push_back({77, "tiny", {40.0f, 12.0f}, 0.0, true});
    requests.push_back({78, "absent", {40.0f, 12.0f}, 9.0, false});
    LabelLayoutSettings settings;
    settings.minVisibleAreaPx = 50;
    const LabelLayout layout = layoutLabels(image, requests, settings);
    const auto it =
        std::find_if(layout.labels.begin(), layout.labels.end(), [](const auto& l) { return l.segment == 77; });
    ASSERT_NE(it, layout.labels.end());
    EXPECT_EQ(it->anchorPixel, glm::ivec2(200, 150));
    EXPECT_TRUE(it->selected);
    const auto absent =
        std::find_if(layout.dropped.begin(), layout.dropped.end(), [](const auto& d) { return d.segment == 78; });
    ASSERT_NE(absent, layout.dropped.end());
    EXPECT_EQ(absent->reason, DropReason::NotVisible);
    // Unselected, the same pixel is too small.
    requests[3].selected = false;
    const LabelLayout unselected = layoutLabels(image, requests, settings);
    const auto small = std::find_if(unselected.dropped.begin(), unselected.dropped.end(),
                                    [](const auto& d) { return d.segment == 77; });
    ASSERT_NE(small, unselected.dropped.end());
    EXPECT_EQ(small->reason, DropReason::TooSmall);
}

TEST(LabelLayout, DropsTheLeastImportantWhenThereIsNoRoom)
{
    // A figure filling most of a short image: room for a few labels only.
    const IdImage image = render(organScene(360, 120, 30, 3));
    std::vector<LabelRequest> requests = requestsFor(30, 3, 30);
    for (std::size_t i = 0; i < requests.size(); ++i)
        requests[i].priority = static_cast<double>(i % 3);
    LabelLayoutSettings settings;
    settings.minVisibleAreaPx = 1;
    const LabelLayout layout = layoutLabels(image, requests, settings);
    EXPECT_TRUE(checkLabelLayout(image, layout, settings).empty());
    ASSERT_FALSE(layout.labels.empty());
    int noRoom = 0;
    for (const auto& d : layout.dropped)
        noRoom += d.reason == DropReason::NoRoom;
    EXPECT_GT(noRoom, 0);
    EXPECT_TRUE(std::any_of(layout.labels.begin(), layout.labels.end(), [](const auto& l) { return l.segment == 30; }));
    // Mostly high-priority labels survive.
    double meanPlaced = 0.0;
    for (const auto& l : layout.labels)
        meanPlaced += l.priority;
    meanPlaced /= static_cast<double>(layout.labels.size());
    EXPECT_GT(meanPlaced, 1.0);
}

TEST(LabelLayout, RejectsInvalidInput)
{
    IdImage image = emptyImage(8, 8);
    const std::vector<LabelRequest> one{{1, "a", {10.0f, 5.0f}, 1.0, false}};
    image.segmentIds.pop_back();
    EXPECT_THROW(layoutLabels(image, one), std::invalid_argument);
    image = emptyImage(8, 8);
    image.height = -8;
    EXPECT_THROW(layoutLabels(image, one), std::invalid_argument);
    image = emptyImage(8, 8);
    EXPECT_THROW(layoutLabels(image, {one[0], one[0]}), std::invalid_argument);
    EXPECT_THROW(layoutLabels(image, {{1, "a", {-1.0f, 5.0f}, 1.0, false}}), std::invalid_argument);
    EXPECT_THROW(layoutLabels(image, {{1, "a", {NAN, 5.0f}, 1.0, false}}), std::invalid_argument);
    EXPECT_THROW(layoutLabels(image, {{1, "a", {1.0f, 5.0f}, INFINITY, false}}), std::invalid_argument);
    LabelLayoutSettings settings;
    settings.reductionFactor = 0;
    EXPECT_THROW(layoutLabels(image, one, settings), std::invalid_argument);
    settings = {};
    settings.boxMarginPx = -1.0;
    EXPECT_THROW(layoutLabels(image, one, settings), std::invalid_argument);
    // Valid but empty: nothing visible, nothing thrown.
    const LabelLayout layout = layoutLabels(emptyImage(0, 0), one);
    EXPECT_TRUE(layout.labels.empty());
    ASSERT_EQ(layout.dropped.size(), 1u);
    EXPECT_EQ(layout.dropped[0].reason, DropReason::NotVisible);
}

TEST(LabelLayout, NoLeaderPassesThroughAnotherLabelsDot)
{
    // Organs in rows, each row's dots level with each other: a straight leader from an inner organ
    // to its column runs through the outer organs' dots unless the layout turns it away.
    Scene scene{800, 600, {}};
    scene.ellipses.push_back({{0.0, 0.0}, {220.0, 250.0}, 0.0, 1000});
    std::uint32_t segment = 1;
    for (int row = 0; row < 4; ++row)
        for (int k = 0; k < 3; ++k)
            for (int side : {-1, 1})
                scene.ellipses.push_back(
                    {{side * (40.0 + 55.0 * k), -150.0 + 100.0 * row}, {14.0, 12.0}, 0.0, segment++});
    const IdImage image = render(scene);
    const int count = static_cast<int>(segment - 1);
    const auto requests = requestsFor(count, 8);
    LabelLayoutSettings settings;
    const LabelLayout layout = layoutLabels(image, requests, settings);
    EXPECT_TRUE(checkLabelLayout(image, layout, settings).empty());
    EXPECT_GE(static_cast<int>(layout.labels.size()), count * 3 / 4) << "turned away, not dropped";
    // Independently of the checker: every leader keeps the clearance from every other dot.
    for (const PlacedLabel& a : layout.labels)
        for (const PlacedLabel& b : layout.labels) {
            if (&a == &b)
                continue;
            const glm::dvec2 d = a.leaderEndPx - a.anchorPx;
            const double t = std::clamp(glm::dot(b.anchorPx - a.anchorPx, d) / glm::dot(d, d), 0.0, 1.0);
            EXPECT_GE(glm::length(a.anchorPx + t * d - b.anchorPx), settings.anchorClearancePx)
                << a.caption << "'s leader passes " << b.caption << "'s dot";
        }
}

// What a click or hover names (the canvas asks this for every mouse position): the box with its
// edges, nothing just outside, the first of two overlapping boxes in layout order.
TEST(LabelLayout, LabelAtHitsCaptionBoxesEdgesIncluded)
{
    LabelLayout layout;
    PlacedLabel a, b;
    a.segment = 3;
    a.boxPx = {{10.0, 20.0}, {60.0, 34.0}};
    b.segment = 7;
    b.boxPx = {{50.0, 30.0}, {90.0, 44.0}};
    layout.labels = {a, b};
    ASSERT_NE(layout.labelAt({10.0, 20.0}), nullptr);
    EXPECT_EQ(layout.labelAt({10.0, 20.0})->segment, 3u);
    EXPECT_EQ(layout.labelAt({60.0, 34.0})->segment, 3u);
    EXPECT_EQ(layout.labelAt({55.0, 32.0})->segment, 3u); // both boxes: the first
    EXPECT_EQ(layout.labelAt({89.0, 43.0})->segment, 7u);
    EXPECT_EQ(layout.labelAt({9.999, 25.0}), nullptr);
    EXPECT_EQ(layout.labelAt({70.0, 20.0}), nullptr);
    EXPECT_EQ(layout.labelAt({95.0, 40.0}), nullptr);
    EXPECT_EQ(LabelLayout{}.labelAt({0.0, 0.0}), nullptr);
}
