// Fuzz target: the session reader (applySessionJson) on arbitrary bytes, applied to a scene made
// for a small synthetic label map. Checks the reader's "all or nothing" promise: when it throws,
// the scene is unchanged (same session JSON from the writer, same revision, no warnings passed on);
// when it accepts, the result is a scene the writer saves and the reader accepts again unchanged.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "FuzzCheck.hpp"
#include "core/io/SessionFile.hpp"
#include "core/model/Camera.hpp"

namespace {

using ves::fuzz::require;

// A scene with label values 0, 1, 2, 5, 9, 42, 1000 and some state away from the defaults, so
// that fallbacks and matches by label value are both exercised.
const ves::Scene& baseScene()
{
    static const ves::Scene scene = [] {
        ves::VolumeGrid grid;
        grid.dims = {7, 1, 1};
        const ves::LabelMap map =
            ves::makeLabelMap(grid, ves::ScalarType::UInt16, {0, 1, 2, 5, 9, 42, 1000}, "fuzz-labels");
        ves::Scene s = ves::Scene::forData(&map, ves::Anatomy{});
        s.segments[2].visibility = ves::SegmentVisibility::Ghosted;
        s.segments[3].importance = 2.5;
        s.selectedSegment = 4;
        s.lens.enabled = true;
        s.camera = ves::standardViewCamera(ves::StandardView::Left, {10, 20, 30}, 150);
        return s;
    }();
    return scene;
}

// Session JSON with the camera orientation removed (returned separately): re-normalizing a unit
// quaternion may change its last bit, which is not a change of the scene.
nlohmann::json withoutOrientation(const std::string& session, glm::dvec4& orientation)
{
    nlohmann::json j = nlohmann::json::parse(session);
    const nlohmann::json& q = j["camera"]["orientation_wxyz"];
    orientation = {q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()};
    j["camera"].erase("orientation_wxyz");
    return j;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const ves::Scene& base = baseScene();
    static const std::string before = ves::writeSessionJson(base);
    ves::Scene scene = base;
    ves::Diagnostics diagnostics;
    const std::string_view json(reinterpret_cast<const char*>(data), size);
    try {
        ves::applySessionJson(scene, json, "fuzz.json", diagnostics);
    } catch (const std::exception& e) {
        if (!dynamic_cast<const ves::LoadError*>(&e))
            ves::fuzz::rejectedWithoutLoadError(e);
        // The documented error path: nothing may have changed.
        require(ves::writeSessionJson(scene) == before, "a rejected session changed the scene");
        require(scene.revision == base.revision, "a rejected session bumped the revision");
        require(diagnostics.warnings.empty(), "a rejected session passed warnings on");
        return 0;
    }
    require(scene.revision == base.revision + 1, "an accepted session did not bump the revision exactly once");
    require(scene.segments.size() == base.segments.size(), "an accepted session changed the segment count");
    for (std::size_t i = 0; i < scene.segments.size(); ++i)
        require(scene.segments[i].labelValue == base.segments[i].labelValue, "a segment's label value changed");
    require(scene.selectedSegment >= -1 && scene.selectedSegment < static_cast<int>(scene.segments.size()),
            "the selection is outside the segments");
    require(std::abs(glm::length(scene.camera.orientation) - 1.0) < 1e-9, "the camera orientation is not a unit");

    // What the writer saves, the reader must accept, and it must restore the same scene.
    const std::string saved = ves::writeSessionJson(scene);
    ves::Scene restored = base;
    ves::Diagnostics restoredDiagnostics;
    try {
        ves::applySessionJson(restored, saved, "saved.json", restoredDiagnostics);
    } catch (const std::exception& e) {
        ves::fuzz::invariantBroken(std::string("the reader rejects the writer's output: ") + e.what() + "\n" + saved);
    }
    require(restoredDiagnostics.warnings.empty(),
            "the writer's output causes warnings: " +
                (restoredDiagnostics.warnings.empty() ? std::string() : restoredDiagnostics.warnings.front()));
    glm::dvec4 q1, q2;
    const nlohmann::json j1 = withoutOrientation(saved, q1);
    const nlohmann::json j2 = withoutOrientation(ves::writeSessionJson(restored), q2);
    require(j1 == j2, "saving and loading changed the scene:\n" + j1.dump() + "\n---\n" + j2.dump());
    require(glm::length(q1 - q2) < 1e-12, "saving and loading changed the camera orientation");
    return 0;
}
