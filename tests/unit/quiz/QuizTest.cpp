// Quiz mode (I9): question drawing, choices and distractors, determinism, bookkeeping and the
// hard cases (few or no candidates, duplicate captions, missing translations, misuse of the API).
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "core/phantom/Phantom.hpp"
#include "core/quiz/Quiz.hpp"
#include "core/slice/SliceViewState.hpp"

using namespace ves;

namespace {

// Three body systems; Skeletal holds a nested group. Segment s + 1 has label value kValues[s].
const char* kAnatomyXml = R"(<group><name>Body</name>
  <group><name>Digestive</name>
    <label><id>10</id><caption>Liver</caption><caption lang="la">Hepar</caption></label>
    <label><id>11</id><caption>Stomach</caption><caption lang="la">Gaster</caption></label>
    <label><id>12</id><caption>Spleen</caption></label>
    <label><id>13</id><caption>Pancreas</caption><caption lang="la"></caption></label>
  </group>
  <group><name>Skeletal</name>
    <label><id>20</id><caption>Femur</caption></label>
    <group><name>Ribs</name>
      <label><id>21</id><caption>Rib</caption></label>
      <label><id>22</id><caption>rib</caption></label>
    </group>
  </group>
  <group><name>Urinary</name>
    <label><id>30</id><caption>Kidney</caption></label>
    <label><id>31</id><caption>Bladder</caption></label>
  </group>
</group>)";
const std::vector<std::int64_t> kValues = {10, 11, 12, 13, 20, 21, 22, 30, 31};
constexpr int kLiver = 1, kStomach = 2, kSpleen = 3, kPancreas = 4, kFemur = 5, kRibA = 6, kRibB = 7, kKidney = 8,
              kBladder = 9;
const std::set<int> kDigestive = {kLiver, kStomach, kSpleen, kPancreas};

Anatomy testAnatomy()
{
    return parseAnatomyXml(kAnatomyXml, "quiz.xml");
}

Scene sceneFor(const std::vector<std::int64_t>& values)
{
    Scene scene;
    scene.segmented = true;
    scene.segments.resize(values.size() + 1);
    scene.segments[0].visibility = SegmentVisibility::Ghosted;
    for (std::size_t s = 0; s < values.size(); ++s)
        scene.segments[s + 1].labelValue = values[s];
    return scene;
}

// Shows only the given segments.
void showOnly(Scene& scene, const std::set<int>& shown)
{
    for (std::size_t s = 1; s < scene.segments.size(); ++s)
        scene.segments[s].visibility =
            shown.count(static_cast<int>(s)) ? SegmentVisibility::Visible : SegmentVisibility::Hidden;
}

QuizOptions options(QuizMode mode, int questions, std::uint32_t seed = 1)
{
    QuizOptions o;
    o.mode = mode;
    o.questionCount = questions;
    o.seed = seed;
    return o;
}

void expectValidChoices(const QuizQuestion& q)
{
    ASSERT_EQ(q.kind, QuestionKind::NameTheHighlighted);
    ASSERT_EQ(q.choices.size(), q.choiceSegments.size());
    ASSERT_GE(q.choices.size(), 2u);
    ASSERT_GE(q.correctChoice, 0);
    ASSERT_LT(q.correctChoice, static_cast<int>(q.choices.size()));
    EXPECT_EQ(q.choices[static_cast<std::size_t>(q.correctChoice)], q.caption);
    EXPECT_EQ(q.choiceSegments[static_cast<std::size_t>(q.correctChoice)], q.segment);
    EXPECT_EQ(std::count(q.choiceSegments.begin(), q.choiceSegments.end(), q.segment), 1);
    std::set<std::string> lowered;
    for (std::string c : q.choices) {
        std::transform(c.begin(), c.end(), c.begin(), [](unsigned char ch) { return std::tolower(ch); });
        lowered.insert(c);
    }
    EXPECT_EQ(lowered.size(), q.choices.size()) << "captions repeat among the choices";
}

} // namespace

