// Default importances by anatomical role, the effective importances and composition the
// renderers use. The roles themselves: AnatomyTest.cpp; the framing of one structure:
// SegmentFramingTest.cpp.
#include <cmath>

#include "TestUtil.hpp"
#include "core/io/TotalSegmentator.hpp"
#include "core/model/Scene.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ShaderVariant.hpp"

using namespace ves;
using namespace ves::test;

namespace {

double importanceOf(const Scene& scene, const Anatomy& anatomy, const std::string& name)
{
    return scene.segments.at(segmentsMatching(anatomy, scene, name).at(0)).importance;
}

} // namespace

TEST(LensDefaults, PhantomContextIsLowOrgansAndVesselsAreHigh)
{
    const PhantomData phantom = generatePhantom(8.0);
    const Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    EXPECT_EQ(scene.segments[0].importance, kContextImportance); // unlabelled tissue
    for (const char* context : {"Skin", "Subcutaneous fat", "Back muscles", "Sternum", "Left ribs", "Diaphragm"})
        EXPECT_EQ(importanceOf(scene, phantom.anatomy, context), kContextImportance) << context;
    for (const char* focus : {"Heart", "Aorta", "Liver", "Right kidney", "Spleen", "Left lung", "Spinal cord"})
        EXPECT_EQ(importanceOf(scene, phantom.anatomy, focus), kFocusImportance) << focus;
    EXPECT_GT(kFocusImportance, kContextImportance);
}

TEST(LensDefaults, TotalSegmentatorSystemsGiveTheRoles)
{
    const Anatomy a = buildTotalSegmentatorAnatomy({{1, "liver"},
                                                    {2, "vertebrae_L3"},
                                                    {3, "aorta"},
                                                    {4, "gluteus_maximus_left"},
                                                    {5, "rib_left_3"},
                                                    {6, "mystery"}});
    const auto roles = resolveRoles(a);
    EXPECT_EQ(roles.at(1), AnatomyRole::Focus);
    EXPECT_EQ(roles.at(2), AnatomyRole::Context);
    EXPECT_EQ(roles.at(3), AnatomyRole::Focus);
    EXPECT_EQ(roles.at(4), AnatomyRole::Context);
    EXPECT_EQ(roles.at(5), AnatomyRole::Context);
    EXPECT_EQ(roles.at(6), AnatomyRole::Focus); // unknown class: segmented for a reason
}

TEST(LensDefaults, TheSelectedStructureIsTheMostImportantAndHiddenOnesCountZero)
{
    const PhantomData phantom = generatePhantom(8.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    const std::size_t liver = segmentsMatching(phantom.anatomy, scene, "Liver").at(0);
    const std::size_t heart = segmentsMatching(phantom.anatomy, scene, "Heart").at(0);
    scene.segments[heart].importance = 9.0;
    std::vector<double> e = scene.effectiveImportances();
    EXPECT_EQ(e[liver], kFocusImportance);
    scene.selectedSegment = static_cast<int>(liver);
    e = scene.effectiveImportances();
    EXPECT_EQ(e[liver], 9.0 + kSelectedImportanceMargin);
    for (std::size_t s = 0; s < e.size(); ++s) {
        if (s != liver) {
            EXPECT_LT(e[s], e[liver]) << s;
        }
    }
    EXPECT_EQ(scene.segments[liver].importance, kFocusImportance); // the state shown to the user is kept
    scene.segments[heart].visibility = SegmentVisibility::Hidden;
    e = scene.effectiveImportances();
    EXPECT_EQ(e[heart], 0.0);
    EXPECT_EQ(e[liver], kFocusImportance + kSelectedImportanceMargin);
    scene.segments[liver].visibility = SegmentVisibility::Hidden;
    EXPECT_EQ(scene.effectiveImportances()[liver], 0.0);
}

TEST(LensDefaults, TheLensAlwaysGetsImportanceAwareCompositionAndTheSettingIsKept)
{
    const PhantomData phantom = generatePhantom(8.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    ASSERT_EQ(scene.settings.composition, CompositionMode::FrontToBack);
    EXPECT_FALSE(ShaderVariant::forScene(scene, true, false).has(kImportance));
    scene.lens.enabled = true;
    const ShaderVariant v = ShaderVariant::forScene(scene, true, false);
    EXPECT_TRUE(v.has(kImportance));
    EXPECT_TRUE(v.has(kLens));
    EXPECT_TRUE(v.has(kMeasureSegment));
    EXPECT_EQ(scene.settings.composition, CompositionMode::FrontToBack);
    // Global weight 0 still means plain front-to-back, lens or not.
    scene.settings.weights.global = 0.0;
    EXPECT_FALSE(ShaderVariant::forScene(scene, true, false).has(kImportance));
}
