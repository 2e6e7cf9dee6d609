// Labels over real renderings (L1, L2): the layout from the GPU's ID map keeps every guarantee,
// the captions come from the description in the chosen language, and drawing them changes the
// pixels of the boxes, leader lines and dots only.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "../unit/TestUtil.hpp"
#include "GpuTestSupport.hpp"
#include "core/io/Dataset.hpp"
#include "core/labels/LabelLayoutCheck.hpp"
#include "core/phantom/Phantom.hpp"
#include "render/LabelOverlay.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

struct Frame {
    std::vector<std::uint8_t> plain, labelled; // RGBA, top row first
    LabelLayout layout;
    IdImage ids;
};

Frame renderLabelled(const Dataset& data, Scene scene, int width, int height, const std::string& language = "")
{
    VolumeRenderer renderer;
    renderer.setData(data.ct, &*data.labels);
    OffscreenTarget target(width, height);
    scene.settings.jitter = false;
    renderer.render(scene, target.target(), {true});
    Frame f;
    f.plain = target.readPixels();
    LabelOverlay overlay;
    const IdMap map = renderer.readIdMap();
    f.ids = toIdImage(map);
    f.layout = overlay.update(map, scene, data.anatomy, language);
    overlay.draw(target.target());
    f.labelled = target.readPixels();
    return f;
}

void expectGuarantees(const Frame& f, const Scene& scene, const Anatomy& anatomy, std::size_t minLabels)
{
    EXPECT_GE(f.layout.labels.size(), minLabels);
    const std::vector<LayoutViolation> violations = checkLabelLayout(f.ids, f.layout, LabelLayoutSettings{});
    for (const LayoutViolation& v : violations)
        ADD_FAILURE() << toString(v);
    for (const PlacedLabel& l : f.layout.labels) {
        ASSERT_LT(l.segment, scene.segments.size());
        EXPECT_NE(l.segment, 0u) << "unlabelled tissue gets no label";
        EXPECT_EQ(scene.segments[l.segment].visibility, SegmentVisibility::Visible);
        EXPECT_TRUE(inSegment(f.ids, l.anchorPixel.x, l.anchorPixel.y, l.segment)) << l.caption;
        EXPECT_NE(anatomy.findLabel(scene.segments[l.segment].labelValue), nullptr) << l.caption;
    }
}

} // namespace

TEST(LabelOverlay, PhantomLabelsKeepEveryGuaranteeAndDrawOnlyWhereTheyAre)
{
    context();
    PhantomData phantom = generatePhantom(4.0);
    Dataset data{"phantom", std::move(phantom.ct), std::move(phantom.labels), std::move(phantom.anatomy), {}};
    Scene scene = makeInitialScene(data);
    const int width = 640, height = 480;
    const Frame f = renderLabelled(data, scene, width, height);
    expectGuarantees(f, scene, data.anatomy, 15);
    // Pixels changed by drawing: every box holds text, and nothing changes far from the labels.
    const auto changedAt = [&](int x, int yDown) {
        const std::size_t i = (static_cast<std::size_t>(yDown) * width + static_cast<std::size_t>(x)) * 4;
        return std::abs(f.plain[i] - f.labelled[i]) + std::abs(f.plain[i + 1] - f.labelled[i + 1]) +
                   std::abs(f.plain[i + 2] - f.labelled[i + 2]) >
               0;
    };
    const double reachPx = 6.0; // dot radius + halo + anti-aliasing
    for (const PlacedLabel& l : f.layout.labels) {
        int changed = 0;
        for (int y = int(l.boxPx.min.y); y < int(l.boxPx.max.y); ++y)
            for (int x = int(l.boxPx.min.x); x < int(l.boxPx.max.x); ++x)
                changed += changedAt(x, y);
        EXPECT_GT(changed, 20) << "no text drawn for " << l.caption;
    }
    const auto nearLabel = [&](glm::dvec2 p) {
        for (const PlacedLabel& l : f.layout.labels) {
            if (p.x >= l.boxPx.min.x - reachPx && p.x <= l.boxPx.max.x + reachPx && p.y >= l.boxPx.min.y - reachPx &&
                p.y <= l.boxPx.max.y + reachPx)
                return true;
            const glm::dvec2 d = l.leaderEndPx - l.anchorPx;
            const double t =
                glm::dot(d, d) > 0 ? glm::clamp(glm::dot(p - l.anchorPx, d) / glm::dot(d, d), 0.0, 1.0) : 0;
            if (glm::length(p - (l.anchorPx + t * d)) <= reachPx)
                return true;
        }
        return false;
    };
    int strayChanges = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            strayChanges += changedAt(x, y) && !nearLabel({x + 0.5, y + 0.5});
    EXPECT_EQ(strayChanges, 0);
}

