// Session files (core/io/SessionFile.hpp): a round trip restores the scene, unknown keys warn and
// bad values are rejected without changing the scene, saving is atomic; and the render settings the
// window remembers: only what differs from the defaults, validated. Sessions applied to other data:
// SessionMatchingTest.cpp.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/SessionFile.hpp"
#include "core/lesson/LessonPlayback.hpp"
#include "core/model/Camera.hpp"

using namespace ves;
using namespace ves::test;

namespace {
Scene threeSegmentScene()
{
    VolumeGrid g;
    g.dims = {3, 1, 1};
    const LabelMap map = makeLabelMap(g, ScalarType::UInt8, {0, 4, 9}, "m");
    Anatomy anatomy;
    return Scene::forData(&map, anatomy);
}
} // namespace

TEST(Session, RoundTripRestoresEverything)
{
    Scene a = threeSegmentScene();
    a.segments[1].visibility = SegmentVisibility::Ghosted;
    a.segments[2].importance = 3.5;
    a.segments[2].color = {0.1f, 0.2f, 0.3f};
    a.selectedSegment = 2;
    a.lens.enabled = true;
    a.lens.centre = {0.3, 0.7};
    a.settings.shading = ShadingMode::Tone;
    a.settings.composition = CompositionMode::ImportanceAware;
    a.settings.weights = {0.5, 0.1, 0.2, 0.3, 2.0, 0.4};
    a.settings.silhouetteDarkening = 1.5;
    a.camera = standardViewCamera(StandardView::Left, {1, 2, 3}, 50);
    TempDir dir;
    saveSessionFile(a, dir / "s.json");
    Scene b = threeSegmentScene();
    Diagnostics d;
    loadSessionFile(b, dir / "s.json", d);
    EXPECT_TRUE(d.warnings.empty()) << (d.warnings.empty() ? "" : d.warnings[0]);
    EXPECT_EQ(b.segments[1].visibility, SegmentVisibility::Ghosted);
    EXPECT_EQ(b.segments[2].importance, 3.5);
    EXPECT_NEAR(b.segments[2].color.g, 0.2f, 1e-6);
    EXPECT_EQ(b.selectedSegment, 2);
    EXPECT_TRUE(b.lens.enabled);
    EXPECT_EQ(b.settings.shading, ShadingMode::Tone);
    EXPECT_EQ(b.settings.composition, CompositionMode::ImportanceAware);
    EXPECT_EQ(b.settings.weights.segment, 2.0);
    EXPECT_EQ(b.settings.weights.background, 0.4);
    EXPECT_EQ(b.settings.silhouetteDarkening, 1.5);
    EXPECT_NEAR(glm::length(b.camera.positionMm() - a.camera.positionMm()), 0.0, 1e-9);
}

TEST(Session, UnknownKeysWarnBadValuesRejectWithoutChangingTheScene)
{
    Scene scene = threeSegmentScene();
    Diagnostics d;
    applySessionJson(scene, R"({"version": 1, "colour_scheme": 3, "lens": {"enabled": true, "shape": "square"}})",
                     "s.json", d);
    EXPECT_EQ(d.warnings.size(), 2u);
    EXPECT_TRUE(scene.lens.enabled);

    const Scene before = scene;
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"not json", "malformed JSON"},
        {R"({"segments": []})", "version"},
        {R"({"version": 99})", "up to version 1"},
        {R"({"version": 1, "settings": {"shading": "toon"}})", "settings.shading"},
        {R"({"version": 1, "settings": {"ert_threshold": 2}})", "settings.ert_threshold"},
        {R"({"version": 1, "settings": {"samples_per_voxel": "many"}})", "must be a number"},
        {R"({"version": 1, "camera": {"orientation_wxyz": [0, 0, 0, 0]}})", "not a rotation"},
        {R"({"version": 1, "segments": [{"label": 4, "visibility": "hidden"}, {"label": 9, "importance": -1}]})",
         "segments[1].importance"},
        {R"({"version": 1, "segments": {"label": 4}})", "must be an array"},
        {R"({"version": 1, "lens": {"centre": [1]}})", "lens.centre"},
        {R"({"version": 1, "settings": {"composition": "magic"}})", "settings.composition"},
        {R"({"version": 1, "settings": {"weights": {"segment": -2}}})", "settings.weights.segment"},
    };
    for (const auto& [json, fragment] : cases) {
        expectThrowsWith([&] { applySessionJson(scene, json, "s.json", d); }, {"s.json", fragment});
        EXPECT_EQ(scene.segments[1].visibility, before.segments[1].visibility) << json;
        EXPECT_EQ(scene.revision, before.revision) << json;
    }
}

TEST(Session, AtomicSaveKeepsTheOldFileWhenWritingFails)
{
    TempDir dir;
    writeText(dir / "s.json", "old content");
    std::filesystem::create_directories(dir / "sub");
    // The target is a directory: rename fails, the temporary is removed, nothing is lost.
    expectThrowsWith([&] { writeFileAtomically(dir / "sub", "new"); }, {"sub", "previous file is unchanged"});
    std::ifstream in(dir / "s.json");
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content, "old content");
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
        files += e.is_regular_file();
    EXPECT_EQ(files, 1u);
}

