// The declared ranges of the numeric settings: what they accept, how they read in
// messages, and that the session and render-settings files refuse what lies outside them while
// accepting both ends of every range (so a value the panel or the CLI can set always reloads).
#include <clocale>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/SettingRanges.hpp"
#include "core/io/SessionFile.hpp"

using namespace ves;

TEST(SettingRanges, BoundsAreInclusiveAndNonFiniteValuesAreOutside)
{
    const NumericRange r{0.05, 64.0};
    EXPECT_TRUE(r.contains(0.05));
    EXPECT_TRUE(r.contains(64.0));
    EXPECT_TRUE(r.contains(1.0));
    EXPECT_FALSE(r.contains(std::nextafter(0.05, 0.0)));
    EXPECT_FALSE(r.contains(std::nextafter(64.0, 100.0)));
    EXPECT_FALSE(r.contains(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_FALSE(r.contains(std::numeric_limits<double>::infinity()));
    EXPECT_FALSE(r.contains(-std::numeric_limits<double>::infinity()));
}

TEST(SettingRanges, TextIsPlainAndLocaleIndependent)
{
    EXPECT_EQ(ranges::kSamplesPerVoxel.text(), "0.05..64");
    EXPECT_EQ(ranges::kPhantomVoxelMm.text(), "0.5..8 mm");
    EXPECT_EQ(ranges::kSegmentImportance.text(), "0..1000000");
    EXPECT_EQ(ranges::kCameraDistanceMm.text(), "1e-09..1e+12 mm");
    if (std::setlocale(LC_ALL, "de_DE.UTF-8")) {
        EXPECT_EQ(ranges::kSamplesPerVoxel.text(), "0.05..64");
        EXPECT_EQ(parseNumber("0.25"), 0.25);
        std::setlocale(LC_ALL, "C");
    }
}

TEST(SettingRanges, ParseNumberTakesOneWholeNumber)
{
    EXPECT_EQ(parseNumber("1.5"), 1.5);
    EXPECT_EQ(parseNumber("-2e-3"), -2e-3);
    EXPECT_FALSE(parseNumber(""));
    EXPECT_FALSE(parseNumber("1,5"));
    EXPECT_FALSE(parseNumber("1.5x"));
    EXPECT_FALSE(parseNumber("x"));
    EXPECT_FALSE(parseNumber("1.5 2"));
}

namespace {

// Render settings with every numeric field at the low (or high) end of its declared range.
RenderSettings settingsAtEnds(bool high)
{
    const auto at = [high](const NumericRange& r) { return high ? r.hi : r.lo; };
    RenderSettings s;
    s.samplesPerVoxel = at(ranges::kSamplesPerVoxel);
    s.ertThreshold = at(ranges::kErtThreshold);
    s.interactionResolution = at(ranges::kInteractionResolution);
    s.interactionSamples = at(ranges::kInteractionSamples);
    s.weights = {at(ranges::kImportanceWeight), at(ranges::kImportanceWeight), at(ranges::kImportanceWeight),
                 at(ranges::kImportanceWeight), at(ranges::kImportanceWeight), at(ranges::kImportanceWeight)};
    s.silhouetteS1 = s.silhouetteS2 = at(ranges::kSilhouetteEdge);
    s.silhouetteP = at(ranges::kSilhouetteExponent);
    s.silhouetteDarkening = at(ranges::kSilhouetteDarkening);
    s.gradientFullScaleHuPerMm = at(ranges::kGradientFullScaleHuPerMm);
    s.ambient = s.diffuse = s.specular = at(ranges::kLightFactor);
    s.shininess = at(ranges::kShininess);
    s.warmFactor = s.coolFactor = at(ranges::kToneFactor);
    s.background = s.warmColor = s.coolColor = glm::vec3(float(at(ranges::kColorComponent)));
    return s;
}

void expectRefused(const std::string& json, const std::vector<std::string>& fragments)
{
    Diagnostics d;
    ves::test::expectThrowsWith([&] { readRenderSettingsJson(json, "look.json", d); }, fragments);
}

} // namespace

TEST(SettingRanges, RenderSettingsAtBothEndsOfEveryRangeRoundTrip)
{
    for (const bool high : {false, true}) {
        const RenderSettings s = settingsAtEnds(high);
        Diagnostics d;
        const RenderSettings back = readRenderSettingsJson(writeRenderSettingsJson(s), "look.json", d);
        EXPECT_EQ(back.samplesPerVoxel, s.samplesPerVoxel);
        EXPECT_EQ(back.ertThreshold, s.ertThreshold);
        EXPECT_EQ(back.silhouetteP, s.silhouetteP);
        EXPECT_EQ(back.gradientFullScaleHuPerMm, s.gradientFullScaleHuPerMm);
        EXPECT_EQ(back.weights.background, s.weights.background);
        EXPECT_EQ(back.shininess, s.shininess);
    }
}

TEST(SettingRanges, RenderSettingsOutsideTheirRangeAreRefusedWithTheRange)
{
    expectRefused(R"({"silhouette": [0.4, 3, -1]})", {"look.json", "settings.silhouette", "element 3", "0..10"});
    expectRefused(R"({"samples_per_voxel": 100})", {"settings.samples_per_voxel", "100", "0.05..64"});
    expectRefused(R"({"ert_threshold": 0})", {"settings.ert_threshold", "0.001..1"});
    expectRefused(R"({"weights": {"segment": -1}})", {"settings.weights.segment", "0..10000"});
    expectRefused(R"({"background": [0, 2, 0]})", {"settings.background", "element 2", "0..1"});
    expectRefused(R"({"gradient_full_scale_hu_per_mm": 0})", {"0.001..100000 HU/mm"});
}

TEST(SettingRanges, SessionValuesOutsideTheirRangeAreRefusedAndTinyCamerasLoad)
{
    Scene scene;
    scene.segments.resize(1);
    const auto refused = [&](const std::string& json, const std::vector<std::string>& fragments) {
        Diagnostics d;
        const Scene before = scene;
        ves::test::expectThrowsWith([&] { applySessionJson(scene, json, "s.json", d); }, fragments);
        EXPECT_EQ(scene.lens.radius, before.lens.radius); // nothing applied
    };
    refused(R"({"version": 1, "lens": {"centre": [2, 0.5]}})", {"lens.centre", "element 1", "0..1"});
    refused(R"({"version": 1, "lens": {"radius": -1}})", {"lens.radius", "0..10"});
    refused(R"({"version": 1, "camera": {"fov_y_degrees": 180}})", {"camera.fov_y_degrees", "1..170 degrees"});
    refused(R"({"version": 1, "camera": {"distance_mm": 0}})", {"camera.distance_mm", "mm"});
    // A camera 5 micrometres from a volume of 1e-4 mm voxels is a valid session.
    Diagnostics d;
    applySessionJson(scene, R"({"version": 1, "camera": {"distance_mm": 5e-3}})", "s.json", d);
    EXPECT_EQ(scene.camera.distanceMm, 5e-3);
}
