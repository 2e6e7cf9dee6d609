// Lesson files (core/lesson/Lesson.hpp): every field read and written back, each kind of bad file
// rejected with a message naming the key, ids made from titles, and the [[...]] links of step texts
// cut into parts as written out by hand.
#include <string>

#include "TestUtil.hpp"
#include "core/lesson/Lesson.hpp"

using namespace ves;
using namespace ves::test;

namespace {

const char* kFullLesson = R"({
  "format": "vesalius-lesson", "version": 1, "id": "two-steps", "title": "Two steps",
  "summary": "A test lesson.",
  "steps": [
    {"title": "First", "text": "The [[Liver]] is large.", "others": "ghosted",
     "visible": ["Liver", "Digestive system"], "ghosted": ["Skin"], "hidden": "Fat",
     "select": "Liver", "from": "back", "frame": ["Liver"],
     "question": {"ask": "Click the liver.", "answer": "Liver", "explanation": "It is brown."}},
    {"text": "Recorded.", "view": {"camera": {"distance_mm": 500}, "lens": {"enabled": true, "radius": 0.3},
                                    "selected_label": 4}}
  ]})";

// The message of the LoadError that reading `json` throws, or "" when it reads.
std::string readError(const std::string& json)
{
    try {
        Diagnostics d;
        readLessonJson(json, "bad.json", d);
    } catch (const LoadError& e) {
        return e.what();
    }
    return {};
}

// A lesson of one step whose step is `step` (a JSON object's members).
std::string oneStep(const std::string& step)
{
    return R"({"format": "vesalius-lesson", "version": 1, "title": "T", "steps": [{)" + step + "}]}";
}

} // namespace

TEST(Lesson, ReadsEveryFieldAndWritesItBack)
{
    Diagnostics d;
    const Lesson lesson = readLessonJson(kFullLesson, "full.json", d);
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_EQ(lesson.id, "two-steps");
    EXPECT_EQ(lesson.title, "Two steps");
    EXPECT_EQ(lesson.summary, "A test lesson.");
    ASSERT_EQ(lesson.steps.size(), 2u);
    const LessonStep& a = lesson.steps[0];
    EXPECT_EQ(a.title, "First");
    EXPECT_EQ(a.text, "The [[Liver]] is large.");
    EXPECT_EQ(a.others, SegmentVisibility::Ghosted);
    EXPECT_EQ(a.visible, (std::vector<std::string>{"Liver", "Digestive system"}));
    EXPECT_EQ(a.ghosted, (std::vector<std::string>{"Skin"}));
    EXPECT_EQ(a.hidden, (std::vector<std::string>{"Fat"})); // one name without a list
    EXPECT_EQ(a.select, "Liver");
    EXPECT_EQ(a.from, StandardView::Posterior);
    EXPECT_EQ(a.frame, (std::vector<std::string>{"Liver"}));
    ASSERT_TRUE(a.question);
    EXPECT_EQ(a.question->ask, "Click the liver.");
    EXPECT_EQ(a.question->answer, "Liver");
    EXPECT_EQ(a.question->explanation, "It is brown.");
    EXPECT_TRUE(a.viewJson.empty());
    const LessonStep& b = lesson.steps[1];
    EXPECT_TRUE(b.title.empty());
    EXPECT_FALSE(b.others);
    EXPECT_FALSE(b.from);
    EXPECT_FALSE(b.question);
    EXPECT_NE(b.viewJson.find("\"distance_mm\":500"), std::string::npos) << b.viewJson;

    const Lesson again = readLessonJson(writeLessonJson(lesson), "written.json", d);
    EXPECT_EQ(again, lesson);
    EXPECT_TRUE(d.warnings.empty());
    // The anatomical names of the views are accepted as well as the menu's words.
    EXPECT_EQ(readLessonJson(oneStep(R"("text": "x", "from": "superior")"), "s.json", d).steps[0].from,
              StandardView::Superior);
}

