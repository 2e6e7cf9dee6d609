#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/io/SessionFile.hpp"
#include "core/slice/SliceViewState.hpp"

using namespace ves;

namespace {

// Voxels 0..9 x 0..7 x 0..5 at 1 x 2 x 3 mm, voxel (0, 0, 0) at (10, 20, 30) mm: voxel centres at
// x = 10..19, y = 20..34 (step 2), z = 30..45 (step 3).
VolumeGrid grid()
{
    VolumeGrid g;
    g.dims = {10, 8, 6};
    g.voxelToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 20, 30)) * glm::scale(glm::dmat4(1.0), {1, 2, 3});
    return g;
}

} // namespace

TEST(SliceViewState, CrosshairSnapsToVoxelCentresInsideTheVolume)
{
    SliceViewState state;
    // No crosshair: the centre slices (x 14.5 snaps to a voxel centre: 14 or 15; y 27; z 37.5 to 36 or 39).
    const glm::dvec3 centre = crosshairPointMm(state, grid());
    EXPECT_TRUE(centre.x == 14.0 || centre.x == 15.0) << centre.x;
    EXPECT_DOUBLE_EQ(centre.y, 26.0 + (centre.y > 27.0 ? 2.0 : 0.0));
    EXPECT_TRUE(centre.z == 36.0 || centre.z == 39.0) << centre.z;
    // A point between voxel centres goes to the nearest; one outside to the last slice.
    state.crosshairMm = glm::dvec3(12.4, 27.2, 100.0);
    const glm::dvec3 p = crosshairPointMm(state, grid());
    EXPECT_DOUBLE_EQ(p.x, 12.0);
    EXPECT_DOUBLE_EQ(p.y, 28.0);
    EXPECT_DOUBLE_EQ(p.z, 45.0);
    EXPECT_DOUBLE_EQ(sliceThroughCrosshair(state, grid(), SliceOrientation::Coronal).positionMm(), 28.0);
    EXPECT_DOUBLE_EQ(sliceThroughCrosshair(state, grid(), SliceOrientation::Sagittal).positionMm(), 12.0);
}

TEST(SliceViewState, SteppingMovesOneSliceAndLeavesTheOthers)
{
    SliceViewState state;
    state.crosshairMm = glm::dvec3(12.0, 28.0, 36.0);
    stepSlice(state, grid(), SliceOrientation::Axial, 1); // one voxel is 3 mm along z
    EXPECT_EQ(crosshairPointMm(state, grid()), glm::dvec3(12.0, 28.0, 39.0));
    stepSlice(state, grid(), SliceOrientation::Coronal, -2); // 2 mm a voxel along y
    EXPECT_EQ(crosshairPointMm(state, grid()), glm::dvec3(12.0, 24.0, 39.0));
    stepSlice(state, grid(), SliceOrientation::Sagittal, 10); // clamped at the last voxel, x = 19
    EXPECT_EQ(crosshairPointMm(state, grid()), glm::dvec3(19.0, 24.0, 39.0));
    stepSlice(state, grid(), SliceOrientation::Axial, -10); // clamped at the first, z = 30
    EXPECT_EQ(crosshairPointMm(state, grid()), glm::dvec3(19.0, 24.0, 30.0));
}

TEST(SliceViewState, CentreVoxelOfACurvedStructureLiesInsideIt)
{
    // An L of segment 1 on the grid: voxels (0..9, 0, 0) and (0, 0..7, 0). Its centroid lies off
    // the L; the voxel nearest to it is on the L.
    LabelMap labels;
    labels.grid = grid();
    labels.labelValues = {0, 7, 9};
    labels.segmentIndex.assign(labels.grid.voxelCount(), 0);
    const auto index = [](int i, int j, int k) { return static_cast<std::size_t>(i + 10 * (j + 8 * k)); };
    for (int i = 0; i < 10; ++i)
        labels.segmentIndex[index(i, 0, 0)] = 1;
    for (int j = 0; j < 8; ++j)
        labels.segmentIndex[index(0, j, 0)] = 1;
    labels.segmentIndex[index(9, 7, 5)] = 2;
    // The 17 voxels' centroid: i = 45 / 17, j = 28 / 17, in world (12.647, 23.294, 30): off the L.
    // By hand, the nearest L voxels: (10, 24, 30) at 2.647^2 + 0.706^2 = 7.51 mm^2, ahead of
    // (10, 22, 30) at 8.68 and (13, 20, 30) at 10.97.
    const std::optional<glm::dvec3> p = segmentsCentreVoxelMm(labels, {1});
    ASSERT_TRUE(p);
    EXPECT_EQ(*p, glm::dvec3(10.0, 24.0, 30.0));
    EXPECT_EQ(segmentsCentreVoxelMm(labels, {2}), glm::dvec3(19.0, 34.0, 45.0));
    EXPECT_FALSE(segmentsCentreVoxelMm(labels, {0}));
    EXPECT_FALSE(segmentsCentreVoxelMm(labels, {5}));
}

TEST(SliceViewState, RightDragWidensAndRaisesTheWindowWithinLimits)
{
    // 400 wide: 400 / 256 HU a pixel.
    const CtWindow w = draggedWindow(kSoftTissueWindow, 256.0, -128.0);
    EXPECT_DOUBLE_EQ(w.widthHu, 800.0);
    EXPECT_DOUBLE_EQ(w.levelHu, 40.0 - 200.0);
    // Narrow windows still move at least 1 HU a pixel, and the width never drops below 1 HU.
    const CtWindow narrow = draggedWindow({10.0, 0.0}, -100.0, 5.0);
    EXPECT_DOUBLE_EQ(narrow.widthHu, kMinWindowWidthHu);
    EXPECT_DOUBLE_EQ(narrow.levelHu, 5.0);
    const CtWindow huge = draggedWindow(kBoneWindow, 1e9, 1e9);
    EXPECT_DOUBLE_EQ(huge.widthHu, kMaxWindowWidthHu);
    EXPECT_DOUBLE_EQ(huge.levelHu, kMaxWindowLevelHu);
}

