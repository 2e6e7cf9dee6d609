// Cuts in session files (core/io/SessionCuts.hpp through SessionFile): a round trip restores the
// planes, their sides, the crop box, the face and the window; bad values are refused naming the
// key, and the scene is left untouched.
#include <string>

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "core/io/SessionFile.hpp"

using namespace ves;

namespace {

Scene cutScene()
{
    Scene scene;
    scene.segments.resize(1);
    scene.cuts.planes = {CutPlane::alongWorldAxis(2, -120.25),
                         {{1.5, -2.0, 30.0}, glm::normalize(glm::dvec3(0.3, -1.0, 0.2)), CutSide::Positive},
                         CutPlane::alongWorldAxis(0, 8.0, CutSide::Negative)};
    scene.cuts.crop = {true, {-100.5, -80.0, -300.0}, {90.0, 60.25, 10.0}};
    scene.cuts.face = CutFace::Labels;
    scene.cuts.window = kLungWindow;
    return scene;
}

void expectSameCuts(const Cuts& a, const Cuts& b)
{
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (std::size_t i = 0; i < a.planes.size(); ++i) {
        EXPECT_EQ(a.planes[i].pointMm, b.planes[i].pointMm) << i;
        EXPECT_EQ(a.planes[i].normal, b.planes[i].normal) << i;
        EXPECT_EQ(a.planes[i].removes, b.planes[i].removes) << i;
    }
    EXPECT_EQ(a.crop.enabled, b.crop.enabled);
    EXPECT_EQ(a.crop.minMm, b.crop.minMm);
    EXPECT_EQ(a.crop.maxMm, b.crop.maxMm);
    EXPECT_EQ(a.face, b.face);
    EXPECT_EQ(a.window.widthHu, b.window.widthHu);
    EXPECT_EQ(a.window.levelHu, b.window.levelHu);
}

// The session of `scene` with the text `from` of its "cuts" object replaced by `to`.
std::string edited(const Scene& scene, const std::string& from, const std::string& to)
{
    std::string json = writeSessionJson(scene);
    const std::size_t at = json.find(from);
    EXPECT_NE(at, std::string::npos) << from << " in " << json;
    return at == std::string::npos ? json : json.replace(at, from.size(), to);
}

} // namespace

TEST(SessionCuts, RoundTripRestoresPlanesCropFaceAndWindow)
{
    const Scene saved = cutScene();
    Scene loaded;
    loaded.segments.resize(1);
    Diagnostics diagnostics;
    applySessionJson(loaded, writeSessionJson(saved), "s.json", diagnostics);
    EXPECT_TRUE(diagnostics.warnings.empty());
    expectSameCuts(loaded.cuts, saved.cuts);

    // No cuts at all round-trips too (and replaces the cuts the scene had).
    Scene none;
    none.segments.resize(1);
    applySessionJson(loaded, writeSessionJson(none), "s.json", diagnostics);
    expectSameCuts(loaded.cuts, none.cuts);
    EXPECT_FALSE(loaded.cuts.active());
}

TEST(SessionCuts, ASessionWithoutCutsKeepsTheScenes)
{
    Scene scene = cutScene();
    Diagnostics diagnostics;
    applySessionJson(scene, R"({"version": 1})", "old.json", diagnostics);
    expectSameCuts(scene.cuts, cutScene().cuts);
}

TEST(SessionCuts, BadValuesAreRefusedNamingTheKey)
{
    const Scene saved = cutScene();
    struct Case {
        std::string from, to, expected;
    };
    const Case cases[] = {
        {"\"face\": \"labels\"", "\"face\": \"colour\"", "\"cuts.face\" is \"colour\"; expected ct or labels"},
        {"\"removes\": \"positive\"", "\"removes\": \"front\"", "\"cuts.planes[1].removes\" is \"front\""},
        {"\"enabled\": true", "\"enabled\": 1", "\"cuts.crop.enabled\" must be true or false"},
        {"\"width_hu\": 1500.0", "\"width_hu\": -3", "cut window: the width must be a finite number above 0"},
        {"\"min_mm\": [\n        -100.5", "\"min_mm\": [\n        100.5", "crop box: inverted along x"},
        {"\"planes\": [", "\"planes\": [{\"normal\": [0, 0, 0]},", "holds 4 planes; at most 3"},
        {"\"point_mm\": [\n          1.5", "\"point_mm\": [\n          \"a\"", "\"cuts.planes[1].point_mm\" must be"},
    };
    for (const Case& c : cases) {
        Scene scene;
        scene.segments.resize(1);
        const Scene before = scene;
        Diagnostics diagnostics;
        try {
            applySessionJson(scene, edited(saved, c.from, c.to), "bad.json", diagnostics);
            ADD_FAILURE() << "accepted: " << c.to;
        } catch (const LoadError& e) {
            EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
        }
        expectSameCuts(scene.cuts, before.cuts);
    }
    // A zero normal on its own (three planes) is refused by the model's check.
    Scene scene;
    scene.segments.resize(1);
    Diagnostics diagnostics;
    EXPECT_THROW(
        applySessionJson(scene,
                         edited(saved, "\"normal\": [\n          0.0,\n          0.0,\n          1.0\n        ]",
                                "\"normal\": [0, 0, 0]"),
                         "zero.json", diagnostics),
        LoadError);
}
