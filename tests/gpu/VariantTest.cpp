// Shader variants (R7) and the ID map (R8).
#include <gtest/gtest.h>

#include "core/Dataset.hpp"
#include "render/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

EglContext& context()
{
    static EglContext instance;
    return instance;
}

// Two nested boxes: segment 1 (outer shell, label 3) and segment 2 (inner core, label 7).
struct Nested {
    Volume ct;
    LabelMap labels;
    Scene scene;
};

Nested nestedBoxes()
{
    Nested n;
    n.ct.grid.dims = {20, 20, 20};
    n.ct.values.resize(n.ct.grid.voxelCount());
    std::vector<std::int64_t> raw(n.ct.grid.voxelCount());
    for (int k = 0; k < 20; ++k)
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 20; ++i) {
                const bool inner = i >= 6 && i < 14 && j >= 6 && j < 14 && k >= 6 && k < 14;
                const bool outer = i >= 2 && i < 18 && j >= 2 && j < 18 && k >= 2 && k < 18;
                raw[n.ct.index(i, j, k)] = inner ? 7 : outer ? 3 : 0;
                n.ct.values[n.ct.index(i, j, k)] = inner ? 300.0f : outer ? 40.0f : -1000.0f;
            }
    n.labels = makeLabelMap(n.ct.grid, ScalarType::UInt8, raw, "nested");
    Anatomy anatomy;
    n.scene = Scene::forData(&n.labels, anatomy);
    n.scene.segments[0].visibility = SegmentVisibility::Hidden;
    glm::dvec3 centre;
    double radius;
    boundingSphere(n.ct.grid, centre, radius);
    n.scene.camera = standardViewCamera(StandardView::Anterior, centre, radius);
    return n;
}

} // namespace

TEST(Variants, InvalidCombinationsAreRejectedWithAReason)
{
    EXPECT_FALSE(ShaderVariant{kShadingBlinnPhong | kShadingTone}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kMeasureSegment | kSegmented}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kImportance | kSegmented}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kImportance | kMeasureSegment}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kIdOutput}.invalidReason().empty());
    EXPECT_TRUE(ShaderVariant{kImportance | kMeasureSegment | kSegmented | kLens}.invalidReason().empty());
    context();
    VolumeRenderer renderer;
    EXPECT_THROW(renderer.program(ShaderVariant{kShadingBlinnPhong | kShadingTone}), std::runtime_error);
}

TEST(Variants, SceneCallsOnlyForWhatItShows)
{
    Nested n = nestedBoxes();
    Scene& s = n.scene;
    s.settings.shading = ShadingMode::None;
    s.settings.emptySpaceSkipping = false;
    EXPECT_EQ(ShaderVariant::forScene(s, true, false).flags, kSegmented);
    s.settings.composition = CompositionMode::ImportanceAware;
    s.settings.weights = {};
    s.settings.weights.global = 0.0; // global weight 0: plain front-to-back, no importance code
    EXPECT_EQ(ShaderVariant::forScene(s, true, false).flags, kSegmented);
    s.settings.weights.global = 1.0;
    EXPECT_EQ(ShaderVariant::forScene(s, true, false).flags, kSegmented | kImportance | kMeasureSegment);
    s.lens.enabled = true;
    EXPECT_TRUE(ShaderVariant::forScene(s, true, false).has(kLens));
    EXPECT_FALSE(ShaderVariant::forScene(s, true, false).needsGradient());
    s.settings.weights.silhouette = 1.0;
    EXPECT_TRUE(ShaderVariant::forScene(s, true, false).needsGradient());
}

TEST(Variants, EveryValidVariantCompilesAndRenders)
{
    context();
    Nested n = nestedBoxes();
    VolumeRenderer segmented, plain;
    segmented.setData(n.ct, &n.labels);
    plain.setData(n.ct, nullptr);
    const std::vector<ShaderVariant> variants = allValidVariants();
    EXPECT_GT(variants.size(), 100u);
    for (const ShaderVariant& v : variants) {
        VolumeRenderer& r = v.has(kSegmented) ? segmented : plain;
        EXPECT_NO_THROW(r.program(v)) << v.name();
    }
    // And a frame through the full pipeline with everything on.
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {1, 1, 1, 1, 1, 1};
    n.scene.settings.silhouetteDarkening = 1.0;
    n.scene.lens.enabled = true;
    OffscreenTarget target(16, 16);
    segmented.render(n.scene, target.target(), {true});
    EXPECT_EQ(segmented.lastVariant().flags, kSegmented | kShadingBlinnPhong | kImportance | kMeasureIntensity |
                                                 kMeasureGradient | kMeasureSilhouette | kMeasureSegment |
                                                 kMeasureBackground | kLens | kIdOutput | kSilhouetteDarkening |
                                                 kEmptySpaceSkipping);
}

TEST(IdMap, NamesTheFrontSegmentAndSeesTheInnerOneWhenTheOuterIsHidden)
{
    context();
    Nested n = nestedBoxes();
    n.scene.settings.shading = ShadingMode::None;
    VolumeRenderer renderer;
    renderer.setData(n.ct, &n.labels);
    OffscreenTarget target(40, 40);
    renderer.render(n.scene, target.target(), {true});
    IdMap map = renderer.readIdMap();
    ASSERT_EQ(map.width, 40);
    const std::size_t centre = 20 * 40 + 20;
    EXPECT_EQ(n.scene.segments[map.segment[centre]].labelValue, 3); // the opaque outer box
    EXPECT_EQ(map.segment[0], 0u);                                  // a corner misses the volume
    EXPECT_LT(map.depthMm[0], 0.0f);
    EXPECT_GE(map.depthMm[centre], 0.0f);
    const float outerDepth = map.depthMm[centre];

    n.scene.segments[static_cast<std::size_t>(n.scene.segmentOfLabel(3))].visibility = SegmentVisibility::Hidden;
    renderer.render(n.scene, target.target(), {true});
    map = renderer.readIdMap();
    EXPECT_EQ(n.scene.segments[map.segment[centre]].labelValue, 7);
    EXPECT_NEAR(map.depthMm[centre] - outerDepth, 4.0f, 1.01f); // the core starts 4 voxels further in
}

