// Pins in the label layout (core/labels/PinLabels.hpp) on a hand-made view of a cube seen from
// the front: a pin on the front face gets its disc and a request; one behind what is shown, one
// on a hidden structure and one outside the view get none; the layout labels the pin although its
// disc is far below the structures' minimum area; bad inputs are refused.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/labels/LabelLayoutCheck.hpp"
#include "core/labels/PinLabels.hpp"

using namespace ves;

namespace {

constexpr int kW = 240, kH = 160;

struct View {
    Scene scene;
    VolumeGrid grid;
    IdImage image;
    std::vector<float> depth;

    View()
    {
        grid.dims = {10, 10, 10}; // the box [-5, 5]^3 mm
        grid.voxelToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(-4.5));
        scene.segments.resize(3);
        scene.segments[1].labelValue = 7;
        scene.segments[2].labelValue = 8;
        scene.camera = standardViewCamera(StandardView::Anterior, {0, 0, 0}, 8.0);
        // Segment 1 everywhere in the middle of the view, at depth 0 (the front face).
        image.width = kW;
        image.height = kH;
        image.segmentIds.assign(kW * kH, 0);
        image.foreground.assign(kW * kH, 0);
        depth.assign(kW * kH, -1.0f);
        for (int y = 55; y < 105; ++y)
            for (int x = 95; x < 145; ++x) {
                image.segmentIds[static_cast<std::size_t>(y * kW + x)] = 1;
                image.foreground[static_cast<std::size_t>(y * kW + x)] = 1;
                depth[static_cast<std::size_t>(y * kW + x)] = 0.0f;
            }
    }
};

} // namespace

TEST(PinLabels, OnlyPinsSeenGetADiscAndARequest)
{
    View v;
    v.scene.pins = {{{0, 5, 0}, "On the face", 7},  // the front face, in the middle: seen
                    {{0, -3, 0}, "Behind", 7},      // 8 mm behind the face shown there: hidden
                    {{1, 5, 1}, "Hidden organ", 8}, // its structure hidden
                    {{0, 5, 0}, "", 0}};            // no structure, on the face: seen
    v.scene.segments[2].visibility = SegmentVisibility::Hidden;
    const std::vector<LabelRequest> requests = addPinLabels(v.image, v.depth, v.scene, v.grid, 2.0, 5.0);
    ASSERT_EQ(requests.size(), 2u);
    EXPECT_EQ(requests[0].segment, pinLabelId(0));
    EXPECT_EQ(requests[0].caption, "1: On the face");
    EXPECT_TRUE(requests[0].alwaysShown);
    EXPECT_EQ(requests[1].segment, pinLabelId(3));
    EXPECT_EQ(requests[1].caption, "4");
    EXPECT_GT(requests[0].priority, requests[1].priority); // pin order
    EXPECT_GT(requests[1].priority, 1e6);                  // above the selected structure
    // The last pin drawn on the view's centre owns its disc of radius 2: 13 pixels around it.
    int disc = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            if (v.image.segmentIds[static_cast<std::size_t>(y * kW + x)] == pinLabelId(3)) {
                ++disc;
                EXPECT_LE(std::abs(x - kW / 2) + std::abs(y - kH / 2), 3) << x << ", " << y;
                EXPECT_TRUE(v.image.foreground[static_cast<std::size_t>(y * kW + x)]);
            }
    EXPECT_EQ(disc, 13);
    EXPECT_TRUE(isPinLabelId(pinLabelId(98)));
    EXPECT_FALSE(isPinLabelId(65536));
}

TEST(PinLabels, ThePinIsLabelledWhateverItsArea)
{
    View v;
    v.scene.pins = {{{2, 5, 1}, "Here", 7}};
    std::vector<LabelRequest> requests = addPinLabels(v.image, v.depth, v.scene, v.grid, 2.0, 5.0);
    ASSERT_EQ(requests.size(), 1u);
    LabelRequest organ;
    organ.segment = 1;
    organ.caption = "Cube";
    requests.push_back(organ);
    for (LabelRequest& r : requests)
        r.textSizePx = {24.0f, 8.0f};
    LabelLayoutSettings settings;
    settings.minVisibleAreaPx = 64; // the pin's disc has 13 pixels
    const LabelLayout layout = layoutLabels(v.image, requests, settings);
    ASSERT_EQ(layout.labels.size(), 2u);
    EXPECT_EQ(layout.labels[0].segment, pinLabelId(0));
    EXPECT_TRUE(checkLabelLayout(v.image, layout, settings).empty());
    // The anchor lies on the pin's pixel: +x (the patient's right) left of the centre, +z above.
    EXPECT_LT(layout.labels[0].anchorPx.x, kW / 2.0);
    EXPECT_LT(layout.labels[0].anchorPx.y, kH / 2.0);
    // Without alwaysShown the same disc is too small for a label.
    requests[0].alwaysShown = false;
    EXPECT_EQ(layoutLabels(v.image, requests, settings).labels.size(), 1u);
}

TEST(PinLabels, BadInputsAreRefused)
{
    View v;
    std::vector<float> shortDepth(10, 0.0f);
    EXPECT_THROW(addPinLabels(v.image, shortDepth, v.scene, v.grid, 2.0, 5.0), std::invalid_argument);
    IdImage empty;
    EXPECT_TRUE(addPinLabels(empty, {}, v.scene, v.grid, 2.0, 5.0).empty());
}
