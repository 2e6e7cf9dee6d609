// Question sets (core/quiz/QuestionSet.hpp): every field read and written back, each bad file
// refused naming the key, and the structures a set names found in a scene (groups too), the names
// the data lacks reported.
#include <gtest/gtest.h>

#include "TestUtil.hpp"
#include "core/quiz/QuestionSet.hpp"

using namespace ves;

TEST(QuestionSet, ReadsEveryFieldAndWritesItBack)
{
    Diagnostics d;
    const QuestionSet set = readQuestionSetJson(
        R"({"format": "vesalius-question-set", "version": 1, "title": "Upper abdomen",
            "structures": [" Liver ", "Urinary system"], "ask": "clicks", "where": "slices", "questions": 12})",
        "set.json", d);
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_EQ(set.title, "Upper abdomen");
    EXPECT_EQ(set.structures, (std::vector<std::string>{"Liver", "Urinary system"}));
    EXPECT_EQ(set.mode, QuizMode::Clicks);
    EXPECT_EQ(set.where, QuizPlace::Slices);
    EXPECT_EQ(set.questionCount, 12);
    EXPECT_EQ(readQuestionSetJson(writeQuestionSetJson(set), "again.json", d), set);
    const QuestionSet minimal = readQuestionSetJson(
        R"({"format": "vesalius-question-set", "version": 1, "title": "T", "structures": ["Liver"], "x": 1})", "m.json",
        d);
    EXPECT_FALSE(minimal.mode);
    EXPECT_FALSE(minimal.where);
    EXPECT_FALSE(minimal.questionCount);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("\"x\""), std::string::npos);
    EXPECT_EQ(readQuestionSetJson(writeQuestionSetJson(minimal), "m2.json", d), minimal);
}

TEST(QuestionSet, BadFilesAreRefusedNamingTheKey)
{
    const std::string head = R"({"format": "vesalius-question-set", "version": 1, "title": "T", )";
    const struct {
        std::string json, expected;
    } bad[] = {
        {"{", "malformed JSON"},
        {"3", "not a question set"},
        {R"({"format": "vesalius-lesson", "version": 1, "title": "T", "structures": ["a"]})", "\"format\" must be"},
        {R"({"format": "vesalius-question-set", "version": 9, "title": "T", "structures": ["a"]})", "up to version 1"},
        {R"({"format": "vesalius-question-set", "version": 1, "structures": ["a"]})", "\"title\" must be"},
        {head + R"("structures": []})", "\"structures\" must be a non-empty list"},
        {head + R"("structures": ["Liver", 4]})", "\"structures[1]\" must be a structure name"},
        {head + R"("structures": ["a"], "ask": "essays"})", "\"ask\" is essays; expected names, clicks or mixed"},
        {head + R"("structures": ["a"], "where": 3})", "\"where\" is 3; expected 3d, slices or both"},
        {head + R"("structures": ["a"], "questions": 0})", "\"questions\" must be a whole number from 1 to 1000"},
        {head + R"("structures": ["a"], "questions": 2.5})", "\"questions\" must be a whole number"},
    };
    for (const auto& c : bad) {
        try {
            Diagnostics d;
            readQuestionSetJson(c.json, "bad.json", d);
            ADD_FAILURE() << "accepted " << c.json;
        } catch (const LoadError& e) {
            EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind("bad.json", 0), 0u) << e.what();
        }
    }
    Diagnostics d;
    EXPECT_THROW(loadQuestionSetFile("/nonexistent/set.json", d), LoadError);
}

TEST(QuestionSet, TheNamedStructuresAreFoundInTheScene)
{
    const Anatomy anatomy = parseAnatomyXml(R"(<group><name>Body</name>
        <group><name>Digestive system</name>
          <label><id>5</id><caption>Liver</caption><synonym>Hepar</synonym></label>
          <label><id>6</id><caption>Stomach</caption></label></group>
        <group><name>Urinary system</name>
          <label><id>7</id><caption>Left kidney</caption></label>
          <label><id>8</id><caption>Right kidney</caption></label></group></group>)",
                                            "q.xml");
    Scene scene;
    scene.segments.resize(5);
    for (std::size_t s = 1; s < 5; ++s)
        scene.segments[s].labelValue = static_cast<std::int64_t>(s + 4);
    QuestionSet set;
    set.title = "T";
    set.structures = {"hepar", "Urinary system", "Spleen", "Liver"};
    std::vector<std::string> missing;
    EXPECT_EQ(questionSetSegments(set, anatomy, scene, missing), (std::vector<int>{1, 3, 4}));
    EXPECT_EQ(missing, (std::vector<std::string>{"Spleen"}));
}
