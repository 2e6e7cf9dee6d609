#pragma once
// Quiz mode (feature I9): the app highlights a structure and asks for its name among a few
// captions of the tree (NameTheHighlighted), or names one and asks for a click on it, checked with
// the ID map (FindTheNamed); a running score and a review of the mistakes. A question is asked in
// the 3D view or, given the structures' sections, on a slice through the structure (issue 16).
//
// A Quiz is a snapshot: it copies the captions it needs when it is made, so the scene and the
// anatomy may change (or die) while it runs. All questions are drawn up front from the seed; the
// random walk uses only std::mt19937's specified output (no std::shuffle, no distributions), so a
// seed gives the same quiz with every standard library.
//
// Segments are dense segment indices of the Scene (as the ID map and SceneCanvas::segmentClicked
// use them); captions are in the quiz language, falling back to the default caption as
// `localized` does.
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/labels/IdImage.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"
#include "core/slice/SliceSections.hpp"

namespace ves {

enum class QuestionKind { NameTheHighlighted, FindTheNamed };
enum class QuizMode { Names, Clicks, Mixed };

inline constexpr int kMaxQuizQuestions = 1000;

struct QuizOptions {
    // A preference: a question that cannot be asked by name (no second distinct caption among the
    // candidates) is asked as a click. Mixed asks half of each (rounded towards names), shuffled.
    QuizMode mode = QuizMode::Mixed;
    int questionCount = 10; // 1 .. kMaxQuizQuestions
    int choiceCount = 4;    // K >= 2: choices of a NameTheHighlighted question, fewer when captions run out
    std::uint32_t seed = 0; // same seed, same inputs: same quiz
    std::string language;   // caption language; "" = default
    // Pixels per segment in the current view (see countVisiblePixels). When given, only segments
    // with at least minVisiblePixels of them are asked about, so questions match what the student
    // sees; absent means every segment that is not hidden counts.
    std::optional<std::map<int, int>> visiblePixels;
    int minVisiblePixels = 1;
    // Questions on slices: given the candidates' largest sections (largestSections), about
    // sliceShare of the questions (rounded to the nearest count, in [0, 1]) are asked on a slice
    // instead of the 3D view, at shuffled places, each on a section of at least minSectionVoxels
    // label voxels (questions about smaller structures stay in 3D). The orientations take turns
    // (axial, coronal, sagittal) where the structure's section in that orientation is large enough.
    // Slice questions are drawn after everything else, from a generator of their own: the 3D
    // questions of a seed are the same with or without them.
    std::optional<std::map<int, std::array<SliceSection, 3>>> sections;
    double sliceShare = 0.0;
    std::size_t minSectionVoxels = 40;
    // Spaced repetition within a quiz: a question answered wrongly (or skipped) comes back this
    // many questions later, in place of the one planned there (the same structure, kind and
    // place, the choices in another order); not when the quiz ends before. 0: never (the default).
    int repeatMistakesAfter = 0;
    // A teacher's question set (core/quiz/QuestionSet.hpp): only these segments are asked about
    // (still only when shown and, with visiblePixels, on screen). Absent: every segment.
    std::optional<std::vector<int>> onlySegments;
    // Spaced repetition across quizzes (core/quiz/QuizProgress.hpp): how urgently each segment is
    // due, higher first. The first round of questions takes the candidates in shuffled order,
    // then stably by this (segments not in the map count 0), so structures missed before come
    // first; later rounds are shuffled as usual.
    std::map<int, int> urgency;
};

// A question asked on a slice: the slice of `orientation` through `pointMm` (the crosshair point).
struct QuizSlice {
    SliceOrientation orientation = SliceOrientation::Axial;
    glm::dvec3 pointMm{0.0};
};

// Foreground pixels per segment id of an ID image (unlabelled tissue included, under its id;
// background pixels are not counted; ids above INT_MAX are skipped). Validates the image
// (std::invalid_argument as validateIdImage).
std::map<int, int> countVisiblePixels(const IdImage& image);

// Segments a quiz may ask about, in increasing order: not segment 0 (unlabelled tissue), described
// by the anatomy with a non-empty caption and not `empty` (absent from the label map), not hidden
// (ghosted counts as shown), when options.visiblePixels is given visible on screen, and when
// options.onlySegments is given one of them.
std::vector<int> quizCandidates(const Scene& scene, const Anatomy& anatomy, const QuizOptions& options);

struct QuizQuestion {
    QuestionKind kind = QuestionKind::FindTheNamed;
    int segment = -1;    // the structure asked about
    std::string caption; // its caption in the quiz language
    // NameTheHighlighted: 2..K choices with pairwise distinct captions (compared ignoring ASCII
    // case), the correct one exactly once at correctChoice; choiceSegments[i] is the segment whose
    // caption choices[i] is. Empty for FindTheNamed.
    std::vector<std::string> choices;
    std::vector<int> choiceSegments;
    int correctChoice = -1;
    // FindTheNamed: the segments a click may hit to be right, in increasing order: `segment` and
    // every other shown segment (not hidden, present, described) with the same caption, candidate
    // or not: the name alone cannot tell them apart.
    std::vector<int> acceptedSegments;
    // Where it is asked: on this slice (a highlight is an outline there, a click is in it), or in
    // the 3D view when empty.
    std::optional<QuizSlice> slice;
};

struct QuizAnswer {
    int question = -1; // index into questions()
    bool correct = false;
    int givenChoice = -1;     // NameTheHighlighted: the choice picked; -1 when skipped
    int givenSegment = -1;    // the segment the student named or clicked; -1 for nothing
    std::string givenCaption; // caption of givenSegment; empty when nothing (or it has no caption)
    bool skipped = false;     // given up through skip()
    bool nothing() const { return givenSegment < 0; }
};

// One wrong answer, for the review at the end.
struct QuizMistake {
    int question = -1;
    QuestionKind kind = QuestionKind::FindTheNamed;
    int correctSegment = -1;
    std::string correctCaption;
    int givenSegment = -1;    // -1: the click hit no structure, or the question was skipped
    std::string givenCaption; // empty when givenSegment is -1; the UI shows "nothing" then
    bool skipped = false;
};

class Quiz {
public:
    // Draws the questions. Candidates are used in a shuffled round, and a segment is asked again
    // only after every candidate was asked once (a new shuffled round, never the same segment twice
    // in a row when there are two or more), so a quiz always has options.questionCount questions.
    // With no candidate at all the quiz is empty: no questions, finished() from the start.
    // Throws std::invalid_argument for questionCount outside 1..kMaxQuizQuestions, choiceCount < 2,
    // a sliceShare outside [0, 1] (NaN included), or a negative repeatMistakesAfter.
    Quiz(const Scene& scene, const Anatomy& anatomy, const QuizOptions& options);

