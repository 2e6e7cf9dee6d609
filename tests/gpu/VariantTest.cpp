// Shader variants (R7) and the ID map (R8).
#include <cmath>
#include <iostream>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "core/io/Dataset.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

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
    n.scene.camera = viewCamera(n.ct.grid, StandardView::Anterior);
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
    EXPECT_EQ(ShaderVariant::forScene(s, true, false).flags, kSegmented | kSmoothBoundaries); // the default
    EXPECT_EQ(ShaderVariant::forScene(s, false, false).flags, 0u); // no labels: no smooth boundaries
    s.settings.smoothBoundaries = false;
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
    // And a frame through the full pipeline with everything on (smooth boundaries are the default).
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {1, 1, 1, 1, 1, 1};
    n.scene.settings.silhouetteDarkening = 1.0;
    n.scene.lens.enabled = true;
    OffscreenTarget target(16, 16);
    segmented.render(n.scene, target.target(), {true});
    EXPECT_EQ(segmented.lastVariant().flags, kSegmented | kShadingBlinnPhong | kImportance | kMeasureIntensity |
                                                 kMeasureGradient | kMeasureSilhouette | kMeasureSegment |
                                                 kMeasureBackground | kLens | kIdOutput | kSilhouetteDarkening |
                                                 kEmptySpaceSkipping | kSmoothBoundaries);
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
    EXPECT_FALSE(renderer.lastVariant().has(kImportance));
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {0, 1, 1, 1, 1, 1};
    renderer.render(n.scene, target.target());
    EXPECT_EQ(target.readPixels(), plain); // global weight 0 selects the plain program
    // The importance program itself with every importance 0: a lens that covers no pixel centre
    // (radius 0 at a corner, W_focus = 0 everywhere) compiles in the importance code and the lens,
    // and must still give the plain image bit for bit.
    n.scene.settings.weights = {1, 1, 1, 1, 1, 0};
    n.scene.lens = {true, {0.0, 0.0}, 0.0, 0.0};
    renderer.render(n.scene, target.target());
    ASSERT_TRUE(renderer.lastVariant().has(kImportance));
    ASSERT_TRUE(renderer.lastVariant().has(kLens));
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

