#pragma once
// Lessons (issue 17, item 3): a lesson is a file of steps that a student plays in the Lessons dock
// or that vesalius-render renders one at a time. A step holds a text (structure names in [[...]]
// become links), the view to show (camera, structure states, selection, lens, cuts, slices: the
// session format of core/io/SessionFile.hpp, and shorthands for hand-written lessons) and an
// optional question answered by clicking a structure. Format: docs/LESSON_FORMAT.md. Plain data and
// JSON, no Qt; applying a step to a scene is core/lesson/LessonPlayback.hpp.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Error.hpp"
#include "core/model/Camera.hpp"
#include "core/model/Scene.hpp"

namespace ves {

inline constexpr int kLessonFormatVersion = 1;
// A lesson of a few dozen steps with recorded views is a few hundred KiB; beyond these limits a
// file is not a lesson (and cannot exhaust memory).
inline constexpr std::size_t kMaxLessonSteps = 500;
inline constexpr std::uintmax_t kMaxLessonFileBytes = std::uintmax_t(16) << 20;

// "Click the organ that stores bile." answered by a click on `answer` (a structure or group name,
// matched like the step's names). `explanation` is shown after the answer, right or wrong.
struct LessonQuestion {
    std::string ask;
    std::string answer;
    std::string explanation;
    bool operator==(const LessonQuestion&) const = default;
};

struct LessonStep {
    std::string title; // optional heading
    std::string text;  // what the student reads; [[Name]] or [[Name|shown text]] link to structures
    // The recorded view: a session JSON object (without "version"), applied first. Empty: none.
    std::string viewJson;
    // Shorthands, applied after the view in this order. Names are structure captions, synonyms or
    // group names of the loaded data (segmentsMatching); names the data lacks are warned about.
    std::optional<SegmentVisibility> others; // every structure the lists below do not name
    std::vector<std::string> visible, ghosted, hidden;
    std::string select;               // selected structure, "" to leave the selection
    std::optional<StandardView> from; // camera direction (standard view of the whole data set)
    std::vector<std::string> frame;   // camera framing these structures, from the current direction
    std::optional<LessonQuestion> question;
    bool operator==(const LessonStep&) const = default;
};

struct Lesson {
    std::string id;    // lower-case letters, digits and '-'; unique among the lessons offered
    std::string title; // "The organs of the upper abdomen"
    std::string summary;
    std::vector<LessonStep> steps; // at least one
    bool operator==(const Lesson&) const = default;
};

// Reads a lesson. Throws LoadError naming `sourceName` and the key ("steps[2].visible[0] must be a
// string") for anything malformed, including a step view that is not a valid session object; unknown
// keys are warned about. Nothing of a bad file is returned.
Lesson readLessonJson(std::string_view json, const std::string& sourceName, Diagnostics& diagnostics);
std::string writeLessonJson(const Lesson& lesson);
// Also rejects files above kMaxLessonFileBytes before reading them.
Lesson loadLessonFile(const std::filesystem::path& path, Diagnostics& diagnostics);
// Atomic: a failed save leaves an existing file as it was.
void saveLessonFile(const Lesson& lesson, const std::filesystem::path& path);

// The lessons built into the programs (anatomy/lessons/, written for the embedded phantom), in
// the order they are offered.
const std::vector<Lesson>& builtInLessons();
// The lesson with this id among `lessons`, or nullptr.
const Lesson* findLesson(const std::vector<Lesson>& lessons, std::string_view id);
// Whether `id` is a valid lesson id (1-64 characters of a-z, 0-9 and '-').
bool validLessonId(std::string_view id);
// A lesson id made from a title ("The urinary system" -> "the-urinary-system"), never empty.
std::string lessonIdFromTitle(std::string_view title);

// A step's text cut into plain runs and links: [[Liver]] links "Liver" and shows "Liver";
// [[Gallbladder|the gallbladder]] links "Gallbladder" and shows "the gallbladder". Unclosed or
// empty brackets stay plain text.
struct LessonTextPart {
    std::string text;   // what is shown
    std::string target; // the structure linked, "" for plain text
    bool operator==(const LessonTextPart&) const = default;
};
std::vector<LessonTextPart> parseLessonText(std::string_view text);
// The text as read without markup.
std::string plainLessonText(std::string_view text);

} // namespace ves