    bool empty() const { return m_questions.empty(); }
    bool finished() const { return m_answers.size() >= m_questions.size(); }
    int questionCount() const { return static_cast<int>(m_questions.size()); }
    const std::vector<QuizQuestion>& questions() const { return m_questions; }
    const std::vector<int>& candidates() const { return m_candidates; }
    // Index of the question being asked (== questionCount() once finished).
    int currentIndex() const { return static_cast<int>(m_answers.size()); }
    // The question being asked; nullptr once finished.
    const QuizQuestion* current() const;

    // Answers the current question and moves on to the next; returns whether it was right.
    // Returns false and records nothing when the quiz is finished or the current question is of the
    // other kind. answerChoice throws std::out_of_range (recording nothing) for an index outside
    // the current question's choices. answerSegment takes any value: a segment without a caption
    // (captionOf empty: -1, background, unlabelled tissue, ...) is a click on nothing, a wrong answer.
    bool answerChoice(int choiceIndex);
    bool answerSegment(int segment);
    // Gives up on the current question of either kind: a wrong answer with nothing given.
    // False (nothing recorded) once finished.
    bool skip();

    int answeredCount() const { return static_cast<int>(m_answers.size()); }
    int correctCount() const { return m_correct; }
    // correct / answered; 0 before the first answer.
    double score() const;
    const std::vector<QuizAnswer>& answers() const { return m_answers; }
    const QuizAnswer* lastAnswer() const { return m_answers.empty() ? nullptr : &m_answers.back(); }
    // The wrong answers so far, in the order they were given.
    std::vector<QuizMistake> mistakes() const;

    // Caption of a segment in the quiz language; empty for segment 0, hidden segments and segments
    // the anatomy does not describe (or describes as empty).
    std::string captionOf(int segment) const;

private:
    void record(QuizAnswer answer);
    void placeOnSlices(const QuizOptions& options);
    // The question `missed` asked again later (repeatMistakesAfter).
    void scheduleRepeat(std::size_t missed);

    std::vector<int> m_candidates;
    std::map<int, std::string> m_captions; // candidates only
    std::vector<QuizQuestion> m_questions;
    std::vector<QuizAnswer> m_answers;
    int m_correct = 0;
    int m_repeatAfter = 0;
    std::mt19937 m_repeatRng; // the repeats' choice order
};

} // namespace ves
