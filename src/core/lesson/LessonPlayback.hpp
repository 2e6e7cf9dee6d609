#pragma once
// Playing a lesson step (core/lesson/Lesson.hpp) on loaded data: the scene and slice views it
// shows, whether a click answers its question, and a step recorded from the current view. Shared by
// the Lessons dock, vesalius-render --lesson and the tests.
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/lesson/Lesson.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"
#include "core/model/SegmentFraming.hpp"
#include "core/slice/SliceViewState.hpp"

namespace ves {

// What a step needs to know of the data it is shown on.
struct LessonData {
    const Anatomy* anatomy = nullptr;                     // names; without it no name resolves
    const std::vector<WorldBox>* segmentBounds = nullptr; // segmentWorldBounds, for "frame"
    glm::dvec3 centreMm{0.0};                             // the data set's bounding sphere, for "from"
    double radiusMm = 1.0;
    double aspect = 1.0; // width / height of the view the step is shown in, for "frame"
};

// Shows `step`: `scene` and `slices` (when given) become `base` (the data set's initial scene, with
// the student's render settings) and `baseSlices` changed by the step, so that every step shows the
// same whatever came before it. Names the data lacks are warned about (once per step, naming them)
// and skipped; a bad recorded view throws LoadError naming `sourceName` and leaves both untouched.
void applyLessonStep(const LessonStep& step, const LessonData& data, const Scene& base,
                     const SliceViewState& baseSlices, Scene& scene, SliceViewState* slices,
                     const std::string& sourceName, Diagnostics& diagnostics);

// The segments a lesson name refers to in `scene` (empty when none).
std::vector<std::size_t> lessonSegments(const Anatomy& anatomy, const Scene& scene, const std::string& name);
// Whether a click on `segment` answers `question` right.
bool answersLessonQuestion(const LessonQuestion& question, const Anatomy& anatomy, const Scene& scene, int segment);

// A step showing the current view: `text`, `title` and the scene's camera, structure states,
// selection, lens and cuts, and the slice views when given, as a recorded view. The render
// settings and the pins are left out: they are the student's own (a step keeps the base's pins).
LessonStep recordLessonStep(const Scene& scene, const Anatomy* anatomy, const SliceViewState* slices, std::string title,
                            std::string text);

} // namespace ves
