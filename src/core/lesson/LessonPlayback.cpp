#include "core/lesson/LessonPlayback.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/io/SessionFile.hpp"
#include "core/util/Strings.hpp"

namespace ves {

using nlohmann::json;

std::vector<std::size_t> lessonSegments(const Anatomy& anatomy, const Scene& scene, const std::string& name)
{
    if (trimView(name).empty())
        return {};
    try {
        return segmentsMatching(anatomy, scene, name);
    } catch (const LoadError&) {
        return {}; // a lesson written for other data: the caller says which names it skipped
    }
}

bool answersLessonQuestion(const LessonQuestion& question, const Anatomy& anatomy, const Scene& scene, int segment)
{
    if (segment <= 0)
        return false;
    const std::vector<std::size_t> right = lessonSegments(anatomy, scene, question.answer);
    return std::find(right.begin(), right.end(), static_cast<std::size_t>(segment)) != right.end();
}

void applyLessonStep(const LessonStep& step, const LessonData& data, const Scene& base,
                     const SliceViewState& baseSlices, Scene& scene, SliceViewState* slices,
                     const std::string& sourceName, Diagnostics& diagnostics)
{
    Scene next = base;
    SliceViewState nextSlices = baseSlices;
    Diagnostics local;
    if (!step.viewJson.empty()) {
        json view = json::parse(step.viewJson); // validated when the lesson was read
        view["version"] = 1;
        applySessionJson(next, view.dump(), sourceName, local, data.anatomy, slices ? &nextSlices : nullptr);
        next.pins = base.pins; // the student's own marks, whatever a view holds
    }
    std::vector<std::string> missing;
    const auto resolve = [&](const std::string& name) {
        std::vector<std::size_t> segments;
        if (data.anatomy)
            segments = lessonSegments(*data.anatomy, next, name);
        if (segments.empty() && std::find(missing.begin(), missing.end(), name) == missing.end())
            missing.push_back(name);
        return segments;
    };
    if (step.others)
        for (std::size_t s = 1; s < next.segments.size(); ++s) // the unlabelled tissue keeps its state
            next.segments[s].visibility = *step.others;
    const auto setAll = [&](const std::vector<std::string>& names, SegmentVisibility visibility) {
        for (const std::string& name : names)
            for (const std::size_t s : resolve(name))
                next.segments[s].visibility = visibility;
    };
    setAll(step.visible, SegmentVisibility::Visible);
    setAll(step.ghosted, SegmentVisibility::Ghosted);
    setAll(step.hidden, SegmentVisibility::Hidden);
    if (!step.select.empty()) {
        const std::vector<std::size_t> chosen = resolve(step.select);
        next.highlightedSegments.clear();
        if (chosen.size() == 1) {
            next.selectedSegment = static_cast<int>(chosen.front());
        } else if (!chosen.empty()) { // a group: its members highlighted, as when chosen in the tree
            next.selectedSegment = -1;
            for (const std::size_t s : chosen)
                next.highlightedSegments.push_back(static_cast<int>(s));
        }
    }
    if (step.from)
        next.camera = standardViewCamera(*step.from, data.centreMm, data.radiusMm, next.camera.fovYDegrees);
    if (!step.frame.empty()) {
        WorldBox box;
        for (const std::string& name : step.frame)
            for (const std::size_t s : resolve(name))
                if (data.segmentBounds && s < data.segmentBounds->size() && !(*data.segmentBounds)[s].empty()) {
                    box.extend((*data.segmentBounds)[s].min);
                    box.extend((*data.segmentBounds)[s].max);
                }
        next.camera = frameBox(next.camera, box, data.aspect);
    }
    if (step.question)
        resolve(step.question->answer); // a question nobody can answer is worth a warning
    if (!missing.empty()) {
        std::string list;
        for (std::size_t i = 0; i < missing.size(); ++i)
            list += (i ? ", \"" : "\"") + missing[i] + "\"";
        local.warn(sourceName + ": " + (missing.size() == 1 ? "structure " : "structures ") + list +
                   (missing.size() == 1 ? " is" : " are") + " not in the loaded data; skipped");
    }
    next.touch();
    scene = std::move(next);
    if (slices)
        *slices = nextSlices;
    for (std::string& w : local.warnings)
        diagnostics.warn(std::move(w));
}

LessonStep recordLessonStep(const Scene& scene, const Anatomy* anatomy, const SliceViewState* slices, std::string title,
                            std::string text)
{
    json view = json::parse(writeSessionJson(scene, anatomy, slices));
    view.erase("version");
    view.erase("settings"); // the student's look, not part of the lesson
    view.erase("pins");     // the student's own marks, kept from step to step
    LessonStep step;
    step.title = std::move(title);
    step.text = std::move(text);
    step.viewJson = view.dump();
    return step;
}

} // namespace ves
