// Playing lesson steps (core/lesson/LessonPlayback.hpp) on a hand-made scene: the shorthands' order
// and their effect on each structure written out by hand, every step from the same base, the camera
// of "from" and "frame" against hand-computed values, a recorded step that brings the view back,
// and answers to questions.
#include <cmath>

#include "TestUtil.hpp"
#include "core/lesson/LessonPlayback.hpp"

using namespace ves;

namespace {

constexpr SegmentVisibility V = SegmentVisibility::Visible, G = SegmentVisibility::Ghosted,
                            H = SegmentVisibility::Hidden;

// Segment s + 1 has label value 10 * (s + 1): skin, liver, gallbladder, left kidney, right kidney.
const char* kXml = R"(<group><name>Body</name>
  <group><name>Integumentary system</name><label><id>10</id><caption>Skin</caption></label></group>
  <group><name>Digestive system</name>
    <label><id>20</id><caption>Liver</caption><synonym>Hepar</synonym></label>
    <label><id>30</id><caption>Gallbladder</caption></label>
  </group>
  <group><name>Urinary system</name>
    <label><id>40</id><caption>Left kidney</caption></label>
    <label><id>50</id><caption>Right kidney</caption></label>
  </group>
</group>)";

struct Fixture {
    Anatomy anatomy = parseAnatomyXml(kXml, "lesson.xml");
    Scene base;
    std::vector<WorldBox> bounds;
    LessonData data;

    Fixture()
    {
        base.segmented = true;
        base.segments.resize(6);
        for (std::size_t s = 1; s < 6; ++s)
            base.segments[s].labelValue = static_cast<std::int64_t>(10 * s);
        base.segments[0].visibility = G; // the unlabelled tissue
        base.segments[1].visibility = G; // skin
        base.camera = standardViewCamera(StandardView::Anterior, {0, 0, 0}, 300.0);
        base.settings.shading = ShadingMode::Tone; // the student's own look
        bounds.resize(6);
        bounds[2].extend({-10, -5, -20}); // liver
        bounds[2].extend({10, 5, 20});
        bounds[3].extend({0, 0, 0}); // gallbladder
        bounds[3].extend({30, 5, 0});
        data.anatomy = &anatomy;
        data.segmentBounds = &bounds;
        data.centreMm = {1, 2, 3};
        data.radiusMm = 300.0;
    }

    Scene play(const LessonStep& step, Diagnostics& d, SliceViewState* slices = nullptr) const
    {
        Scene scene = base;
        applyLessonStep(step, data, base, SliceViewState{}, scene, slices, "lesson step", d);
        return scene;
    }
};

std::vector<SegmentVisibility> visibilities(const Scene& scene)
{
    std::vector<SegmentVisibility> out;
    for (const SegmentState& s : scene.segments)
        out.push_back(s.visibility);
    return out;
}

} // namespace

TEST(LessonPlayback, ShorthandsApplyInOrderAndSkipNamesTheDataLacks)
{
    const Fixture f;
    LessonStep step;
    step.others = H;
    step.visible = {"Urinary system", "Hepar"}; // a group, and a structure by synonym
    step.ghosted = {"right kidney"};            // case-insensitive; after "visible"
    step.hidden = {"Spleen", "Heart"};
    step.select = "Liver";
    Diagnostics d;
    const Scene scene = f.play(step, d);
    // The unlabelled tissue keeps its state; "others" hides skin and gallbladder.
    EXPECT_EQ(visibilities(scene), (std::vector<SegmentVisibility>{G, H, V, H, V, G}));
    EXPECT_EQ(scene.selectedSegment, 2);
    EXPECT_TRUE(scene.highlightedSegments.empty());
    ASSERT_EQ(d.warnings.size(), 1u); // one warning naming both
    EXPECT_NE(d.warnings[0].find("lesson step: structures \"Spleen\", \"Heart\" are not in the loaded data"),
              std::string::npos)
        << d.warnings[0];
    EXPECT_EQ(scene.settings.shading, ShadingMode::Tone);

    // A group selected: its members highlighted, as when a system is chosen in the tree.
    LessonStep group;
    group.select = "Urinary system";
    Diagnostics none;
    const Scene grouped = f.play(group, none);
    EXPECT_EQ(grouped.selectedSegment, -1);
    EXPECT_EQ(grouped.highlightedSegments, (std::vector<int>{4, 5}));
    EXPECT_TRUE(none.warnings.empty());
}

TEST(LessonPlayback, EveryStepStartsFromTheBase)
{
    const Fixture f;
    LessonStep hideLiver, plain;
    hideLiver.hidden = {"Liver"};
    hideLiver.select = "Gallbladder";
    hideLiver.from = StandardView::Left;
    Diagnostics d;
    Scene scene = f.play(hideLiver, d);
    EXPECT_EQ(scene.segments[2].visibility, H);
    // The next step shows the base again, whatever the one before it changed.
    applyLessonStep(plain, f.data, f.base, SliceViewState{}, scene, nullptr, "step 2", d);
    EXPECT_EQ(visibilities(scene), visibilities(f.base));
    EXPECT_EQ(scene.selectedSegment, -1);
    EXPECT_EQ(scene.camera.orientation, f.base.camera.orientation);
    EXPECT_TRUE(d.warnings.empty());
}