TEST(Lesson, BadFilesAreRejectedNamingTheKey)
{
    const std::string longText(20001, 'a');
    const struct {
        std::string json, expected;
    } cases[] = {
        {"{", "not a valid lesson file (malformed JSON"},
        {"[1, 2]", "not a lesson file"},
        {R"({"version": 1, "title": "T", "steps": [{"text": "x"}]})", "\"format\" must be \"vesalius-lesson\""},
        {R"({"format": "vesalius-session", "version": 1, "title": "T", "steps": [{"text": "x"}]})", "\"format\""},
        {R"({"format": "vesalius-lesson", "title": "T", "steps": [{"text": "x"}]})", "\"version\" is missing"},
        {R"({"format": "vesalius-lesson", "version": 2, "title": "T", "steps": [{"text": "x"}]})",
         "reads lessons up to version 1"},
        {R"({"format": "vesalius-lesson", "version": 1, "steps": [{"text": "x"}]})", "\"title\" is missing"},
        {R"({"format": "vesalius-lesson", "version": 1, "title": "  ", "steps": [{"text": "x"}]})",
         "\"title\" is empty"},
        {R"({"format": "vesalius-lesson", "version": 1, "id": "Upper Abdomen", "title": "T", "steps": [{"text": "x"}]})",
         "\"id\" is \"Upper Abdomen\""},
        {R"({"format": "vesalius-lesson", "version": 1, "title": "T", "steps": []})", "\"steps\" must be a non-empty"},
        {R"({"format": "vesalius-lesson", "version": 1, "title": "T", "steps": {"text": "x"}})", "\"steps\" must be"},
        {oneStep(R"("title": "no text")"), "\"steps[0].text\" is missing"},
        {oneStep(R"("text": 3)"), "\"steps[0].text\" must be a string"},
        {oneStep("\"text\": \"" + longText + "\""), "\"steps[0].text\" is 20001 bytes long"},
        {oneStep(R"("text": "x", "visible": {"a": 1})"), "\"steps[0].visible\" must be a list"},
        {oneStep(R"("text": "x", "hidden": ["Liver", 3])"), "\"steps[0].hidden[1]\" must be a structure name"},
        {oneStep(R"("text": "x", "ghosted": [""])"), "\"steps[0].ghosted[0]\""},
        {oneStep(R"("text": "x", "others": "gone")"), "\"steps[0].others\" is \"gone\"; expected visible"},
        {oneStep(R"("text": "x", "from": "sideways")"), "\"steps[0].from\" is \"sideways\"; expected front"},
        {oneStep(R"("text": "x", "question": {"ask": "Which?"})"), "\"steps[0].question.answer\" is missing"},
        {oneStep(R"("text": "x", "question": "Which?")"), "\"steps[0].question\" must be an object"},
        {oneStep(R"("text": "x", "view": [1])"), "\"steps[0].view\" must be an object"},
        // A recorded view is checked as a session is, when the lesson is opened.
        {oneStep(R"("text": "x", "view": {"camera": {"distance_mm": -5}})"), "steps[0].view: \"camera.distance_mm\""},
        {oneStep(R"("text": "x", "view": {"segments": [{"label": 1, "visibility": "gone"}]})"),
         "\"segments[0].visibility\" is \"gone\""},
        {"{\"format\": \"vesalius-lesson\", \"version\": 1, \"title\": \"\xff\", \"steps\": [{\"text\": \"x\"}]}",
         "malformed JSON"}, // invalid UTF-8
    };
    for (const auto& c : cases) {
        const std::string message = readError(c.json);
        EXPECT_NE(message.find("bad.json"), std::string::npos) << c.json.substr(0, 120) << " -> " << message;
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.json.substr(0, 120) << " -> " << message;
    }
    std::string many = R"({"format": "vesalius-lesson", "version": 1, "title": "T", "steps": [)";
    for (std::size_t i = 0; i <= kMaxLessonSteps; ++i)
        many += std::string(i ? "," : "") + R"({"text": "x"})";
    EXPECT_NE(readError(many + "]}").find("at most 500"), std::string::npos);
}

TEST(Lesson, UnknownKeysAreWarnedAboutAndIgnored)
{
    Diagnostics d;
    const Lesson lesson = readLessonJson(
        R"({"format": "vesalius-lesson", "version": 1, "title": "T", "author": "me",
            "steps": [{"text": "x", "colour": 1, "question": {"ask": "a", "answer": "b", "hint": "c"}}]})",
        "keys.json", d);
    EXPECT_EQ(lesson.steps.size(), 1u);
    ASSERT_EQ(d.warnings.size(), 3u);
    EXPECT_NE(d.warnings[0].find("\"author\""), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[1].find("\"steps[0].colour\""), std::string::npos) << d.warnings[1];
    EXPECT_NE(d.warnings[2].find("\"steps[0].question.hint\""), std::string::npos) << d.warnings[2];
}

