// The built-in lessons (anatomy/lessons/) as data: every file built in and clean, at least four
// lessons with unique ids, and on the embedded phantom every name of every step found, every text
// long enough to teach, every question answerable (its answer shown, not ghosted or hidden), no
// structure in two lists of a step, and every selected structure shown.
#include <algorithm>
#include <filesystem>
#include <set>

#include "TestUtil.hpp"
#include "core/Resources.hpp"
#include "core/lesson/LessonPlayback.hpp"
#include "core/phantom/Phantom.hpp"

using namespace ves;

TEST(BuiltInLessons, EveryFileIsBuiltInAndClean)
{
    const std::vector<Lesson>& lessons = builtInLessons();
    EXPECT_GE(lessons.size(), 4u);
    std::set<std::string> ids, files;
    for (const Lesson& lesson : lessons) {
        EXPECT_TRUE(ids.insert(lesson.id).second) << "two lessons are called " << lesson.id;
        files.insert(lesson.id + ".json"); // the file is named after its id
        Diagnostics d;
        const std::string path = "lessons/" + lesson.id + ".json";
        const std::string_view text = anatomyResource(path);
        ASSERT_FALSE(text.empty()) << path << " is not embedded under its id";
        EXPECT_EQ(readLessonJson(text, path, d), lesson);
        EXPECT_TRUE(d.warnings.empty()) << path << ": " << d.warnings.front();
        EXPECT_FALSE(lesson.summary.empty()) << lesson.id;
        EXPECT_EQ(findLesson(lessons, lesson.id), &lesson);
    }
    EXPECT_EQ(findLesson(lessons, "no-such-lesson"), nullptr);
    for (const auto& entry : std::filesystem::directory_iterator(VES_TEST_SOURCE_DIR "/../anatomy/lessons"))
        EXPECT_TRUE(files.count(entry.path().filename().string()))
            << entry.path() << " is in anatomy/lessons/ but not built in";
}

TEST(BuiltInLessons, EveryStepWorksOnThePhantom)
{
    const PhantomData phantom = generatePhantom(4.0);
    Scene base = Scene::forData(&phantom.labels, phantom.anatomy);
    const std::vector<WorldBox> bounds = segmentWorldBounds(phantom.labels);
    LessonData data;
    data.anatomy = &phantom.anatomy;
    data.segmentBounds = &bounds;
    data.radiusMm = 400.0;
    data.aspect = 1.6;
    const auto found = [&](const std::string& name) { return !lessonSegments(phantom.anatomy, base, name).empty(); };
    for (const Lesson& lesson : builtInLessons()) {
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            const LessonStep& step = lesson.steps[k];
            const std::string where = lesson.id + " step " + std::to_string(k + 1);
            Diagnostics d;
            Scene scene = base;
            applyLessonStep(step, data, base, SliceViewState{}, scene, nullptr, where, d);
            EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
            EXPECT_GE(plainLessonText(step.text).size(), 80u) << where << " says too little";
            EXPECT_FALSE(step.title.empty()) << where;
            for (const LessonTextPart& part : parseLessonText(step.text)) {
                if (!part.target.empty()) {
                    EXPECT_TRUE(found(part.target)) << where << " links \"" << part.target << "\"";
                }
            }
            std::set<std::string> named;
            for (const auto* list : {&step.visible, &step.ghosted, &step.hidden})
                for (const std::string& name : *list)
                    EXPECT_TRUE(named.insert(name).second) << where << " names \"" << name << "\" twice";
            for (const std::size_t s : lessonSegments(phantom.anatomy, scene, step.select)) {
                EXPECT_EQ(scene.segments[s].visibility, SegmentVisibility::Visible)
                    << where << " selects \"" << step.select << "\" but does not show it";
            }
            if (step.question) {
                const std::vector<std::size_t> answer = lessonSegments(phantom.anatomy, scene, step.question->answer);
                EXPECT_FALSE(answer.empty()) << where;
                for (const std::size_t s : answer)
                    EXPECT_EQ(scene.segments[s].visibility, SegmentVisibility::Visible)
                        << where << ": the answer \"" << step.question->answer << "\" cannot be clicked";
                EXPECT_TRUE(answersLessonQuestion(*step.question, phantom.anatomy, scene,
                                                  answer.empty() ? -1 : static_cast<int>(answer.front())));
            }
            EXPECT_FALSE(step.frame.empty() && !step.from) << where << " leaves the camera where it was";
        }
    }
}