TEST(Quiz, CandidatesAreShownDescribedPresentAndOnScreen)
{
    Anatomy anatomy = testAnatomy();
    // Bladder is described but absent from the label map; label value 99 is not described.
    anatomy.findLabel(31)->empty = true;
    Scene scene = sceneFor({10, 11, 12, 13, 20, 21, 22, 30, 31, 99});
    scene.segments[kStomach].visibility = SegmentVisibility::Hidden;
    scene.segments[kSpleen].visibility = SegmentVisibility::Ghosted; // still shown
    QuizOptions o;
    EXPECT_EQ(quizCandidates(scene, anatomy, o),
              (std::vector<int>{kLiver, kSpleen, kPancreas, kFemur, kRibA, kRibB, kKidney}));

    o.visiblePixels = std::map<int, int>{{0, 5000}, {kLiver, 40}, {kSpleen, 3}, {kStomach, 80}, {kKidney, 10}};
    o.minVisiblePixels = 10;
    EXPECT_EQ(quizCandidates(scene, anatomy, o), (std::vector<int>{kLiver, kKidney}));
    const Quiz quiz(scene, anatomy, [&] {
        QuizOptions q = o;
        q.questionCount = 6;
        return q;
    }());
    EXPECT_EQ(quiz.candidates(), (std::vector<int>{kLiver, kKidney}));
    for (const QuizQuestion& q : quiz.questions())
        EXPECT_TRUE(q.segment == kLiver || q.segment == kKidney);
}

TEST(Quiz, CountsVisiblePixelsOfTheForegroundOnly)
{
    IdImage image;
    image.width = 3;
    image.height = 2;
    image.segmentIds = {4, 4, 7, 0, 4, 0xFFFFFFFFu};
    image.foreground = {1, 0, 1, 1, 255, 1};
    EXPECT_EQ(countVisiblePixels(image), (std::map<int, int>{{0, 1}, {4, 2}, {7, 1}}));

    EXPECT_TRUE(countVisiblePixels(IdImage{}).empty());
    image.foreground.pop_back();
    EXPECT_THROW(countVisiblePixels(image), std::invalid_argument);
}

TEST(Quiz, ChoicesHoldTheRightAnswerOnceAmongDistinctCaptions)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    for (std::uint32_t seed = 0; seed < 30; ++seed) {
        const Quiz quiz(scene, anatomy, options(QuizMode::Names, 12, seed));
        ASSERT_EQ(quiz.questionCount(), 12);
        for (const QuizQuestion& q : quiz.questions()) {
            expectValidChoices(q);
            EXPECT_EQ(q.choices.size(), 4u);
            for (std::size_t c = 0; c < q.choices.size(); ++c)
                EXPECT_EQ(quiz.captionOf(q.choiceSegments[c]), q.choices[c]);
        }
    }
}

TEST(Quiz, DistractorsComeFromTheSameSystemFirst)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    bool sawKidney = false, sawRib = false;
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
        const Quiz quiz(scene, anatomy, options(QuizMode::Names, 9, seed));
        for (const QuizQuestion& q : quiz.questions()) {
            const std::set<int> chosen(q.choiceSegments.begin(), q.choiceSegments.end());
            if (kDigestive.count(q.segment)) { // four digestive organs: all three distractors are digestive
                EXPECT_EQ(chosen, kDigestive);
            }
            if (q.segment == kKidney) { // the only other urinary organ, then two from elsewhere
                sawKidney = true;
                EXPECT_TRUE(chosen.count(kBladder));
            }
            if (q.segment == kRibA || q.segment == kRibB) { // same innermost group has only "rib": then Femur
                sawRib = true;
                EXPECT_TRUE(chosen.count(kFemur));
                EXPECT_FALSE(chosen.count(kRibA) && chosen.count(kRibB));
            }
        }
    }
    EXPECT_TRUE(sawKidney);
    EXPECT_TRUE(sawRib);
}

TEST(Quiz, SameSeedSameQuizOtherSeedsDiffer)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    auto signature = [&](std::uint32_t seed) {
        const Quiz quiz(scene, anatomy, options(QuizMode::Mixed, 15, seed));
        std::vector<std::string> s;
        for (const QuizQuestion& q : quiz.questions()) {
            s.push_back(std::to_string(static_cast<int>(q.kind)) + ":" + std::to_string(q.segment));
            for (const std::string& c : q.choices)
                s.push_back(c);
        }
        return s;
    };
    EXPECT_EQ(signature(7), signature(7));
    std::set<std::vector<std::string>> distinct;
    for (std::uint32_t seed = 0; seed < 5; ++seed)
        distinct.insert(signature(seed));
    EXPECT_GE(distinct.size(), 4u);
    // Pinned: the random walk uses only mt19937's specified output, so this holds on every platform.
    const Quiz quiz(scene, anatomy, options(QuizMode::Mixed, 3, 42));
    ASSERT_EQ(quiz.questionCount(), 3);
    EXPECT_EQ(quiz.questions()[0].kind, QuestionKind::NameTheHighlighted);
    EXPECT_EQ(quiz.questions()[0].segment, kSpleen);
    EXPECT_EQ(quiz.questions()[0].choices, (std::vector<std::string>{"Liver", "Stomach", "Spleen", "Pancreas"}));
    EXPECT_EQ(quiz.questions()[1].kind, QuestionKind::FindTheNamed);
    EXPECT_EQ(quiz.questions()[1].segment, kLiver);
    EXPECT_EQ(quiz.questions()[2].segment, kRibA);
    EXPECT_EQ(quiz.questions()[2].choices, (std::vector<std::string>{"Liver", "Bladder", "Rib", "Femur"}));
}

