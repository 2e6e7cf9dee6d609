#include "core/quiz/Quiz.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

namespace ves {
namespace {

// Uniform integer in [0, n), n >= 1, from the 32-bit words of mt19937 by rejection (no modulo bias).
// Only mt19937's output is specified by the standard, so this keeps quizzes identical everywhere.
std::size_t uniformBelow(std::mt19937& rng, std::size_t n)
{
    constexpr std::uint64_t kRange = std::uint64_t{1} << 32;
    const std::uint64_t limit = kRange - kRange % n;
    std::uint64_t x = 0;
    do
        x = static_cast<std::uint32_t>(rng());
    while (x >= limit);
    return static_cast<std::size_t>(x % n);
}

template <typename T> void shuffleInPlace(std::vector<T>& v, std::mt19937& rng)
{
    for (std::size_t i = v.size(); i > 1; --i)
        std::swap(v[i - 1], v[uniformBelow(rng, i)]);
}

// Captions that differ only in ASCII case would read as the same answer.
std::string captionKey(const std::string& caption)
{
    std::string key = caption;
    for (char& c : key)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    return key;
}

// A described label with the chain of groups that hold it, root first.
struct LabelPlace {
    const AnatomyLabel* label = nullptr;
    std::vector<const AnatomyGroup*> groups;
};

void collectLabels(const AnatomyGroup& group, std::vector<const AnatomyGroup*>& path,
                   std::map<std::int64_t, LabelPlace>& out)
{
    path.push_back(&group);
    for (const AnatomyLabel& label : group.labels)
        out.emplace(label.id, LabelPlace{&label, path}); // the first of duplicate ids wins, as findLabel
    for (const AnatomyGroup& child : group.groups)
        collectLabels(child, path, out);
    path.pop_back();
}

std::map<std::int64_t, LabelPlace> labelPlaces(const Anatomy& anatomy)
{
    std::map<std::int64_t, LabelPlace> places;
    std::vector<const AnatomyGroup*> path;
    collectLabels(anatomy.root, path, places);
    return places;
}

// Segments a student could see and click, whatever the pixel counts say, with their captions.
struct ShownSegment {
    int segment = 0;
    std::string caption;
    const LabelPlace* place = nullptr;
};

std::vector<ShownSegment> shownSegments(const Scene& scene, const std::map<std::int64_t, LabelPlace>& places,
                                        const std::string& language)
{
    std::vector<ShownSegment> shown;
    for (std::size_t s = 1; s < scene.segments.size(); ++s) {
        const SegmentState& state = scene.segments[s];
        if (state.visibility == SegmentVisibility::Hidden)
            continue;
        const auto it = places.find(state.labelValue);
        if (it == places.end() || it->second.label->empty)
            continue;
        std::string caption = localized(it->second.label->caption, language);
        if (caption.empty())
            continue;
        shown.push_back({static_cast<int>(s), std::move(caption), &it->second});
    }
    return shown;
}

bool onScreen(int segment, const QuizOptions& options)
{
    if (options.onlySegments &&
        std::find(options.onlySegments->begin(), options.onlySegments->end(), segment) == options.onlySegments->end())
        return false; // not in the teacher's set
    if (!options.visiblePixels)
        return true;
    const auto it = options.visiblePixels->find(segment);
    return (it == options.visiblePixels->end() ? 0 : it->second) >= options.minVisiblePixels;
}

// Number of groups two labels share on their way from the root: the larger, the closer they are
// (same innermost group, then same body system, then anything in the tree).
std::size_t closeness(const LabelPlace& a, const LabelPlace& b)
{
    std::size_t n = 0;
    while (n < a.groups.size() && n < b.groups.size() && a.groups[n] == b.groups[n])
        ++n;
    return n;
}

} // namespace

std::map<int, int> countVisiblePixels(const IdImage& image)
{
    validateIdImage(image, "countVisiblePixels");
    std::map<int, int> counts;
    for (std::size_t i = 0; i < image.segmentIds.size(); ++i)
        if (image.foreground[i] != 0 && image.segmentIds[i] <= static_cast<std::uint32_t>(INT_MAX))
            ++counts[static_cast<int>(image.segmentIds[i])];
    return counts;
}

std::vector<int> quizCandidates(const Scene& scene, const Anatomy& anatomy, const QuizOptions& options)
{
    const auto places = labelPlaces(anatomy);
    std::vector<int> candidates;
    for (const ShownSegment& s : shownSegments(scene, places, options.language))
        if (onScreen(s.segment, options))
            candidates.push_back(s.segment);
    return candidates;
}

Quiz::Quiz(const Scene& scene, const Anatomy& anatomy, const QuizOptions& options)
{
    if (options.questionCount < 1 || options.questionCount > kMaxQuizQuestions)
        throw std::invalid_argument("Quiz: question count " + std::to_string(options.questionCount) + " outside 1.." +
                                    std::to_string(kMaxQuizQuestions));
    if (options.choiceCount < 2)
        throw std::invalid_argument("Quiz: " + std::to_string(options.choiceCount) +
                                    " choices per question; at least 2 are needed");
    if (!(options.sliceShare >= 0.0 && options.sliceShare <= 1.0))
        throw std::invalid_argument("Quiz: slice share " + std::to_string(options.sliceShare) + " outside 0..1");
    if (options.repeatMistakesAfter < 0)
        throw std::invalid_argument("Quiz: a mistake cannot come back " + std::to_string(options.repeatMistakesAfter) +
                                    " questions later; give 0 (never) or more");
    m_repeatAfter = options.repeatMistakesAfter;
    m_repeatRng.seed(options.seed ^ 0xa9a1du);

    const auto places = labelPlaces(anatomy);
    const std::vector<ShownSegment> shown = shownSegments(scene, places, options.language);
    std::map<int, const ShownSegment*> candidateInfo;
    for (const ShownSegment& s : shown) {
        m_captions[s.segment] = s.caption;
        if (onScreen(s.segment, options)) {
            m_candidates.push_back(s.segment);
            candidateInfo[s.segment] = &s;
        }
    }
    if (m_candidates.empty())
        return;

    std::mt19937 rng(options.seed);
    const auto count = static_cast<std::size_t>(options.questionCount);

    // Rounds of shuffled candidates: every candidate once before any repeats.
    std::vector<int> order;
    while (order.size() < count) {
        std::vector<int> round = m_candidates;
        shuffleInPlace(round, rng);
        if (order.empty() && !options.urgency.empty()) {
            // The first round: the structures most due (missed in earlier quizzes) first.
            const auto urgencyOf = [&](int segment) {
                const auto it = options.urgency.find(segment);
                return it == options.urgency.end() ? 0 : it->second;
            };
            std::stable_sort(round.begin(), round.end(), [&](int a, int b) { return urgencyOf(a) > urgencyOf(b); });
        }
        if (!order.empty() && round.size() > 1 && round.front() == order.back())
            std::swap(round.front(), round[1 + uniformBelow(rng, round.size() - 1)]);
        order.insert(order.end(), round.begin(), round.end());
    }
    order.resize(count);

    std::vector<QuestionKind> kinds(count, options.mode == QuizMode::Clicks ? QuestionKind::FindTheNamed
                                                                            : QuestionKind::NameTheHighlighted);
    if (options.mode == QuizMode::Mixed) {
        std::fill(kinds.begin() + static_cast<std::ptrdiff_t>((count + 1) / 2), kinds.end(),
                  QuestionKind::FindTheNamed);
        shuffleInPlace(kinds, rng);
    }

    const auto distractorSlots = static_cast<std::size_t>(options.choiceCount - 1);
    for (std::size_t q = 0; q < count; ++q) {
        const ShownSegment& asked = *candidateInfo.at(order[q]);
        const std::string key = captionKey(asked.caption);
        QuizQuestion question;
        question.segment = asked.segment;
        question.caption = asked.caption;
        question.kind = kinds[q];

        if (question.kind == QuestionKind::NameTheHighlighted) {
            // Random order within a closeness tier, the closest tier first, one segment per caption.
            std::vector<const ShownSegment*> pool;
            for (const auto& [segment, info] : candidateInfo)
                if (captionKey(info->caption) != key)
                    pool.push_back(info);
            shuffleInPlace(pool, rng);
            std::stable_sort(pool.begin(), pool.end(), [&](const ShownSegment* a, const ShownSegment* b) {
                return closeness(*a->place, *asked.place) > closeness(*b->place, *asked.place);
            });
            std::vector<std::pair<int, std::string>> choices{{asked.segment, asked.caption}};
            std::vector<std::string> keys{key};
            for (const ShownSegment* d : pool) {
                if (choices.size() > distractorSlots)
                    break;
                const std::string dKey = captionKey(d->caption);
                if (std::find(keys.begin(), keys.end(), dKey) != keys.end())
                    continue;
                keys.push_back(dKey);
                choices.emplace_back(d->segment, d->caption);
            }
            if (choices.size() >= 2) {
                shuffleInPlace(choices, rng);
                for (std::size_t c = 0; c < choices.size(); ++c) {
                    if (choices[c].first == asked.segment)
                        question.correctChoice = static_cast<int>(c);
                    question.choiceSegments.push_back(choices[c].first);
                    question.choices.push_back(std::move(choices[c].second));
                }
            } else {
                question.kind = QuestionKind::FindTheNamed; // a single caption cannot be a choice
            }
        }
        if (question.kind == QuestionKind::FindTheNamed)
            for (const ShownSegment& s : shown)
                if (captionKey(s.caption) == key)
                    question.acceptedSegments.push_back(s.segment);
        m_questions.push_back(std::move(question));
    }
    placeOnSlices(options);
}

void Quiz::placeOnSlices(const QuizOptions& options)
{
    if (!options.sections || options.sliceShare <= 0.0)
        return;
    const auto large = [&](const SliceSection& s) { return s.voxels > 0 && s.voxels >= options.minSectionVoxels; };
    // Questions whose structure has a section large enough in some orientation.
    std::vector<std::size_t> eligible;
    for (std::size_t q = 0; q < m_questions.size(); ++q) {
        const auto it = options.sections->find(m_questions[q].segment);
        if (it != options.sections->end() && std::any_of(it->second.begin(), it->second.end(), large))
            eligible.push_back(q);
    }
    const auto wanted = static_cast<std::size_t>(std::lround(options.sliceShare * double(m_questions.size())));
    std::mt19937 rng(options.seed ^ 0x51ce5u);
    shuffleInPlace(eligible, rng);
    eligible.resize(std::min(eligible.size(), wanted));
    std::sort(eligible.begin(), eligible.end());
    std::size_t turn = 0;
    for (const std::size_t q : eligible) {
        const std::array<SliceSection, 3>& sections = options.sections->at(m_questions[q].segment);
        // This question's turn of orientation, else the next one that shows the structure large.
        const SliceSection* chosen = nullptr;
        for (std::size_t k = 0; k < 3 && !chosen; ++k)
            if (large(sections[(turn + k) % 3]))
                chosen = &sections[(turn + k) % 3];
        m_questions[q].slice = QuizSlice{chosen->orientation, chosen->pointMm};
        turn = (turn + 1) % 3;
    }
}

const QuizQuestion* Quiz::current() const
{
    return finished() ? nullptr : &m_questions[m_answers.size()];
}

bool Quiz::answerChoice(int choiceIndex)
{
    const QuizQuestion* q = current();
    if (!q || q->kind != QuestionKind::NameTheHighlighted)
        return false;
    if (choiceIndex < 0 || static_cast<std::size_t>(choiceIndex) >= q->choices.size())
        throw std::out_of_range("Quiz::answerChoice: choice " + std::to_string(choiceIndex) + " of " +
                                std::to_string(q->choices.size()));
    const auto c = static_cast<std::size_t>(choiceIndex);
    QuizAnswer answer;
    answer.correct = choiceIndex == q->correctChoice;
    answer.givenChoice = choiceIndex;
    answer.givenSegment = q->choiceSegments[c];
    answer.givenCaption = q->choices[c];
    record(std::move(answer));
    return m_answers.back().correct;
}

bool Quiz::answerSegment(int segment)
{
    const QuizQuestion* q = current();
    if (!q || q->kind != QuestionKind::FindTheNamed)
        return false;
    QuizAnswer answer;
    answer.givenCaption = captionOf(segment);
    answer.givenSegment = answer.givenCaption.empty() ? -1 : segment;
    answer.correct = std::binary_search(q->acceptedSegments.begin(), q->acceptedSegments.end(), segment);
    record(std::move(answer));
    return m_answers.back().correct;
}

bool Quiz::skip()
{
    if (finished())
        return false;
    QuizAnswer answer;
    answer.skipped = true;
    record(std::move(answer));
    return false;
}

void Quiz::record(QuizAnswer answer)
{
    answer.question = currentIndex();
    m_correct += answer.correct ? 1 : 0;
    const bool missed = !answer.correct;
    m_answers.push_back(std::move(answer));
    if (missed)
        scheduleRepeat(static_cast<std::size_t>(m_answers.back().question));
}

void Quiz::scheduleRepeat(std::size_t missed)
{
    if (m_repeatAfter <= 0)
        return;
    const std::size_t at = missed + static_cast<std::size_t>(m_repeatAfter);
    if (at >= m_questions.size())
        return;
    QuizQuestion again = m_questions[missed];
    if (again.kind == QuestionKind::NameTheHighlighted) {
        // The same choices in another order, so that the answer is not where it was.
        std::vector<std::size_t> order(again.choices.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        shuffleInPlace(order, m_repeatRng);
        QuizQuestion shuffled = again;
        for (std::size_t i = 0; i < order.size(); ++i) {
            shuffled.choices[i] = again.choices[order[i]];
            shuffled.choiceSegments[i] = again.choiceSegments[order[i]];
            if (static_cast<int>(order[i]) == again.correctChoice)
                shuffled.correctChoice = static_cast<int>(i);
        }
        again = std::move(shuffled);
    }
    m_questions[at] = std::move(again);
}

double Quiz::score() const
{
    return m_answers.empty() ? 0.0 : static_cast<double>(m_correct) / static_cast<double>(m_answers.size());
}

std::vector<QuizMistake> Quiz::mistakes() const
{
    std::vector<QuizMistake> out;
    for (const QuizAnswer& a : m_answers) {
        if (a.correct)
            continue;
        const QuizQuestion& q = m_questions[static_cast<std::size_t>(a.question)];
        out.push_back({a.question, q.kind, q.segment, q.caption, a.givenSegment, a.givenCaption, a.skipped});
    }
    return out;
}

std::string Quiz::captionOf(int segment) const
{
    const auto it = m_captions.find(segment);
    return it == m_captions.end() ? std::string() : it->second;
}

} // namespace ves