TEST(Composition, ImportanceAwareEarlyExitOnThePhantomStaysWithinTheErtTolerance)
{
    // Per-block importance bounds let rays skip whole blocks once their importance is reached;
    // on the phantom, with every measure and a lens, that must stay within the ERT tolerance.
    context();
    PhantomData phantom = generatePhantom(4.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    scene.camera = viewCamera(phantom.ct.grid, StandardView::Anterior);
    scene.settings.jitter = false;
    scene.settings.composition = CompositionMode::ImportanceAware;
    scene.lens.enabled = true;
    VolumeRenderer renderer;
    renderer.setData(phantom.ct, &phantom.labels);
    OffscreenTarget target(96, 96);
    for (const ImportanceWeights weights :
         {ImportanceWeights{1, 0, 0, 0, 1, 0}, ImportanceWeights{1, 0.5, 0.5, 0.5, 1, 0.5}}) {
        scene.settings.weights = weights;
        scene.settings.ertThreshold = 1.0;
        renderer.render(scene, target.target());
        const auto exact = target.readPixels();
        const double threshold = 0.98;
        scene.settings.ertThreshold = threshold;
        renderer.render(scene, target.target());
        const auto early = target.readPixels();
        int maxDiff = 0;
        for (std::size_t i = 0; i < exact.size(); ++i)
            maxDiff = std::max(maxDiff, std::abs(int(exact[i]) - int(early[i])));
        // (1 - threshold) for what is left out, the same again for the slack in J, 8-bit rounding.
        EXPECT_LE(maxDiff, static_cast<int>(std::ceil(2.0 * (1.0 - threshold) * 255.0)) + 1)
            << "gradient weight " << weights.gradient;
    }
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

TEST(SmoothBoundaries, ShadeALabelledSphereLikeTheRealSphere)
{
    context();
    // A sphere of label 1 in a uniform CT: only the label map has edges. Without smooth
    // boundaries the voxel staircase decides the outline and there is no surface normal at all;
    // with them the image must come close to an analytically shaded sphere.
    const double voxelMm = 3.0, radiusVoxels = 9.0;
    Volume ct;
    ct.grid.dims = {24, 24, 24};
    ct.grid.voxelToWorld = glm::dmat4(voxelMm);
    ct.grid.voxelToWorld[3][3] = 1.0;
    ct.values.assign(ct.grid.voxelCount(), 40.0f);
    std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
    for (int k = 0; k < 24; ++k)
        for (int j = 0; j < 24; ++j)
            for (int i = 0; i < 24; ++i)
                raw[ct.index(i, j, k)] = glm::length(glm::dvec3(i, j, k) - 11.5) < radiusVoxels ? 1 : 0;
    const LabelMap labels = makeLabelMap(ct.grid, ScalarType::UInt8, raw, "sphere");
    Anatomy anatomy;
    Scene scene = Scene::forData(&labels, anatomy);
    scene.segments[0].visibility = SegmentVisibility::Hidden;
    scene.segments[1].opacityPerMm = 1.0;
    scene.segments[1].color = {0.8f, 0.8f, 0.8f};
    scene.settings.jitter = false;
    scene.settings.samplesPerVoxel = 4.0;
    scene.settings.specular = 0.0;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    scene.camera = viewCamera(ct.grid, StandardView::Anterior);
    scene.camera.orbit({1, 1, 0}, 20.0); // oblique, so that voxel faces do not line up with the view
    VolumeRenderer renderer;
    renderer.setData(ct, &labels);
    const int size = 96;
    OffscreenTarget target(size, size);
    // The ideal: a perfect sphere of the same radius, headlight diffuse shading.
    const glm::dvec3 sphereCentre = ct.grid.worldOf(glm::dvec3(11.5));
    const double sphereRadiusMm = radiusVoxels * voxelMm;
    const glm::dmat4 view = scene.camera.viewMatrix();
    const glm::dmat4 projection = scene.camera.projectionMatrix(1.0, renderer.radiusMm());
    const auto ideal = [&](int x, int y, double& value) {
        const glm::dvec4 viewport(0, 0, size, size);
        const glm::dvec3 nearPoint = glm::unProject(glm::dvec3(x + 0.5, y + 0.5, 0.0), view, projection, viewport);
        const glm::dvec3 farPoint = glm::unProject(glm::dvec3(x + 0.5, y + 0.5, 1.0), view, projection, viewport);
        const glm::dvec3 d = glm::normalize(farPoint - nearPoint);
        const glm::dvec3 oc = nearPoint - sphereCentre;
        const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - sphereRadiusMm * sphereRadiusMm;
        if (b * b - c < 0.0)
            return false;
        const glm::dvec3 hit = nearPoint + d * (-b - std::sqrt(b * b - c));
        const double nDotV = std::max(0.0, glm::dot(glm::normalize(hit - sphereCentre), -d));
        value = 0.8 * (scene.settings.ambient + scene.settings.diffuse * nDotV);
        return true;
    };
    const auto error = [&](bool smooth) {
        scene.settings.smoothBoundaries = smooth;
        renderer.render(scene, target.target());
        EXPECT_EQ(renderer.lastVariant().has(kSmoothBoundaries), smooth);
        const auto px = target.readPixels(); // top row first
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                double value = 0.0;
                const bool inside = ideal(x, y, value);
                const double got = px[(static_cast<std::size_t>(size - 1 - y) * size + x) * 4] / 255.0;
                sum += std::abs(got - (inside ? value : 0.0));
                ++n;
            }
        return sum / n;
    };
    const double staircase = error(false);
    const double smooth = error(true);
    std::cout << "[smooth boundaries] mean error: staircase " << staircase << ", smooth " << smooth << "\n";
    EXPECT_LT(smooth, 0.7 * staircase) << "mean error against the ideal sphere: staircase " << staircase << ", smooth "
                                       << smooth;
}

TEST(RayMarchPaths, ComputeAndFragmentPathsGiveTheSameImageAndIdMap)
{
    context();
    Nested n = nestedBoxes();
    n.scene.settings.jitter = true; // the jitter pattern must match too
    VolumeRenderer renderer;
    renderer.setData(n.ct, &n.labels);
    EXPECT_NE(renderer.autoPath(), RayMarchPath::Auto);
    OffscreenTarget target(45, 37); // not a multiple of the 8 x 8 work groups
    const auto compare = [&](const char* what) {
        RenderOptions options;
        options.idMap = true;
        options.path = RayMarchPath::Fragment;
        renderer.render(n.scene, target.target(), options);
        EXPECT_EQ(renderer.lastPath(), RayMarchPath::Fragment);
        const auto fragment = target.readPixels();
        const IdMap fragmentIds = renderer.readIdMap();
        options.path = RayMarchPath::Compute;
        renderer.render(n.scene, target.target(), options);
        EXPECT_EQ(renderer.lastPath(), RayMarchPath::Compute);
        EXPECT_EQ(target.readPixels(), fragment) << what;
        const IdMap computeIds = renderer.readIdMap();
        EXPECT_EQ(computeIds.segment, fragmentIds.segment) << what;
        EXPECT_EQ(computeIds.depthMm, fragmentIds.depthMm) << what;
        options.idMap = false; // compute path without an ID map still fills the target
        renderer.render(n.scene, target.target(), options);
        EXPECT_EQ(target.readPixels(), fragment) << what;
    };
    compare("plain");
    n.scene.settings.shading = ShadingMode::Tone;
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {1, 0.5, 0.5, 0.5, 1, 0.3};
    n.scene.lens.enabled = true;
    compare("importance-aware with lens, tone");
    n.scene.settings.smoothBoundaries = true;
    n.scene.camera.distanceMm = 8.0; // camera inside the volume
    compare("smooth boundaries, camera inside");
}