TEST(Quiz, MixedModeAsksHalfOfEach)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    const Quiz quiz(scene, anatomy, options(QuizMode::Mixed, 9, 3));
    const auto names = std::count_if(quiz.questions().begin(), quiz.questions().end(),
                                     [](const QuizQuestion& q) { return q.kind == QuestionKind::NameTheHighlighted; });
    EXPECT_EQ(names, 5);
    const Quiz clicks(scene, anatomy, options(QuizMode::Clicks, 9, 3));
    for (const QuizQuestion& q : clicks.questions()) {
        EXPECT_EQ(q.kind, QuestionKind::FindTheNamed);
        EXPECT_TRUE(q.choices.empty());
        EXPECT_TRUE(std::binary_search(q.acceptedSegments.begin(), q.acceptedSegments.end(), q.segment));
    }
}

TEST(Quiz, KeepsScoreAndListsTheMistakes)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    Quiz names(scene, anatomy, options(QuizMode::Names, 3, 5));
    EXPECT_EQ(names.score(), 0.0);
    EXPECT_TRUE(names.answerChoice(names.current()->correctChoice));
    const QuizQuestion second = *names.current();
    const int wrong = (second.correctChoice + 1) % static_cast<int>(second.choices.size());
    EXPECT_FALSE(names.answerChoice(wrong));
    EXPECT_FALSE(names.finished());
    EXPECT_EQ(names.currentIndex(), 2);
    EXPECT_TRUE(names.answerChoice(names.current()->correctChoice));
    EXPECT_TRUE(names.finished());
    EXPECT_EQ(names.current(), nullptr);
    EXPECT_EQ(names.answeredCount(), 3);
    EXPECT_EQ(names.correctCount(), 2);
    EXPECT_DOUBLE_EQ(names.score(), 2.0 / 3.0);
    const std::vector<QuizMistake> m = names.mistakes();
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].question, 1);
    EXPECT_EQ(m[0].kind, QuestionKind::NameTheHighlighted);
    EXPECT_EQ(m[0].correctSegment, second.segment);
    EXPECT_EQ(m[0].correctCaption, second.caption);
    EXPECT_EQ(m[0].givenSegment, second.choiceSegments[static_cast<std::size_t>(wrong)]);
    EXPECT_EQ(m[0].givenCaption, second.choices[static_cast<std::size_t>(wrong)]);

    Quiz clicks(scene, anatomy, options(QuizMode::Clicks, 4, 5));
    const int asked0 = clicks.current()->segment;
    EXPECT_FALSE(clicks.answerSegment(-1)); // background
    const int asked1 = clicks.current()->segment;
    EXPECT_FALSE(clicks.answerSegment(0)); // unlabelled tissue
    const int asked2 = clicks.current()->segment;
    const int other = asked2 == kLiver ? kKidney : kLiver;
    EXPECT_FALSE(clicks.answerSegment(other));
    EXPECT_TRUE(clicks.answerSegment(clicks.current()->segment));
    EXPECT_EQ(clicks.correctCount(), 1);
    EXPECT_DOUBLE_EQ(clicks.score(), 0.25);
    const std::vector<QuizMistake> cm = clicks.mistakes();
    ASSERT_EQ(cm.size(), 3u);
    EXPECT_EQ(cm[0].correctSegment, asked0);
    EXPECT_EQ(cm[0].givenSegment, -1);
    EXPECT_EQ(cm[0].givenCaption, "");
    EXPECT_EQ(cm[1].correctSegment, asked1);
    EXPECT_EQ(cm[1].givenSegment, -1);
    EXPECT_EQ(cm[2].correctSegment, asked2);
    EXPECT_EQ(cm[2].correctCaption, clicks.captionOf(asked2));
    EXPECT_EQ(cm[2].givenSegment, other);
    EXPECT_EQ(cm[2].givenCaption, other == kLiver ? "Liver" : "Kidney");
    EXPECT_TRUE(clicks.answers()[0].nothing());
    EXPECT_FALSE(cm[0].skipped);
}