TEST(SliceViewState, NamesRoundTripAndColoursDiffer)
{
    for (const ViewLayout l : {ViewLayout::Only3d, ViewLayout::FourUp, ViewLayout::OneSlice})
        EXPECT_EQ(viewLayoutFromString(toString(l)), l);
    EXPECT_FALSE(viewLayoutFromString("2x2"));
    EXPECT_NE(sliceColor(SliceOrientation::Axial), sliceColor(SliceOrientation::Coronal));
    EXPECT_NE(sliceColor(SliceOrientation::Coronal), sliceColor(SliceOrientation::Sagittal));
}

TEST(SliceViewState, SessionsRoundTripTheSliceState)
{
    SliceViewState saved;
    saved.layout = ViewLayout::OneSlice;
    saved.largeSlice = SliceOrientation::Sagittal;
    saved.crosshairMm = glm::dvec3(-12.5, 30.25, 101.0);
    saved.window = {1234.0, -321.0};
    saved.labels = SliceLabelMode::Outline;
    saved.planesIn3d = false;
    saved.leaderLabels = {true, false, true};
    const Scene scene;
    const std::string json = writeSessionJson(scene, nullptr, &saved);
    Scene other;
    SliceViewState restored;
    Diagnostics d;
    applySessionJson(other, json, "session.json", d, nullptr, &restored);
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_EQ(restored.layout, ViewLayout::OneSlice);
    EXPECT_EQ(restored.largeSlice, SliceOrientation::Sagittal);
    ASSERT_TRUE(restored.crosshairMm);
    EXPECT_EQ(*restored.crosshairMm, glm::dvec3(-12.5, 30.25, 101.0));
    EXPECT_DOUBLE_EQ(restored.window.widthHu, 1234.0);
    EXPECT_DOUBLE_EQ(restored.window.levelHu, -321.0);
    EXPECT_EQ(restored.labels, SliceLabelMode::Outline);
    EXPECT_FALSE(restored.planesIn3d);
    EXPECT_EQ(restored.leaderLabels, (std::array<bool, 3>{true, false, true}));
    // Labels that are not true or false, or not an object, are refused with the key's path.
    for (const char* bad : {R"({"axial": 1})", R"(["axial"])"}) {
        std::string broken = writeSessionJson(scene, nullptr, &saved);
        const std::size_t at = broken.find("\"leader_labels\"");
        ASSERT_NE(at, std::string::npos);
        const std::size_t open = broken.find('{', at), close = broken.find('}', open);
        broken.replace(open, close + 1 - open, bad);
        SliceViewState untouched;
        try {
            applySessionJson(other, broken, "session.json", d, nullptr, &untouched);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const LoadError& e) {
            EXPECT_NE(std::string(e.what()).find("slices.leader_labels"), std::string::npos) << e.what();
        }
    }
    // Without a crosshair the session says null, and that restores "none".
    saved.crosshairMm.reset();
    restored.crosshairMm = glm::dvec3(1.0);
    applySessionJson(other, writeSessionJson(scene, nullptr, &saved), "session.json", d, nullptr, &restored);
    EXPECT_FALSE(restored.crosshairMm);
    // A session without "slices" (an older one) leaves the state alone, and one read without a
    // state to fill neither warns nor fails.
    restored.layout = ViewLayout::FourUp;
    applySessionJson(other, writeSessionJson(scene), "old.json", d, nullptr, &restored);
    EXPECT_EQ(restored.layout, ViewLayout::FourUp);
    applySessionJson(other, json, "session.json", d);
    EXPECT_TRUE(d.warnings.empty());
}

TEST(SliceViewState, BadSliceValuesInASessionAreNamedAndChangeNothing)
{
    const Scene scene;
    SliceViewState state;
    state.layout = ViewLayout::FourUp;
    const struct {
        const char* slices;
        const char* message;
    } cases[] = {
        {R"({"layout": "2x2"})", "\"slices.layout\" is \"2x2\"; expected 3d, four-up or one-slice"},
        {R"({"large_slice": "oblique"})", "\"slices.large_slice\" is \"oblique\""},
        {R"({"window_width_hu": 0})", "\"slices.window_width_hu\""},
        {R"({"window_level_hu": "high"})", "\"slices.window_level_hu\" must be a number"},
        {R"({"labels": "glow"})", "\"slices.labels\" is \"glow\"; expected fill, outline or none"},
        {R"({"crosshair_mm": [1, 2]})", "\"slices.crosshair_mm\" must be an array of three numbers"},
        {R"({"planes_in_3d": 1})", "\"slices.planes_in_3d\" must be true or false"},
        {R"([1])", "\"slices\" must be an object"},
    };
    for (const auto& c : cases) {
        const std::string json = std::string(R"({"version": 1, "slices": )") + c.slices + "}";
        Scene s = scene;
        SliceViewState out = state;
        Diagnostics d;
        try {
            applySessionJson(s, json, "bad.json", d, nullptr, &out);
            ADD_FAILURE() << "accepted " << c.slices;
        } catch (const LoadError& e) {
            EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
        }
        EXPECT_EQ(out.layout, ViewLayout::FourUp);
    }
}