TEST(Lesson, IdsAreMadeFromTitlesAndChecked)
{
    EXPECT_EQ(lessonIdFromTitle("The urinary system"), "the-urinary-system");
    EXPECT_EQ(lessonIdFromTitle("  Heart & lungs: 2nd part!  "), "heart-lungs-2nd-part");
    EXPECT_EQ(lessonIdFromTitle("!!!"), "lesson");
    EXPECT_EQ(lessonIdFromTitle("Über die Leber"), "ber-die-leber"); // bytes outside ASCII are separators
    EXPECT_EQ(lessonIdFromTitle(std::string(100, 'a')).size(), 64u);
    EXPECT_TRUE(validLessonId(lessonIdFromTitle(std::string(100, 'a'))));
    EXPECT_TRUE(validLessonId("great-vessels-2"));
    EXPECT_FALSE(validLessonId(""));
    EXPECT_FALSE(validLessonId("Great"));
    EXPECT_FALSE(validLessonId("a b"));
    EXPECT_FALSE(validLessonId(std::string(65, 'a')));
    // A file without an id gets the one of its title.
    Diagnostics d;
    EXPECT_EQ(readLessonJson(oneStep(R"("text": "x")"), "t.json", d).id, "t");
}

TEST(Lesson, StepTextLinksAreCutIntoParts)
{
    using P = LessonTextPart;
    EXPECT_EQ(parseLessonText("The [[Liver]] and [[Gallbladder|the gallbladder]]."),
              (std::vector<P>{
                  {"The ", ""}, {"Liver", "Liver"}, {" and ", ""}, {"the gallbladder", "Gallbladder"}, {".", ""}}));
    EXPECT_EQ(parseLessonText("[[ Right kidney ]]"), (std::vector<P>{{"Right kidney", "Right kidney"}}));
    EXPECT_EQ(parseLessonText("plain"), (std::vector<P>{{"plain", ""}}));
    EXPECT_TRUE(parseLessonText("").empty());
    // Not links: shown as written, in one plain run.
    EXPECT_EQ(parseLessonText("a [[Liver"), (std::vector<P>{{"a [[Liver", ""}}));
    EXPECT_EQ(parseLessonText("a [[]] b"), (std::vector<P>{{"a [[]] b", ""}}));
    EXPECT_EQ(parseLessonText("[[|x]][[x|]]"), (std::vector<P>{{"[[|x]][[x|]]", ""}}));
    EXPECT_EQ(parseLessonText("[[a [[b]] c"), (std::vector<P>{{"[[a [[b]] c", ""}}));
    EXPECT_EQ(plainLessonText("The [[Liver]] and [[Gallbladder|its bladder]]."), "The Liver and its bladder.");
}

TEST(Lesson, FilesAreSavedAtomicallyAndLimitedInSize)
{
    const TempDir dir;
    Diagnostics d;
    const Lesson lesson = readLessonJson(kFullLesson, "full.json", d);
    saveLessonFile(lesson, dir / "l.json");
    EXPECT_EQ(loadLessonFile(dir / "l.json", d), lesson);
    try {
        loadLessonFile(dir / "missing.json", d);
        FAIL() << "a missing file was read";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot open the lesson file"), std::string::npos) << e.what();
    }
    std::filesystem::resize_file(dir / "l.json", kMaxLessonFileBytes + 1);
    EXPECT_THROW(loadLessonFile(dir / "l.json", d), LoadError);
    // A save into a folder that does not exist fails and writes nothing.
    EXPECT_THROW(saveLessonFile(lesson, dir / "no" / "l.json"), LoadError);
}

TEST(Lesson, ARecordedViewsSliceValuesAreCheckedWhenTheLessonIsRead)
{
    // Found by fuzz.lesson: the slice views' values were checked only when the step was shown.
    const std::string message = readError(oneStep(R"("text": "x", "view": {"slices": {"layout": "fou'-up"}})"));
    EXPECT_NE(message.find("\"slices.layout\" is \"fou'-up\""), std::string::npos) << message;
}