TEST(Quiz, SkippingIsAWrongAnswerWithNothingGiven)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    Quiz quiz(scene, anatomy, options(QuizMode::Mixed, 2, 9));
    EXPECT_FALSE(quiz.skip());
    EXPECT_FALSE(quiz.skip());
    EXPECT_TRUE(quiz.finished());
    EXPECT_FALSE(quiz.skip());
    EXPECT_EQ(quiz.answeredCount(), 2);
    ASSERT_EQ(quiz.mistakes().size(), 2u);
    EXPECT_EQ(quiz.mistakes()[0].givenSegment, -1);
    EXPECT_TRUE(quiz.mistakes()[0].skipped);
    EXPECT_EQ(quiz.answers()[0].givenChoice, -1);
}

TEST(Quiz, EveryCandidateIsAskedBeforeAnyRepeats)
{
    const Anatomy anatomy = testAnatomy();
    Scene scene = sceneFor(kValues);
    showOnly(scene, {kLiver, kFemur, kKidney});
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
        const Quiz quiz(scene, anatomy, options(QuizMode::Mixed, 8, seed));
        ASSERT_EQ(quiz.questionCount(), 8); // not shortened
        std::vector<int> asked;
        for (const QuizQuestion& q : quiz.questions())
            asked.push_back(q.segment);
        for (std::size_t round = 0; round + 3 <= asked.size(); round += 3)
            EXPECT_EQ(std::set<int>(asked.begin() + static_cast<std::ptrdiff_t>(round),
                                    asked.begin() + static_cast<std::ptrdiff_t>(round + 3)),
                      (std::set<int>{kLiver, kFemur, kKidney}));
        for (std::size_t i = 1; i < asked.size(); ++i)
            EXPECT_NE(asked[i], asked[i - 1]) << "seed " << seed << " asks segment " << asked[i] << " twice in a row";
    }
}

TEST(Quiz, FewerCaptionsThanChoicesGiveFewerChoices)
{
    const Anatomy anatomy = testAnatomy();
    Scene scene = sceneFor(kValues);
    showOnly(scene, {kLiver, kFemur, kKidney});
    const Quiz threeShown(scene, anatomy, options(QuizMode::Names, 6));
    for (const QuizQuestion& q : threeShown.questions()) {
        expectValidChoices(q);
        EXPECT_EQ(q.choices.size(), 3u);
    }
    showOnly(scene, {kLiver, kKidney});
    const Quiz twoShown(scene, anatomy, options(QuizMode::Names, 4));
    for (const QuizQuestion& q : twoShown.questions()) {
        expectValidChoices(q);
        EXPECT_EQ(q.choices.size(), 2u);
    }
    // Two shown, but both are the same caption: no second name to choose from, so clicks.
    showOnly(scene, {kRibA, kRibB});
    const Quiz twoRibs(scene, anatomy, options(QuizMode::Names, 4));
    for (const QuizQuestion& q : twoRibs.questions())
        EXPECT_EQ(q.kind, QuestionKind::FindTheNamed);
}

TEST(Quiz, OneCandidateAsksOnlyClicks)
{
    const Anatomy anatomy = testAnatomy();
    Scene scene = sceneFor(kValues);
    showOnly(scene, {kSpleen});
    Quiz quiz(scene, anatomy, options(QuizMode::Names, 3));
    ASSERT_EQ(quiz.questionCount(), 3);
    for (const QuizQuestion& q : quiz.questions()) {
        EXPECT_EQ(q.kind, QuestionKind::FindTheNamed);
        EXPECT_EQ(q.segment, kSpleen);
        EXPECT_EQ(q.caption, "Spleen");
    }
    EXPECT_FALSE(quiz.answerChoice(0)); // wrong kind: ignored
    EXPECT_EQ(quiz.answeredCount(), 0);
    EXPECT_TRUE(quiz.answerSegment(kSpleen));
}

