// vesalius-render --lesson/--step and --pin (tools/LessonPinOptions.hpp).
#include "tools/LessonPinOptions.hpp"

#include <algorithm>
#include <iostream>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "core/lesson/LessonPlayback.hpp"
#include "core/model/SegmentFraming.hpp"
#include "core/util/Strings.hpp"

namespace ves {

// --lesson and --step: the step applied to `scene` (the data's initial scene and the session), its
// title and text printed. Problems with the data (names it lacks) are warnings.
void applyLessonOption(const std::string& lessonName, int stepNumber, double aspect, const Dataset& data, Scene& scene)
{
    Diagnostics diagnostics;
    const bool file = endsWithNoCase(lessonName, ".json");
    const Lesson lesson = file ? loadLessonFile(lessonName, diagnostics) : *findLesson(builtInLessons(), lessonName);
    const int steps = static_cast<int>(lesson.steps.size());
    if (stepNumber > steps)
        throw std::runtime_error("--step " + std::to_string(stepNumber) + ": lesson '" + lesson.id + "' has " +
                                 std::to_string(steps) + (steps == 1 ? " step" : " steps") + "; give --step 1 to " +
                                 std::to_string(steps));
    const LessonStep& step = lesson.steps[static_cast<std::size_t>(stepNumber - 1)];
    const std::vector<WorldBox> bounds = data.labels ? segmentWorldBounds(*data.labels) : std::vector<WorldBox>{};
    LessonData where;
    where.anatomy = &data.anatomy;
    where.segmentBounds = &bounds;
    boundingSphere(data.ct.grid, where.centreMm, where.radiusMm);
    where.aspect = aspect;
    const Scene base = scene;
    applyLessonStep(step, where, base, SliceViewState{}, scene, nullptr,
                    "lesson '" + lesson.id + "' step " + std::to_string(stepNumber), diagnostics);
    for (const std::string& w : diagnostics.warnings)
        std::cerr << "warning: " << w << "\n";
    std::cout << "lesson: " << lesson.id << ", step " << stepNumber << " of " << steps;
    if (!step.title.empty())
        std::cout << ": " << step.title;
    std::cout << "\n" << plainLessonText(step.text) << "\n";
    if (step.question)
        std::cout << "question: " << step.question->ask << "\n";
}

// --pin: each point's surface from the frame's ID map (as a Shift + click in the window), after
// the session's pins. A point where the view shows nothing is an error naming it.
void addPinOptions(const std::vector<std::pair<glm::dvec2, std::string>>& pins, const Dataset& data, const IdMap& map,
                   Scene& scene)
{
    for (const auto& [xy, note] : pins) {
        if (scene.pins.size() >= kMaxPins)
            throw std::runtime_error("--pin: at most " + std::to_string(kMaxPins) + " pins");
        const int x = std::clamp(static_cast<int>(xy.x * map.width), 0, map.width - 1);
        const int yDown = std::clamp(static_cast<int>((1.0 - xy.y) * map.height), 0, map.height - 1);
        const std::size_t i =
            static_cast<std::size_t>(yDown) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(x);
        const std::optional<glm::dvec3> point =
            pointAtPixel(scene.camera, data.ct.grid, map.width, map.height, x, yDown, map.depthMm[i]);
        if (!point) {
            std::ostringstream message;
            message.imbue(std::locale::classic());
            message << "--pin " << xy.x << "," << xy.y
                    << ": the view shows no surface there; give a point on the body (0..1, 0,0 = bottom left)";
            throw std::runtime_error(message.str());
        }
        const std::uint32_t segment = map.segment[i];
        Pin pin{*point, note, segment > 0 && segment < scene.segments.size() ? scene.segments[segment].labelValue : 0};
        scene.pins.push_back(std::move(pin));
    }
}

} // namespace ves
