#pragma once
// Question sets (issue 17, item 6): a file a teacher writes naming the structures a quiz asks
// about and, optionally, what it asks (names, clicks or both), where (the 3D view, slices or both)
// and how many questions; opened from the Quiz dock. Format: docs/LESSON_FORMAT.md, "Question
// sets". Plain data and JSON, no Qt.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Error.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"
#include "core/quiz/Quiz.hpp"

namespace ves {

inline constexpr std::uintmax_t kMaxQuestionSetFileBytes = std::uintmax_t(1) << 20;
inline constexpr std::size_t kMaxQuestionSetStructures = 10000;

enum class QuizPlace { View3d, Slices, Both };
std::string toString(QuizPlace place); // "3d", "slices", "both"

struct QuestionSet {
    std::string title;
    std::vector<std::string> structures; // captions, synonyms or group names (segmentsMatching)
    std::optional<QuizMode> mode;        // "ask": names, clicks, mixed
    std::optional<QuizPlace> where;      // "where": 3d, slices, both
    std::optional<int> questionCount;    // "questions": 1 .. kMaxQuizQuestions
    bool operator==(const QuestionSet&) const = default;
};

// Throws LoadError naming `sourceName` and the key; unknown keys are warned about.
QuestionSet readQuestionSetJson(std::string_view json, const std::string& sourceName, Diagnostics& diagnostics);
std::string writeQuestionSetJson(const QuestionSet& set);
QuestionSet loadQuestionSetFile(const std::filesystem::path& path, Diagnostics& diagnostics);

// The segments of `scene` the set names, in increasing order, each once; the names the data lacks
// go to `missing` (in the set's order).
std::vector<int> questionSetSegments(const QuestionSet& set, const Anatomy& anatomy, const Scene& scene,
                                     std::vector<std::string>& missing);

} // namespace ves
