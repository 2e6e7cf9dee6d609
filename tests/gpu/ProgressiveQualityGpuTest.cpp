// The reduced quality of interaction frames (half resolution, half the samples) keeps the picture,
// and the next full frame is the full one again.
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "../unit/raycast/NestedBoxes.hpp"
#include "GpuTestSupport.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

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