TEST(Quiz, NoCandidatesMeansAnEmptyQuiz)
{
    const Anatomy anatomy = testAnatomy();
    Scene scene = sceneFor(kValues);
    showOnly(scene, {});
    Quiz quiz(scene, anatomy, options(QuizMode::Mixed, 5));
    EXPECT_TRUE(quiz.empty());
    EXPECT_TRUE(quiz.finished());
    EXPECT_EQ(quiz.questionCount(), 0);
    EXPECT_EQ(quiz.current(), nullptr);
    EXPECT_FALSE(quiz.answerSegment(kLiver));
    EXPECT_FALSE(quiz.answerChoice(0));
    EXPECT_FALSE(quiz.skip());
    EXPECT_EQ(quiz.score(), 0.0);
    EXPECT_TRUE(quiz.mistakes().empty());

    // Unsegmented data (only unlabelled tissue) and an anatomy without labels are empty too.
    EXPECT_TRUE(Quiz(sceneFor({}), anatomy, options(QuizMode::Mixed, 5)).empty());
    EXPECT_TRUE(Quiz(sceneFor(kValues), Anatomy{}, options(QuizMode::Mixed, 5)).empty());
    // Nothing on screen.
    QuizOptions o = options(QuizMode::Mixed, 5);
    o.visiblePixels = std::map<int, int>{};
    EXPECT_TRUE(Quiz(sceneFor(kValues), anatomy, o).empty());
}

TEST(Quiz, DuplicateCaptionsNeverShowTwiceAndEitherIsAcceptedOnClick)
{
    const Anatomy anatomy = testAnatomy(); // "Rib" and "rib"
    Scene scene = sceneFor(kValues);
    showOnly(scene, {kRibA, kRibB, kFemur, kLiver});
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
        Quiz quiz(scene, anatomy, options(QuizMode::Mixed, 8, seed));
        for (const QuizQuestion& q : quiz.questions()) {
            if (q.kind == QuestionKind::NameTheHighlighted) {
                expectValidChoices(q);
                EXPECT_EQ(q.choices.size(), 3u); // one rib caption, Femur, Liver
            } else if (q.segment == kRibA || q.segment == kRibB) {
                EXPECT_EQ(q.acceptedSegments, (std::vector<int>{kRibA, kRibB}));
            } else {
                EXPECT_EQ(q.acceptedSegments, std::vector<int>{q.segment});
            }
        }
    }
    Quiz clicks(scene, anatomy, options(QuizMode::Clicks, 4, 1));
    while (!clicks.finished()) {
        const QuizQuestion q = *clicks.current();
        if (q.segment == kRibA)
            EXPECT_TRUE(clicks.answerSegment(kRibB));
        else if (q.segment == kRibB)
            EXPECT_TRUE(clicks.answerSegment(kRibA));
        else
            EXPECT_TRUE(clicks.answerSegment(q.segment));
    }
    EXPECT_EQ(clicks.correctCount(), 4);
}

TEST(Quiz, AnswersAfterTheEndAreIgnored)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    Quiz quiz(scene, anatomy, options(QuizMode::Names, 1));
    const int right = quiz.current()->correctChoice;
    EXPECT_TRUE(quiz.answerChoice(right));
    ASSERT_TRUE(quiz.finished());
    EXPECT_FALSE(quiz.answerChoice(right));
    EXPECT_FALSE(quiz.answerSegment(quiz.questions()[0].segment));
    EXPECT_EQ(quiz.answeredCount(), 1);
    EXPECT_EQ(quiz.correctCount(), 1);
}

TEST(Quiz, OutOfRangeChoiceThrowsAndRecordsNothing)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    Quiz quiz(scene, anatomy, options(QuizMode::Names, 2));
    EXPECT_THROW(quiz.answerChoice(-1), std::out_of_range);
    EXPECT_THROW(quiz.answerChoice(4), std::out_of_range);
    EXPECT_THROW(quiz.answerChoice(INT_MAX), std::out_of_range);
    EXPECT_FALSE(quiz.answerSegment(quiz.current()->segment)); // a click during a names question
    EXPECT_EQ(quiz.answeredCount(), 0);
    EXPECT_EQ(quiz.currentIndex(), 0);
}

