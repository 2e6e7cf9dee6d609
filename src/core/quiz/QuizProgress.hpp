#pragma once
// Spaced repetition across quizzes (issue 17, item 6): a Leitner box per structure, kept between
// runs (the window stores it in its settings, as JSON). A structure answered right moves up a box
// (at most kProgressBoxes), one answered wrongly or skipped goes back to box 1. A structure in box
// b is due again once 2^(b-1) - 1 quizzes have passed since it was last asked: box 1 in every
// quiz, box 2 every other one, box 5 after fifteen. The next quiz asks the due structures first,
// the most struggled-with first (QuizOptions::urgency), then the new ones, then those not due.
// Structures are kept by their default caption, lower case, so progress made on the phantom
// carries over to a CT with the same structures. Plain data and JSON, no Qt.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "core/Error.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"

namespace ves {

inline constexpr int kProgressBoxes = 5;
inline constexpr std::size_t kMaxProgressStructures = 100000;

struct StructureProgress {
    int box = 1;               // 1 .. kProgressBoxes
    int right = 0, wrong = 0;  // answers so far
    std::int64_t lastQuiz = 0; // the quiz (QuizProgress::quizzes) it was last asked in
    bool operator==(const StructureProgress&) const = default;
};

class QuizProgress {
public:
    QuizProgress() = default;
    // Progress as read back (readQuizProgressJson): every lastQuiz at most `quizzes`.
    QuizProgress(std::int64_t quizzes, std::map<std::string, StructureProgress> structures)
        : m_quizzes(quizzes), m_structures(std::move(structures))
    {
    }
    // A quiz begins: the answers recorded from now on belong to it.
    void beginQuiz() { ++m_quizzes; }
    std::int64_t quizzes() const { return m_quizzes; }
    // One answer about the structure `key` (progressKey).
    void record(const std::string& key, bool correct);
    const StructureProgress* find(const std::string& key) const;
    const std::map<std::string, StructureProgress>& structures() const { return m_structures; }
    bool empty() const { return m_structures.empty(); }
    // Whether a structure with this progress is due in the next quiz.
    bool due(const StructureProgress& p) const;
    // How many structures are due in the next quiz.
    int dueCount() const;
    bool operator==(const QuizProgress&) const = default;

private:
    std::int64_t m_quizzes = 0;
    std::map<std::string, StructureProgress> m_structures;
};

// The key a segment's progress is kept under: its default caption in lower case ("" for segment
// 0, segments out of range and structures the anatomy does not name).
std::string progressKey(const Scene& scene, const Anatomy& anatomy, int segment);
// QuizOptions::urgency for the structures of `scene`: due ones kProgressBoxes + 1 - box (box 1,
// missed last time, the most urgent), new ones 0, those not yet due -box (the best known last).
std::map<int, int> quizUrgency(const QuizProgress& progress, const Scene& scene, const Anatomy& anatomy);

std::string writeQuizProgressJson(const QuizProgress& progress);
// Throws LoadError naming `sourceName` and the key for anything malformed.
QuizProgress readQuizProgressJson(std::string_view json, const std::string& sourceName);

} // namespace ves
