// Fuzz target: the lesson reader (readLessonJson) on arbitrary bytes. A rejected file is a
// LoadError; an accepted lesson is one the writer saves and the reader reads back equal, and every
// one of its steps plays on a scene of a small synthetic label map without an exception (its
// recorded views were validated when it was read, so playing one can no longer fail).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

#include "FuzzCheck.hpp"
#include "core/lesson/LessonPlayback.hpp"

namespace {

using ves::fuzz::require;

const ves::Scene& baseScene()
{
    static const ves::Scene scene = [] {
        ves::VolumeGrid grid;
        grid.dims = {6, 1, 1};
        const ves::LabelMap map = ves::makeLabelMap(grid, ves::ScalarType::UInt16, {0, 1, 2, 5, 9, 42}, "fuzz-labels");
        ves::Scene s = ves::Scene::forData(&map, ves::Anatomy{});
        s.camera = ves::standardViewCamera(ves::StandardView::Anterior, {0, 0, 0}, 100);
        return s;
    }();
    return scene;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view json(reinterpret_cast<const char*>(data), size);
    ves::Diagnostics diagnostics;
    ves::Lesson lesson;
    try {
        lesson = ves::readLessonJson(json, "fuzz.json", diagnostics);
    } catch (const std::exception& e) {
        if (!dynamic_cast<const ves::LoadError*>(&e))
            ves::fuzz::rejectedWithoutLoadError(e);
        return 0;
    }
    require(!lesson.steps.empty() && lesson.steps.size() <= ves::kMaxLessonSteps, "a lesson without steps was read");
    require(ves::validLessonId(lesson.id), "a lesson with an invalid id was read: " + lesson.id);
    const std::string saved = ves::writeLessonJson(lesson);
    try {
        ves::Diagnostics again;
        require(ves::readLessonJson(saved, "saved.json", again) == lesson, "saving and reading changed the lesson");
        require(again.warnings.empty(), "the writer's output causes warnings");
    } catch (const ves::LoadError& e) {
        ves::fuzz::invariantBroken(std::string("the reader rejects the writer's output: ") + e.what());
    }
    const ves::Scene& base = baseScene();
    const std::vector<ves::WorldBox> bounds(base.segments.size());
    ves::LessonData where;
    where.segmentBounds = &bounds;
    for (const ves::LessonStep& step : lesson.steps) {
        ves::Scene scene = base;
        ves::SliceViewState slices;
        ves::Diagnostics played;
        try {
            ves::applyLessonStep(step, where, base, ves::SliceViewState{}, scene, &slices, "step", played);
        } catch (const std::exception& e) {
            ves::fuzz::invariantBroken(std::string("a step of an accepted lesson failed to play: ") + e.what());
        }
        require(scene.segments.size() == base.segments.size(), "a step changed the segment count");
        require(scene.selectedSegment >= -1 && scene.selectedSegment < static_cast<int>(scene.segments.size()),
                "a step selected a segment outside the scene");
    }
    return 0;
}