TEST(Quiz, InvalidOptionsThrow)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    EXPECT_THROW(Quiz(scene, anatomy, options(QuizMode::Names, 0)), std::invalid_argument);
    EXPECT_THROW(Quiz(scene, anatomy, options(QuizMode::Names, kMaxQuizQuestions + 1)), std::invalid_argument);
    QuizOptions o = options(QuizMode::Names, 3);
    o.choiceCount = 1;
    EXPECT_THROW(Quiz(scene, anatomy, o), std::invalid_argument);
    o.choiceCount = 2;
    const Quiz twoChoices(scene, anatomy, o);
    for (const QuizQuestion& q : twoChoices.questions())
        EXPECT_EQ(q.choices.size(), 2u);
}

TEST(Quiz, UsesTheLanguageAndFallsBackToTheDefaultCaption)
{
    const Anatomy anatomy = testAnatomy();
    Scene scene = sceneFor(kValues);
    showOnly(scene, {kLiver, kStomach, kSpleen, kPancreas});
    QuizOptions o = options(QuizMode::Names, 4);
    o.language = "la";
    const Quiz quiz(scene, anatomy, o);
    std::set<std::string> seen;
    for (const QuizQuestion& q : quiz.questions()) {
        expectValidChoices(q);
        seen.insert(q.choices.begin(), q.choices.end());
    }
    // Spleen has no Latin caption, Pancreas an empty one: both fall back to English.
    EXPECT_EQ(seen, (std::set<std::string>{"Hepar", "Gaster", "Spleen", "Pancreas"}));
    EXPECT_EQ(quiz.captionOf(kLiver), "Hepar");
    o.language = "xx";
    EXPECT_EQ(Quiz(scene, anatomy, o).captionOf(kLiver), "Liver");
}

TEST(Quiz, OutlivesTheSceneAndAnatomyItWasMadeFrom)
{
    std::optional<Quiz> quiz;
    {
        const Anatomy anatomy = testAnatomy();
        const Scene scene = sceneFor(kValues);
        quiz.emplace(scene, anatomy, options(QuizMode::Names, 2));
    }
    EXPECT_TRUE(quiz->answerChoice(quiz->current()->correctChoice));
    EXPECT_FALSE(quiz->current()->caption.empty());
}

TEST(Quiz, RunsOnThePhantom)
{
    const PhantomData phantom = generatePhantom(8.0);
    const Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    QuizOptions o = options(QuizMode::Mixed, 20, 11);
    o.language = "la";
    Quiz quiz(scene, phantom.anatomy, o);
    ASSERT_EQ(quiz.questionCount(), 20);
    EXPECT_GE(quiz.candidates().size(), 20u);
    for (const QuizQuestion& q : quiz.questions()) {
        EXPECT_GT(q.segment, 0);
        if (q.kind == QuestionKind::NameTheHighlighted) {
            expectValidChoices(q);
            EXPECT_EQ(q.choices.size(), 4u);
        }
    }
    while (!quiz.finished())
        if (quiz.current()->kind == QuestionKind::NameTheHighlighted)
            quiz.answerChoice(quiz.current()->correctChoice);
        else
            quiz.answerSegment(quiz.current()->segment);
    EXPECT_EQ(quiz.correctCount(), 20);
}

namespace {

// Sections by hand: every orientation of every segment `voxels` large, each at its own point.
std::map<int, std::array<SliceSection, 3>> sectionsOf(const std::vector<int>& segments, std::size_t voxels)
{
    std::map<int, std::array<SliceSection, 3>> out;
    for (const int s : segments)
        for (std::size_t o = 0; o < 3; ++o)
            out[s][o] = {kSliceOrientations[o], voxels, glm::dvec3(s, 10.0 * double(o), -1.0)};
    return out;
}

int sliceQuestions(const Quiz& quiz)
{
    return static_cast<int>(std::count_if(quiz.questions().begin(), quiz.questions().end(),
                                          [](const QuizQuestion& q) { return q.slice.has_value(); }));
}

} // namespace

TEST(Quiz, SliceShareAsksThatManyOnSlicesAndLeavesThe3dQuestionsAsTheyWere)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    const std::vector<int> all = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const Quiz plain(scene, anatomy, options(QuizMode::Mixed, 10, 5));
    EXPECT_EQ(sliceQuestions(plain), 0);
    for (const double share : {0.0, 0.26, 0.5, 1.0}) {
        QuizOptions o = options(QuizMode::Mixed, 10, 5);
        o.sections = sectionsOf(all, 100);
        o.sliceShare = share;
        const Quiz quiz(scene, anatomy, o);
        EXPECT_EQ(sliceQuestions(quiz), static_cast<int>(std::lround(share * 10))) << share;
        // Same segments, kinds and choices as without slices: only where they are asked differs.
        for (std::size_t q = 0; q < 10; ++q) {
            const QuizQuestion &a = quiz.questions()[q], &b = plain.questions()[q];
            EXPECT_EQ(a.segment, b.segment);
            EXPECT_EQ(a.kind, b.kind);
            EXPECT_EQ(a.choices, b.choices);
            if (a.slice) { // on the section of its own structure
                EXPECT_EQ(a.slice->pointMm.x, double(a.segment));
            }
        }
    }
}