TEST(LabelOverlay, CaptionsFollowTheLanguageIncludingNonAscii)
{
    context();
    PhantomData phantom = generatePhantom(4.0);
    Dataset data{"phantom", std::move(phantom.ct), std::move(phantom.labels), std::move(phantom.anatomy), {}};
    Scene scene = makeInitialScene(data);
    const Frame f = renderLabelled(data, scene, 640, 480, "sv");
    expectGuarantees(f, scene, data.anatomy, 15);
    bool nonAscii = false;
    for (const PlacedLabel& l : f.layout.labels) {
        const AnatomyLabel* label = data.anatomy.findLabel(scene.segments[l.segment].labelValue);
        EXPECT_EQ(l.caption, localized(label->caption, "sv"));
        for (const char c : l.caption)
            nonAscii |= static_cast<unsigned char>(c) >= 0x80;
    }
    EXPECT_TRUE(nonAscii) << "expected a Swedish caption with å, ä or ö";
}

TEST(LabelOverlay, SelectedSegmentIsLabelledAndHighlighted)
{
    context();
    PhantomData phantom = generatePhantom(4.0);
    Dataset data{"phantom", std::move(phantom.ct), std::move(phantom.labels), std::move(phantom.anatomy), {}};
    Scene scene = makeInitialScene(data);
    const Frame before = renderLabelled(data, scene, 640, 480);
    ASSERT_FALSE(before.layout.labels.empty());
    const std::uint32_t chosen = before.layout.labels.back().segment;
    scene.selectedSegment = static_cast<int>(chosen);
    const Frame after = renderLabelled(data, scene, 640, 480);
    bool found = false;
    for (const PlacedLabel& l : after.layout.labels)
        if (l.segment == chosen) {
            found = true;
            EXPECT_TRUE(l.selected);
        } else {
            EXPECT_FALSE(l.selected);
        }
    EXPECT_TRUE(found);
    // The organ itself is tinted towards the selection colour in the rendering.
    double shift = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < after.ids.segmentIds.size(); ++i)
        if (after.ids.foreground[i] && after.ids.segmentIds[i] == chosen) {
            const int x = static_cast<int>(i % 640), yDown = static_cast<int>(i / 640);
            const std::size_t p = (static_cast<std::size_t>(yDown) * 640 + static_cast<std::size_t>(x)) * 4;
            shift += std::abs(int(after.plain[p]) - int(before.plain[p])) +
                     std::abs(int(after.plain[p + 2]) - int(before.plain[p + 2]));
            ++n;
        }
    ASSERT_GT(n, 0);
    EXPECT_GT(shift / n, 10.0) << "selected organ not highlighted";
}

TEST(LabelOverlay, RealCtFromTheFrontAndTheSideReadsLikeAFigure)
{
    const auto dir = ves::test::realDataDir();
    if (!std::filesystem::exists(dir / "ct.nii.gz"))
        GTEST_SKIP() << "real data not found at " << dir << " (the real data set is optional)";
    context();
    Diagnostics d;
    const Dataset data = loadDataset(ves::test::realCtSpec(), d);
    for (const StandardView view : {StandardView::Anterior, StandardView::Left}) {
        Scene scene = makeInitialScene(data);
        glm::dvec3 centre;
        double radius = 1;
        boundingSphere(data.ct.grid, centre, radius);
        scene.camera = standardViewCamera(view, centre, radius, scene.camera.fovYDegrees);
        const Frame f = renderLabelled(data, scene, 800, 600);
        expectGuarantees(f, scene, data.anatomy, 15);
    }
}