TEST(Composition, ZeroGlobalWeightRendersExactlyThePlainImage)
{
    context();
    Nested n = nestedBoxes();
    n.scene.segments[1].opacityPerMm = 0.1;
    VolumeRenderer renderer;
    renderer.setData(n.ct, &n.labels);
    OffscreenTarget target(48, 48);
    renderer.render(n.scene, target.target());
    const auto plain = target.readPixels();
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {0, 1, 1, 1, 1, 1};
    renderer.render(n.scene, target.target());
    EXPECT_EQ(target.readPixels(), plain);
}

TEST(Composition, ImportanceAwareEarlyExitChangesNoPixelBeyondTheErtTolerance)
{
    context();
    Nested n = nestedBoxes();
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {1, 0.2, 0.3, 0.2, 1, 0.5};
    n.scene.segments[static_cast<std::size_t>(n.scene.segmentOfLabel(7))].importance = 6.0;
    n.scene.settings.jitter = false;
    VolumeRenderer renderer;
    renderer.setData(n.ct, &n.labels);
    OffscreenTarget target(48, 48);
    n.scene.settings.ertThreshold = 1.0; // no early exit: the exact image
    renderer.render(n.scene, target.target());
    const auto exact = target.readPixels();
    const double threshold = 0.98;
    n.scene.settings.ertThreshold = threshold;
    renderer.render(n.scene, target.target());
    const auto early = target.readPixels();
    int maxDiff = 0;
    for (std::size_t i = 0; i < exact.size(); ++i)
        maxDiff = std::max(maxDiff, std::abs(int(exact[i]) - int(early[i])));
    // What is left after the exit weighs at most 1 - threshold (plus 8-bit rounding).
    EXPECT_LE(maxDiff, static_cast<int>(std::ceil((1.0 - threshold) * 255.0)) + 1);
    // And the important core really shows through the opaque shell in the exact image.
    const std::size_t centre = (24 * 48 + 24) * 4;
    n.scene.settings.composition = CompositionMode::FrontToBack;
    renderer.render(n.scene, target.target());
    const auto plainImage = target.readPixels();
    int centreDiff = 0;
    for (int c = 0; c < 3; ++c)
        centreDiff += std::abs(int(plainImage[centre + c]) - int(exact[centre + c]));
    EXPECT_GT(centreDiff, 20);
}

TEST(EmptySpaceSkipping, ChangesNoPixelAndSkipsHiddenSegments)
{
    context();
    Nested n = nestedBoxes();
    n.scene.settings.jitter = false;
    VolumeRenderer renderer;
    renderer.setData(n.ct, &n.labels);
    OffscreenTarget target(48, 48);
    const auto renderBoth = [&](const char* what) {
        n.scene.settings.emptySpaceSkipping = true;
        renderer.render(n.scene, target.target(), {true});
        EXPECT_TRUE(renderer.lastVariant().has(kEmptySpaceSkipping));
        const auto skipped = target.readPixels();
        const IdMap skippedIds = renderer.readIdMap();
        n.scene.settings.emptySpaceSkipping = false;
        renderer.render(n.scene, target.target(), {true});
        EXPECT_EQ(target.readPixels(), skipped) << what;
        EXPECT_EQ(renderer.readIdMap().segment, skippedIds.segment) << what;
    };
    renderBoth("all visible");
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {1, 0.3, 0.3, 0.3, 1, 0.2};
    renderBoth("importance-aware");
    n.scene.segments[static_cast<std::size_t>(n.scene.segmentOfLabel(3))].visibility = SegmentVisibility::Hidden;
    n.scene.camera = standardViewCamera(StandardView::Left, n.scene.camera.targetMm, 30.0);
    renderBoth("outer hidden, side view");
    EXPECT_GT(renderer.emptyBlockFraction(), 0.5); // only the core's blocks remain
}

TEST(ProgressiveQuality, ReducedResolutionAndSamplesStayCloseToTheFullFrame)
{
    context();
    Nested n = nestedBoxes();
    n.scene.segments[1].opacityPerMm = 0.08;
    VolumeRenderer renderer;
    renderer.setData(n.ct, &n.labels);
    OffscreenTarget target(64, 64);
    renderer.render(n.scene, target.target());
    const auto full = target.readPixels();
    RenderOptions interactive;
    interactive.resolutionScale = 0.5;
    interactive.sampleScale = 0.5;
    renderer.render(n.scene, target.target(), interactive);
    const auto reduced = target.readPixels();
    ASSERT_EQ(full.size(), reduced.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < full.size(); ++i)
        sum += std::abs(int(full[i]) - int(reduced[i]));
    // Half the resolution blurs the box edges; half the samples changes the path sampling. Both
    // keep the picture: the mean difference stays within a few levels of 255.
    EXPECT_LT(sum / full.size(), 6.0);
    EXPECT_GT(sum, 0.0); // it really rendered differently
    renderer.render(n.scene, target.target());
    EXPECT_EQ(target.readPixels(), full); // and the idle frame is the full one again
}
