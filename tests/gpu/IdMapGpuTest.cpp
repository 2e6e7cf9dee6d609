// The ID map (R8): the segment and depth of the sample that dominates each pixel.
#include <gtest/gtest.h>

#include "../unit/raycast/NestedBoxes.hpp"
#include "GpuTestSupport.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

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
