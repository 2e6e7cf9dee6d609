// The compute and the fragment ray-march paths give the same image and ID map.
#include <gtest/gtest.h>

#include "../unit/raycast/NestedBoxes.hpp"
#include "GpuTestSupport.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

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
