// Importance-aware composition on the GPU against front-to-back: global weight 0 is the plain
// image, and the importance early exit stays within the ERT tolerance.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "../unit/raycast/NestedBoxes.hpp"
#include "GpuTestSupport.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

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