TEST(LessonPlayback, FromAndFrameSetTheCamera)
{
    const Fixture f;
    LessonStep step;
    step.from = StandardView::Posterior;
    Diagnostics d;
    const Scene back = f.play(step, d);
    const Camera expected = standardViewCamera(StandardView::Posterior, {1, 2, 3}, 300.0, f.base.camera.fovYDegrees);
    EXPECT_EQ(back.camera.targetMm, expected.targetMm);
    EXPECT_EQ(back.camera.orientation, expected.orientation);
    EXPECT_DOUBLE_EQ(back.camera.distanceMm, expected.distanceMm);

    // Framing the liver from the front (looking along -y, up +z): the box centre in the middle, and
    // the tallest extent (z, +-20 mm) at 60 % of the half field of view, measured from the nearest
    // corner plane (y = +5): distance = 5 + 20 / (0.6 tan 15 deg).
    step.from = StandardView::Anterior;
    step.frame = {"Liver"};
    const Scene framed = f.play(step, d);
    EXPECT_NEAR(glm::length(framed.camera.targetMm), 0.0, 1e-9);
    EXPECT_NEAR(framed.camera.distanceMm, 5.0 + 20.0 / (0.6 * std::tan(15.0 * M_PI / 180.0)), 1e-6);
    // Two structures: the box around both (x -10..30, y -5..5, z -20..20), centred at (10, 0, 0).
    step.frame = {"Liver", "Gallbladder"};
    const Scene both = f.play(step, d);
    EXPECT_NEAR(both.camera.targetMm.x, 10.0, 1e-9);
    EXPECT_NEAR(both.camera.targetMm.z, 0.0, 1e-9);
    // A structure without voxels frames nothing: the camera stays where "from" put it.
    step.frame = {"Right kidney"};
    const Scene empty = f.play(step, d);
    EXPECT_EQ(empty.camera.targetMm, standardViewCamera(StandardView::Anterior, {1, 2, 3}, 300.0).targetMm);
    EXPECT_TRUE(d.warnings.empty());
}

TEST(LessonPlayback, ARecordedStepBringsTheViewBack)
{
    const Fixture f;
    Scene shown = f.base;
    shown.camera.orbit({0, 0, 1}, 40.0);
    shown.camera.distanceMm = 420.0;
    shown.segments[3].visibility = H;
    shown.segments[4].visibility = G;
    shown.selectedSegment = 5;
    shown.lens.enabled = true;
    shown.lens.centre = {0.25, 0.75};
    shown.lens.radius = 0.3;
    shown.cuts.planes.push_back({});
    shown.settings.shading = ShadingMode::None; // not part of a lesson
    SliceViewState slices;
    slices.layout = ViewLayout::FourUp;
    slices.crosshairMm = glm::dvec3(4, 5, 6);

    const LessonStep recorded = recordLessonStep(shown, &f.anatomy, &slices, "Kidneys", "The [[Right kidney]].");
    Lesson lesson{"rec", "Recorded", "", {recorded}};
    Diagnostics d;
    const Lesson read = readLessonJson(writeLessonJson(lesson), "rec.json", d);
    ASSERT_EQ(read, lesson);

    SliceViewState playedSlices;
    const Scene played = f.play(read.steps[0], d, &playedSlices);
    EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
    EXPECT_EQ(visibilities(played), visibilities(shown));
    EXPECT_EQ(played.selectedSegment, 5);
    EXPECT_NEAR(glm::distance(played.camera.targetMm, shown.camera.targetMm), 0.0, 1e-9);
    EXPECT_NEAR(played.camera.distanceMm, 420.0, 1e-9);
    EXPECT_NEAR(std::abs(glm::dot(played.camera.orientation, shown.camera.orientation)), 1.0, 1e-12);
    EXPECT_TRUE(played.lens.enabled);
    EXPECT_EQ(played.lens.centre, shown.lens.centre);
    EXPECT_EQ(played.cuts.planes.size(), 1u);
    EXPECT_EQ(played.settings.shading, ShadingMode::Tone); // the student's, not the recorder's
    EXPECT_EQ(playedSlices.layout, ViewLayout::FourUp);
    EXPECT_EQ(playedSlices.crosshairMm, slices.crosshairMm);
}

TEST(LessonPlayback, AClickAnswersAQuestionWhenItIsOnTheAnswer)
{
    const Fixture f;
    const LessonQuestion liver{"Click the liver.", "Liver", ""};
    EXPECT_TRUE(answersLessonQuestion(liver, f.anatomy, f.base, 2));
    EXPECT_FALSE(answersLessonQuestion(liver, f.anatomy, f.base, 3));
    EXPECT_FALSE(answersLessonQuestion(liver, f.anatomy, f.base, 0));  // unlabelled tissue
    EXPECT_FALSE(answersLessonQuestion(liver, f.anatomy, f.base, -1)); // nothing under the cursor
    const LessonQuestion kidney{"Click a kidney.", "Urinary system", ""};
    EXPECT_TRUE(answersLessonQuestion(kidney, f.anatomy, f.base, 4));
    EXPECT_TRUE(answersLessonQuestion(kidney, f.anatomy, f.base, 5));
    EXPECT_FALSE(answersLessonQuestion(kidney, f.anatomy, f.base, 2));
    const LessonQuestion absent{"Click the spleen.", "Spleen", ""};
    EXPECT_FALSE(answersLessonQuestion(absent, f.anatomy, f.base, 2));
    // An answer the data lacks is warned about when its step is shown.
    LessonStep step;
    step.question = absent;
    Diagnostics d;
    f.play(step, d);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("\"Spleen\""), std::string::npos);
}
