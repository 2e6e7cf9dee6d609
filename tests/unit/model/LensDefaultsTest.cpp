// Issue 12: default importances by anatomical role, the effective importances and composition the
// renderers use, and the framing of one structure (bounding box from the label map, camera fit).
#include <cmath>

#include "TestUtil.hpp"
#include "core/io/TotalSegmentator.hpp"
#include "core/model/Scene.hpp"
#include "core/model/SegmentFraming.hpp"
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

TEST(AnatomyRoles, ParsedFromGroupsAndLabelsAndWrittenBack)
{
    const Anatomy a = parseAnatomyXml(R"(<group><name>Body</name>
      <group><name>Wall</name><role>context</role>
        <label><id>1</id><caption>Plate</caption></label>
        <label><id>2</id><caption>Special</caption><role>focus</role></label>
        <group><name>Inner</name><label><id>3</id><caption>Deep</caption></label></group>
      </group>
      <group><name>Organs</name><label><id>4</id><caption>Kidney</caption></label>
        <label><id>5</id><caption>Femur</caption></label></group>
      <group><name>Soft</name><label><id>6</id><caption>Subcutaneous fat</caption></label></group>
    </group>)",
                                      "roles.xml");
    const auto roles = resolveRoles(a);
    EXPECT_EQ(roles.at(1), AnatomyRole::Context); // from its group
    EXPECT_EQ(roles.at(2), AnatomyRole::Focus);   // its own role wins
    EXPECT_EQ(roles.at(3), AnatomyRole::Context); // inherited through a nested group
    EXPECT_EQ(roles.at(4), AnatomyRole::Focus);   // no role anywhere: an organ by name
    EXPECT_EQ(roles.at(5), AnatomyRole::Context); // no role anywhere: a bone by name
    EXPECT_EQ(roles.at(6), AnatomyRole::Context); // fat by name
    const Anatomy b = parseAnatomyXml(writeAnatomyXml(a), "written.xml");
    EXPECT_EQ(b.findLabel(2)->role, AnatomyRole::Focus);
    EXPECT_EQ(b.root.groups.at(0).role, AnatomyRole::Context);
    EXPECT_EQ(resolveRoles(b), roles);
    expectThrowsWith(
        [] {
            parseAnatomyXml(
                "<group><name>B</name><label><id>1</id><caption>X</caption><role>main</role></label></group>",
                "bad.xml");
        },
        {"bad.xml:1", "role 'main' is not context or focus"});
}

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

TEST(SegmentFraming, BoundsOfEachSegmentInWorldMillimetres)
{
    VolumeGrid g;
    g.dims = {4, 3, 2};
    // Spacing 2 x 3 x 5 mm, origin (10, 20, 30), and the x axis flipped (as in LPS-derived grids).
    g.voxelToWorld = glm::dmat4(1.0);
    g.voxelToWorld[0][0] = -2.0;
    g.voxelToWorld[1][1] = 3.0;
    g.voxelToWorld[2][2] = 5.0;
    g.voxelToWorld[3] = glm::dvec4(10.0, 20.0, 30.0, 1.0);
    std::vector<std::int64_t> raw(24, 0);
    const auto at = [&](int x, int y, int z) -> std::int64_t& {
        return raw[static_cast<std::size_t>(x + 4 * (y + 3 * z))];
    };
    at(1, 0, 0) = 7;
    at(2, 2, 1) = 7;
    at(3, 1, 1) = 9;
    const LabelMap map = makeLabelMap(g, ScalarType::UInt8, raw, "m");
    const std::vector<WorldBox> boxes = segmentWorldBounds(map);
    ASSERT_EQ(boxes.size(), 3u);
    const WorldBox& seven = boxes[static_cast<std::size_t>(1)]; // labelValues sorted: 0, 7, 9
    ASSERT_FALSE(seven.empty());
    // Voxels x 1..2 -> cells 0.5..2.5 -> world x 10 - 2 * 2.5 .. 10 - 2 * 0.5 = 5..9.
    EXPECT_DOUBLE_EQ(seven.min.x, 5.0);
    EXPECT_DOUBLE_EQ(seven.max.x, 9.0);
    EXPECT_DOUBLE_EQ(seven.min.y, 20.0 - 1.5);
    EXPECT_DOUBLE_EQ(seven.max.y, 20.0 + 7.5);
    EXPECT_DOUBLE_EQ(seven.min.z, 30.0 - 2.5);
    EXPECT_DOUBLE_EQ(seven.max.z, 30.0 + 7.5);
    const WorldBox& nine = boxes[2];
    EXPECT_DOUBLE_EQ(nine.min.x, 10.0 - 7.0);
    EXPECT_DOUBLE_EQ(nine.max.x, 10.0 - 5.0);
    EXPECT_DOUBLE_EQ(nine.size().z, 5.0);
    EXPECT_FALSE(boxes[0].empty()); // the unlabelled voxels
}

TEST(SegmentFraming, FramedBoxFitsTheViewAndKeepsTheDirection)
{
    Camera camera = standardViewCamera(StandardView::Left, {0, 0, 0}, 300.0);
    WorldBox box;
    box.extend({40, -10, 100});
    box.extend({70, 30, 160});
    for (const double aspect : {0.5, 1.0, 1.6}) {
        const Camera framed = frameBox(camera, box, aspect, 0.6);
        EXPECT_EQ(framed.orientation, camera.orientation);
        EXPECT_NEAR(glm::length(framed.targetMm - box.centre()), 0.0, 1e-9);
        // Every corner projects inside the central 60 % of the view, and one touches its edge.
        const glm::dmat4 clip = framed.projectionMatrix(aspect, 400.0) * framed.viewMatrix();
        double extent = 0.0;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                               (c & 4) ? box.max.z : box.min.z);
            const glm::dvec4 q = clip * glm::dvec4(p, 1.0);
            extent = std::max({extent, std::abs(q.x / q.w), std::abs(q.y / q.w)});
        }
        EXPECT_LE(extent, 0.6 + 1e-9) << aspect;
        EXPECT_GE(extent, 0.6 - 1e-6) << aspect;
    }
    EXPECT_EQ(frameBox(camera, WorldBox{}, 1.0).distanceMm, camera.distanceMm); // empty box: unchanged
}

TEST(SegmentFraming, OccludersAndThePixelTarget)
{
    EXPECT_EQ(revealPixelTarget(320, 240), 768);
    EXPECT_EQ(revealPixelTarget(100, 100), 400);
    IdImage alone, full;
    alone.width = full.width = 4;
    alone.height = full.height = 1;
    alone.segmentIds = {5, 5, 5, 0};
    alone.foreground = {1, 1, 1, 0};
    full.segmentIds = {3, 3, 0, 8};
    full.foreground = {1, 1, 1, 1};
    EXPECT_EQ(occludersOf(alone, full, 5), (std::vector<int>{3})); // not 0 (context), not 8 (beside it)
    full.segmentIds = {2, 3, 3, 3};
    EXPECT_EQ(occludersOf(alone, full, 5), (std::vector<int>{3, 2})); // most pixels first
    full.width = 2;
    EXPECT_THROW(occludersOf(alone, full, 5), std::invalid_argument);
}
