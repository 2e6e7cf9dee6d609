// Empty-space skipping changes no pixel: on the nested boxes (also with importance-aware
// composition and a hidden outer segment, whose blocks are then skipped) and on the phantom at
// coarse and jittered steps.
#include <vector>

#include <gtest/gtest.h>

#include "../unit/raycast/NestedBoxes.hpp"
#include "GpuTestSupport.hpp"
#include "OracleSupport.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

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

TEST(EmptySpaceSkipping, ChangesNoPixelOfThePhantomAtCoarseAndJitteredSteps)
{
    // Samples after an empty block interpolate into the next one: at coarse, jittered steps the
    // first of them is often visible, so a skip that lands one step too far shows.
    context();
    PhantomData phantom = generatePhantom(4.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    VolumeRenderer renderer;
    renderer.setData(phantom.ct, &phantom.labels);
    for (const StandardView view : {StandardView::Anterior, StandardView::Left})
        for (const double spv : {0.5, 1.3}) {
            scene.camera = viewCamera(phantom.ct.grid, view);
            scene.settings.samplesPerVoxel = spv;
            scene.settings.emptySpaceSkipping = true;
            const auto skipped = renderImage(renderer, scene, 64, 64);
            ASSERT_TRUE(renderer.lastVariant().has(kEmptySpaceSkipping));
            scene.settings.emptySpaceSkipping = false;
            EXPECT_EQ(renderImage(renderer, scene, 64, 64), skipped) << spv << " samples per voxel";
        }
}