TEST(Quiz, SliceOrientationsTakeTurnsWhereTheSectionIsLargeEnough)
{
    const Anatomy anatomy = testAnatomy();
    Scene scene = sceneFor(kValues);
    showOnly(scene, {kLiver, kStomach, kKidney});
    QuizOptions o = options(QuizMode::Clicks, 9, 3);
    o.sections = sectionsOf({kLiver, kStomach, kKidney}, 100);
    o.sliceShare = 1.0;
    const Quiz turns(scene, anatomy, o);
    ASSERT_EQ(sliceQuestions(turns), 9);
    for (std::size_t q = 0; q < 9; ++q) {
        EXPECT_EQ(turns.questions()[q].slice->orientation, kSliceOrientations[q % 3]) << q;
        EXPECT_EQ(turns.questions()[q].slice->pointMm.y, 10.0 * double(q % 3));
    }
    // The kidney shows large only in coronal slices, the stomach in none (below minSectionVoxels):
    // kidney questions are coronal, stomach questions stay in 3D.
    for (SliceSection& s : o.sections->at(kKidney))
        s.voxels = s.orientation == SliceOrientation::Coronal ? 40 : 39;
    for (SliceSection& s : o.sections->at(kStomach))
        s.voxels = 39;
    const Quiz limited(scene, anatomy, o);
    for (const QuizQuestion& q : limited.questions()) {
        if (q.segment == kStomach) {
            EXPECT_FALSE(q.slice);
        } else if (q.segment == kKidney) {
            ASSERT_TRUE(q.slice);
            EXPECT_EQ(q.slice->orientation, SliceOrientation::Coronal);
        } else {
            EXPECT_TRUE(q.slice);
        }
    }
    // A structure missing from the sections, or with empty ones (0 voxels, even with the minimum
    // at 0), is asked in 3D.
    o.sections->erase(kLiver);
    o.minSectionVoxels = 0;
    for (SliceSection& s : o.sections->at(kStomach))
        s.voxels = 0;
    const Quiz missing(scene, anatomy, o);
    for (const QuizQuestion& q : missing.questions())
        EXPECT_EQ(q.slice.has_value(), q.segment == kKidney) << q.segment;
}

TEST(Quiz, SliceShareOutsideZeroToOneThrows)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    for (const double share : {-0.01, 1.01, std::nan("")}) {
        QuizOptions o = options(QuizMode::Mixed, 4);
        o.sliceShare = share;
        EXPECT_THROW(Quiz(scene, anatomy, o), std::invalid_argument) << share;
    }
}