TEST(Session, RememberedSettingsHoldOnlyChangedFieldsAndReadBackOntoTheDefaults)
{
    EXPECT_EQ(writeRenderSettingsJson(RenderSettings{}), "{}");
    RenderSettings s;
    s.shading = s.shading == ShadingMode::Tone ? ShadingMode::None : ShadingMode::Tone;
    s.smoothBoundaries = !s.smoothBoundaries;
    s.weights.segment = 3.5;
    s.background = {1.0f, 1.0f, 1.0f};
    const std::string json = writeRenderSettingsJson(s);
    EXPECT_EQ(json.find("ambient"), std::string::npos) << json; // unchanged: follows the defaults
    Diagnostics d;
    const RenderSettings back = readRenderSettingsJson(json, "settings", d);
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_EQ(back.shading, s.shading);
    EXPECT_EQ(back.smoothBoundaries, s.smoothBoundaries);
    EXPECT_EQ(back.weights.segment, 3.5);
    EXPECT_EQ(back.background, s.background);
    EXPECT_EQ(back.ambient, RenderSettings{}.ambient);
    expectThrowsWith([&] { readRenderSettingsJson(R"({"ert_threshold": 7})", "remembered settings", d); },
                     {"remembered settings", "settings.ert_threshold"});
    expectThrowsWith([&] { readRenderSettingsJson("{", "remembered settings", d); }, {"malformed JSON"});
}

TEST(Session, LessonsTravelWithTheSession)
{
    Scene a = threeSegmentScene();
    Lesson lesson;
    lesson.id = "mine";
    lesson.title = "My lesson";
    lesson.steps.push_back(recordLessonStep(a, nullptr, nullptr, "One", "The first step."));
    lesson.steps[0].question = LessonQuestion{"Click it.", "4", ""};
    const std::vector<Lesson> lessons{lesson};
    const std::string json = writeSessionJson(a, nullptr, nullptr, &lessons);

    Scene b = threeSegmentScene();
    std::vector<Lesson> read;
    Diagnostics d;
    applySessionJson(b, json, "s.json", d, nullptr, nullptr, &read);
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_EQ(read, lessons);
    // Read without asking for lessons: ignored, no warning; a session without lessons keeps the list.
    applySessionJson(b, json, "s.json", d);
    EXPECT_TRUE(d.warnings.empty());
    applySessionJson(b, writeSessionJson(a), "plain.json", d, nullptr, nullptr, &read);
    EXPECT_EQ(read, lessons);
    // A bad lesson rejects the whole session: neither the scene nor the lessons change.
    std::string bad = json;
    const std::size_t at = bad.find("\"The first step.\"");
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, std::string("\"The first step.\"").size(), "42");
    Scene c = threeSegmentScene();
    c.segments[1].visibility = SegmentVisibility::Hidden;
    std::vector<Lesson> untouched;
    try {
        applySessionJson(c, bad, "bad.json", d, nullptr, nullptr, &untouched);
        FAIL() << "a session with a bad lesson was applied";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json lessons[0]: \"steps[0].text\" must be a string"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(untouched.empty());
    EXPECT_EQ(c.segments[1].visibility, SegmentVisibility::Hidden);
}

TEST(Session, PinsRoundTripAndBadOnesAreRefused)
{
    Scene a = threeSegmentScene();
    a.pins = {{{1.5, -2.0, 30.25}, "Hepatic flexure", 4}, {{0, 0, 0}, "", 0}};
    Scene b = threeSegmentScene();
    Diagnostics d;
    applySessionJson(b, writeSessionJson(a), "pins.json", d);
    EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
    EXPECT_EQ(b.pins, a.pins);
    // A session without pins leaves none from before: the pins are the session's.
    applySessionJson(b, R"({"version": 1, "pins": []})", "none.json", d);
    EXPECT_TRUE(b.pins.empty());
    // A pin on a label the data lacks stays, on no structure.
    applySessionJson(b, R"({"version": 1, "pins": [{"position_mm": [1, 2, 3], "note": "x", "label": 77}]})",
                     "other.json", d);
    ASSERT_EQ(b.pins.size(), 1u);
    EXPECT_EQ(b.pins[0].labelValue, 0);
    const std::string manyPins = [] {
        std::string s = R"({"version": 1, "pins": [)";
        for (std::size_t i = 0; i <= kMaxPins; ++i)
            s += std::string(i ? "," : "") + R"({"position_mm": [0, 0, 0]})";
        return s + "]}";
    }();
    const struct {
        std::string json, expected;
    } bad[] = {
        {R"({"version": 1, "pins": {}})", "\"pins\" must be a list of pins"},
        {R"({"version": 1, "pins": [{"note": "x"}]})", "\"pins[0].position_mm\" is missing"},
        {R"({"version": 1, "pins": [{"position_mm": [1, 2]}]})", "\"pins[0].position_mm\" must be an array of three"},
        {R"({"version": 1, "pins": [{"position_mm": [1, 2, 3], "note": 5}]})", "\"pins[0].note\" must be a string"},
        {R"({"version": 1, "pins": [{"position_mm": [1, 2, 3], "label": "liver"}]})",
         "\"pins[0].label\" must be an integer"},
        {R"({"version": 1, "pins": [{"position_mm": [1, 2, 3], "note": ")" + std::string(501, 'n') + "\"}]}",
         "\"pins[0].note\" is 501 bytes long"},
        {manyPins, "holds 100 pins; at most 99"},
    };
    for (const auto& c : bad) {
        Scene s = threeSegmentScene();
        s.pins = a.pins;
        try {
            applySessionJson(s, c.json, "bad.json", d);
            ADD_FAILURE() << "accepted: " << c.json.substr(0, 80);
        } catch (const LoadError& e) {
            EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
        }
        EXPECT_EQ(s.pins, a.pins); // untouched
    }
}
