// Shader variants (R7) on the GPU: every valid variant compiles and renders, an invalid one is
// refused. Which variants are valid and which a scene calls for: tests/unit/raycast/ShaderVariantTest.cpp.
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "../unit/raycast/NestedBoxes.hpp"
#include "GpuTestSupport.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

TEST(Variants, TheRendererRefusesAnInvalidCombination)
{
    // (Which combinations are invalid, and why: ShaderVariant.InvalidCombinationsAreRejectedWithAReason.)
    context();
    VolumeRenderer renderer;
    EXPECT_THROW(renderer.program(ShaderVariant{kShadingBlinnPhong | kShadingTone}), std::runtime_error);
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
