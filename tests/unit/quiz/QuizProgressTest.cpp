// Spaced repetition across quizzes (core/quiz/QuizProgress.hpp): Leitner boxes moved by answers as
// written out by hand, the due rule at each box's gap, the urgency a scene's structures get, and
// the settings' JSON read back or refused.
#include <gtest/gtest.h>

#include "core/quiz/QuizProgress.hpp"

using namespace ves;

TEST(QuizProgress, AnswersMoveStructuresBetweenBoxes)
{
    QuizProgress p;
    p.beginQuiz();
    p.record("liver", true); // first seen and known: box 2
    EXPECT_EQ(p.find("liver")->box, 2);
    for (int i = 0; i < 5; ++i)
        p.record("liver", true);
    EXPECT_EQ(p.find("liver")->box, kProgressBoxes); // at most the last box
    EXPECT_EQ(p.find("liver")->right, 6);
    p.record("liver", false);
    EXPECT_EQ(p.find("liver")->box, 1); // a mistake: back to the start
    EXPECT_EQ(p.find("liver")->wrong, 1);
    p.record("spleen", false);
    EXPECT_EQ(p.find("spleen")->box, 1);
    EXPECT_EQ(p.find("spleen")->lastQuiz, 1);
    p.record("", true); // no name: not kept
    EXPECT_EQ(p.structures().size(), 2u);
    EXPECT_EQ(p.find("pancreas"), nullptr);
}

TEST(QuizProgress, AStructureIsDueAfterItsBoxsGap)
{
    // Box b is due once 2^(b-1) - 1 quizzes passed since it was asked (quiz 10 here).
    const struct {
        int box;
        std::int64_t firstDueQuizzes; // the value of quizzes() from which it is due
    } rows[] = {{1, 10}, {2, 11}, {3, 13}, {4, 17}, {5, 25}};
    for (const auto& row : rows) {
        const StructureProgress s{row.box, 0, 0, 10};
        const QuizProgress before(row.firstDueQuizzes - 1, {{"x", s}});
        const QuizProgress at(row.firstDueQuizzes, {{"x", s}});
        if (row.box > 1) {
            EXPECT_FALSE(before.due(s)) << "box " << row.box;
        }
        EXPECT_TRUE(at.due(s)) << "box " << row.box;
        EXPECT_EQ(at.dueCount(), 1);
    }
}

TEST(QuizProgress, UrgencyPutsMissedFirstAndKnownLast)
{
    const Anatomy anatomy = parseAnatomyXml(R"(<group><name>Body</name>
        <label><id>1</id><caption>Liver</caption><caption lang="de">Leber</caption></label>
        <label><id>2</id><caption>Spleen</caption></label>
        <label><id>3</id><caption>Stomach</caption></label>
        <label><id>4</id><caption>Pancreas</caption></label></group>)",
                                            "u.xml");
    Scene scene;
    scene.segments.resize(5);
    for (std::size_t s = 1; s < 5; ++s)
        scene.segments[s].labelValue = static_cast<std::int64_t>(s);
    EXPECT_EQ(progressKey(scene, anatomy, 1), "liver"); // the default caption, whatever the language
    EXPECT_EQ(progressKey(scene, anatomy, 0), "");
    EXPECT_EQ(progressKey(scene, anatomy, 9), "");
    // Quiz 4 is over: the liver missed in it, the spleen in box 3 since quiz 3 (not due before
    // quiz 3 + 3), the stomach in box 2 since quiz 2 (due: two quizzes passed).
    const QuizProgress p(4, {{"liver", {1, 0, 1, 4}}, {"spleen", {3, 2, 0, 3}}, {"stomach", {2, 1, 0, 2}}});
    EXPECT_EQ(quizUrgency(p, scene, anatomy), (std::map<int, int>{{1, 5}, {2, -3}, {3, 4}})); // pancreas: new
}

TEST(QuizProgress, SettingsJsonRoundTripsAndBadOnesAreRefused)
{
    QuizProgress p;
    p.beginQuiz();
    p.record("liver", false);
    p.beginQuiz();
    p.record("right kidney", true);
    EXPECT_EQ(readQuizProgressJson(writeQuizProgressJson(p), "s"), p);
    EXPECT_EQ(readQuizProgressJson(writeQuizProgressJson(QuizProgress{}), "s"), QuizProgress{});
    const struct {
        const char *json, *expected;
    } bad[] = {
        {"{", "malformed JSON"},
        {"[]", "must be an object"},
        {R"({"version": 2, "quizzes": 1, "structures": {}})", "newer than this Vesalius reads"},
        {R"({"version": 1, "structures": {}})", "\"quizzes\" is missing"},
        {R"({"version": 1, "quizzes": -1, "structures": {}})", "\"quizzes\" is -1"},
        {R"({"version": 1, "quizzes": 1, "structures": []})", "\"structures\" is missing or not an object"},
        {R"({"version": 1, "quizzes": 1, "structures": {"liver": 3}})", "\"structures.liver\" must be an object"},
        {R"({"version": 1, "quizzes": 1, "structures": {"liver": {"box": 6, "right": 0, "wrong": 0, "last_quiz": 1}}})",
         "\"structures.liver.box\" is 6, outside 1..5"},
        {R"({"version": 1, "quizzes": 1, "structures": {"liver": {"box": 1, "right": 0, "wrong": 0, "last_quiz": 2}}})",
         "\"structures.liver.last_quiz\" is 2, outside 0..1"},
        {R"({"version": 1, "quizzes": 1, "structures": {"liver": {"box": 1, "right": -1, "wrong": 0, "last_quiz": 0}}})",
         "\"structures.liver.right\""},
    };
    for (const auto& c : bad) {
        try {
            readQuizProgressJson(c.json, "remembered");
            ADD_FAILURE() << "accepted " << c.json;
        } catch (const LoadError& e) {
            EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind("remembered", 0), 0u) << e.what();
        }
    }
}