TEST(Quiz, AMistakeComesBackLaterInPlaceOfThePlannedQuestion)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    QuizOptions o = options(QuizMode::Names, 8, 9);
    const Quiz plan(scene, anatomy, o); // the questions as planned, no repetition
    o.repeatMistakesAfter = 3;
    Quiz quiz(scene, anatomy, o);
    for (std::size_t q = 0; q < 8; ++q)
        ASSERT_EQ(quiz.questions()[q].segment, plan.questions()[q].segment); // the same plan to start
    // 0 wrong: question 3 becomes question 0 again, its choices in another order.
    const QuizQuestion missed = quiz.questions()[0];
    ASSERT_TRUE(quiz.answerChoice((missed.correctChoice + 1) % static_cast<int>(missed.choices.size())) == false);
    const QuizQuestion& again = quiz.questions()[3];
    EXPECT_EQ(again.segment, missed.segment);
    EXPECT_EQ(again.kind, missed.kind);
    ASSERT_EQ(again.choices.size(), missed.choices.size());
    EXPECT_EQ(again.choices[static_cast<std::size_t>(again.correctChoice)], missed.caption);
    std::multiset<std::string> before(missed.choices.begin(), missed.choices.end()),
        after(again.choices.begin(), again.choices.end());
    EXPECT_EQ(before, after);
    for (std::size_t c = 0; c < again.choices.size(); ++c)
        EXPECT_EQ(quiz.captionOf(again.choiceSegments[c]), again.choices[c]);
    // 1 right: nothing changes.
    EXPECT_TRUE(quiz.answerChoice(quiz.current()->correctChoice));
    EXPECT_EQ(quiz.questions()[4].segment, plan.questions()[4].segment);
    // 2 skipped: a mistake too, back at 5.
    const int skipped = quiz.current()->segment;
    quiz.skip();
    EXPECT_EQ(quiz.questions()[5].segment, skipped);
    // The repeat itself (3), answered right this time.
    ASSERT_EQ(quiz.currentIndex(), 3);
    EXPECT_TRUE(quiz.answerChoice(quiz.current()->correctChoice));
    // Near the end there is no room: a mistake at 5 (5 + 3 >= 8) changes no question.
    quiz.answerChoice(quiz.current()->correctChoice); // 4
    const std::vector<QuizQuestion> late = quiz.questions();
    quiz.skip(); // 5
    EXPECT_EQ(quiz.questions()[7].segment, late[7].segment);
    EXPECT_EQ(quiz.questionCount(), 8);
    // Clicks: a wrong click brings the structure back with the same accepted segments.
    QuizOptions clicks = options(QuizMode::Clicks, 5, 2);
    clicks.repeatMistakesAfter = 1; // the very next question
    Quiz find(scene, anatomy, clicks);
    const QuizQuestion first = find.questions()[0];
    EXPECT_FALSE(find.answerSegment(-1));
    EXPECT_EQ(find.current()->segment, first.segment);
    EXPECT_EQ(find.current()->acceptedSegments, first.acceptedSegments);
    o.repeatMistakesAfter = -1;
    EXPECT_THROW(Quiz(scene, anatomy, o), std::invalid_argument);
}

TEST(Quiz, AQuestionSetRestrictsTheCandidates)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    QuizOptions o = options(QuizMode::Clicks, 12);
    o.onlySegments = std::vector<int>{kLiver, kKidney, kFemur};
    const Quiz quiz(scene, anatomy, o);
    EXPECT_EQ(quiz.candidates(), (std::vector<int>{kLiver, kFemur, kKidney}));
    for (const QuizQuestion& q : quiz.questions())
        EXPECT_TRUE(q.segment == kLiver || q.segment == kFemur || q.segment == kKidney) << q.segment;
    // A set member that is hidden is not asked; an empty set asks nothing.
    Scene hidden = scene;
    hidden.segments[kKidney].visibility = SegmentVisibility::Hidden;
    EXPECT_EQ(Quiz(hidden, anatomy, o).candidates(), (std::vector<int>{kLiver, kFemur}));
    o.onlySegments = std::vector<int>{};
    EXPECT_TRUE(Quiz(scene, anatomy, o).empty());
}

TEST(Quiz, StructuresMostDueComeFirstAndEverythingElseStaysAsDrawn)
{
    const Anatomy anatomy = testAnatomy();
    const Scene scene = sceneFor(kValues);
    const QuizOptions plain = options(QuizMode::Clicks, 9, 17);
    QuizOptions urgent = plain;
    urgent.urgency = {{kBladder, 5}, {kPancreas, 3}, {kLiver, -4}};
    const Quiz a(scene, anatomy, plain), b(scene, anatomy, urgent);
    ASSERT_EQ(b.questionCount(), 9);
    EXPECT_EQ(b.questions()[0].segment, kBladder);
    EXPECT_EQ(b.questions()[1].segment, kPancreas);
    EXPECT_EQ(b.questions()[8].segment, kLiver); // the best known last in the first round
    // The first round holds the same structures, the rest (0 urgency) in the plain quiz's order.
    std::vector<int> rest, restPlain;
    for (const QuizQuestion& q : b.questions())
        if (q.segment != kBladder && q.segment != kPancreas && q.segment != kLiver)
            rest.push_back(q.segment);
    for (const QuizQuestion& q : a.questions())
        if (q.segment != kBladder && q.segment != kPancreas && q.segment != kLiver)
            restPlain.push_back(q.segment);
    EXPECT_EQ(rest, restPlain);
    // Kinds are drawn after the order: the same in both.
    for (int q = 0; q < 9; ++q)
        EXPECT_EQ(a.questions()[static_cast<std::size_t>(q)].kind, b.questions()[static_cast<std::size_t>(q)].kind);
}
