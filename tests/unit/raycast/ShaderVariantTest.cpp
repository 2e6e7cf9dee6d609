// Shader variants (R7): which combinations of effects are valid, and the variant a scene calls
// for: only the code for what it shows. Compiling and rendering them: tests/gpu/VariantsGpuTest.cpp.
#include <gtest/gtest.h>

#include "NestedBoxes.hpp"
#include "core/raycast/ShaderVariant.hpp"

using namespace ves;
using namespace ves::test;

TEST(ShaderVariant, InvalidCombinationsAreRejectedWithAReason)
{
    EXPECT_FALSE(ShaderVariant{kShadingBlinnPhong | kShadingTone}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kMeasureSegment | kSegmented}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kImportance | kSegmented}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kImportance | kMeasureSegment}.invalidReason().empty());
    EXPECT_FALSE(ShaderVariant{kIdOutput}.invalidReason().empty());
    EXPECT_TRUE(ShaderVariant{kImportance | kMeasureSegment | kSegmented | kLens}.invalidReason().empty());
}

TEST(ShaderVariant, SceneCallsOnlyForWhatItShows)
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
