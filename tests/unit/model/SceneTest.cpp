#include <cmath>

#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/SessionFile.hpp"
#include "core/model/Camera.hpp"
#include "core/model/TransferFunction.hpp"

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

TEST(TransferFunction, OpacityCorrectionIsExactAtTheExtremes)
{
    EXPECT_EQ(correctedOpacity(0.0, 2.0), 0.0);
    EXPECT_EQ(correctedOpacity(1.0, 0.001), 1.0);
    EXPECT_EQ(correctedOpacity(-0.1, 1.0), 0.0);
    EXPECT_NEAR(correctedOpacity(0.5, 1.0), 0.5, 1e-15);
    EXPECT_NEAR(correctedOpacity(0.5, 2.0), 0.75, 1e-15);
    // Tiny opacity and step: no cancellation (the naive 1 - pow(1 - a, d) loses all digits).
    EXPECT_NEAR(correctedOpacity(1e-12, 0.25) / 0.25e-12, 1.0, 1e-9);
    // Composition of two half steps equals one full step.
    const double half = correctedOpacity(0.3, 0.5);
    EXPECT_NEAR(1.0 - (1.0 - half) * (1.0 - half), 0.3, 1e-15);
}

TEST(TransferFunction, JsonRoundTripAndInterpolation)
{
    const TransferFunction tf = parseTransferFunctionJson(
        R"({"color": [[-1000, 0, 0, 0], [1000, 1, 0.5, 0]], "opacity": [[0, 0], [100, 0.5]]})", "t");
    EXPECT_NEAR(tf.colorAt(0).r, 0.5f, 1e-6);
    EXPECT_NEAR(tf.opacityAt(50), 0.25, 1e-12);
    EXPECT_EQ(tf.opacityAt(-500), 0.0);
    EXPECT_EQ(tf.opacityAt(5000), 0.5);
    const TransferFunction back = parseTransferFunctionJson(writeTransferFunctionJson(tf), "w");
    EXPECT_EQ(back.color.size(), 2u);
    EXPECT_NEAR(back.opacityAt(50), 0.25, 1e-12);
}

TEST(TransferFunction, BadFilesAreRejected)
{
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"{", "malformed JSON"},
        {"[]", "JSON object"},
        {R"({"color": [[0,0,0,0]]})", "\"opacity\""},
        {R"({"color": [[0,0,0]], "opacity": [[0,1]]})", "array of 4"},
        {R"({"color": [[0,2,0,0]], "opacity": [[0,1]]})", "0..1"},
        {R"({"color": [[0,0,0,0]], "opacity": [[0,1.5]]})", "0..1"},
        {R"({"color": [[5,0,0,0],[1,0,0,0]], "opacity": [[0,1]]})", "sorted"},
        {R"({"color": [[0,0,0,0]], "opacity": [[0,1]], "extra": 1})", "unknown key"},
    };
    for (const auto& [json, fragment] : cases)
        expectThrowsWith([&] { parseTransferFunctionJson(json, "tf.json"); }, {"tf.json", fragment});
}

TEST(Camera, AnteriorViewLooksAtThePatientsFront)
{
    const Camera c = standardViewCamera(StandardView::Anterior, {0, 0, 0}, 100);
    EXPECT_GT(c.positionMm().y, 0.0); // in front (anterior = +y)
    EXPECT_NEAR(c.up().z, 1.0, 1e-12);
    // Patient's right (+x) appears on the image's left.
    EXPECT_NEAR(c.right().x, -1.0, 1e-12);
    const Camera left = standardViewCamera(StandardView::Left, {0, 0, 0}, 100);
    EXPECT_LT(left.positionMm().x, 0.0);
    const Camera sup = standardViewCamera(StandardView::Superior, {0, 0, 0}, 100);
    EXPECT_GT(sup.positionMm().z, 0.0);
}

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
