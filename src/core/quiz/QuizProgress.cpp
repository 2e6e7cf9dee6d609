#include "core/quiz/QuizProgress.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/util/Strings.hpp"

namespace ves {

using nlohmann::json;

void QuizProgress::record(const std::string& key, bool correct)
{
    if (key.empty())
        return;
    const auto [it, added] = m_structures.try_emplace(key);
    StructureProgress& p = it->second;
    if (correct) {
        ++p.right;
        p.box = added ? 2 : std::min(p.box + 1, kProgressBoxes); // a first right answer: box 2
    } else {
        ++p.wrong;
        p.box = 1;
    }
    p.lastQuiz = m_quizzes;
}

const StructureProgress* QuizProgress::find(const std::string& key) const
{
    const auto it = m_structures.find(key);
    return it == m_structures.end() ? nullptr : &it->second;
}

bool QuizProgress::due(const StructureProgress& p) const
{
    const std::int64_t gap = (std::int64_t(1) << (std::clamp(p.box, 1, kProgressBoxes) - 1)) - 1;
    // The next quiz is number m_quizzes + 1; quizzes passed in between: m_quizzes - lastQuiz.
    return m_quizzes - p.lastQuiz >= gap;
}

int QuizProgress::dueCount() const
{
    return static_cast<int>(
        std::count_if(m_structures.begin(), m_structures.end(), [&](const auto& entry) { return due(entry.second); }));
}

std::string progressKey(const Scene& scene, const Anatomy& anatomy, int segment)
{
    if (segment <= 0 || static_cast<std::size_t>(segment) >= scene.segments.size())
        return {};
    const AnatomyLabel* label = anatomy.findLabel(scene.segments[static_cast<std::size_t>(segment)].labelValue);
    return label ? toLowerAscii(label->defaultCaption()) : std::string();
}

std::map<int, int> quizUrgency(const QuizProgress& progress, const Scene& scene, const Anatomy& anatomy)
{
    std::map<int, int> urgency;
    for (std::size_t s = 1; s < scene.segments.size(); ++s) {
        const StructureProgress* p = progress.find(progressKey(scene, anatomy, static_cast<int>(s)));
        if (p)
            urgency[static_cast<int>(s)] = progress.due(*p) ? kProgressBoxes + 1 - p->box : -p->box;
    }
    return urgency;
}

std::string writeQuizProgressJson(const QuizProgress& progress)
{
    json structures = json::object();
    for (const auto& [key, p] : progress.structures())
        structures[key] = {{"box", p.box}, {"right", p.right}, {"wrong", p.wrong}, {"last_quiz", p.lastQuiz}};
    return json{{"version", 1}, {"quizzes", progress.quizzes()}, {"structures", structures}}.dump();
}

QuizProgress readQuizProgressJson(std::string_view text, const std::string& sourceName)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw LoadError(sourceName + ": not valid quiz progress (malformed JSON: " + std::string(e.what()) + ")");
    }
    const auto fail = [&](const std::string& key, const std::string& problem) {
        throw LoadError(sourceName + ": \"" + key + "\" " + problem);
    };
    const auto integer = [&](const json& object, const char* key, const std::string& path, std::int64_t lo,
                             std::int64_t hi) {
        if (!object.contains(key) || !object[key].is_number_integer())
            fail(path + key, "is missing or not an integer");
        const std::int64_t v = object[key].get<std::int64_t>();
        if (v < lo || v > hi)
            fail(path + key, "is " + std::to_string(v) + ", outside " + std::to_string(lo) + ".." + std::to_string(hi));
        return v;
    };
    if (!j.is_object())
        fail("", "must be an object");
    if (integer(j, "version", "", 1, 1000) > 1)
        fail("version", "is newer than this Vesalius reads (1)");
    const std::int64_t quizzes = integer(j, "quizzes", "", 0, std::int64_t(1) << 40);
    if (!j.contains("structures") || !j["structures"].is_object())
        fail("structures", "is missing or not an object");
    if (j["structures"].size() > kMaxProgressStructures)
        fail("structures", "holds too many structures");
    std::map<std::string, StructureProgress> read;
    for (const auto& [key, value] : j["structures"].items()) {
        const std::string path = "structures." + key + ".";
        if (key.empty() || !value.is_object())
            fail(path.substr(0, path.size() - 1), "must be an object under a structure's name");
        StructureProgress p;
        p.box = static_cast<int>(integer(value, "box", path, 1, kProgressBoxes));
        p.right = static_cast<int>(integer(value, "right", path, 0, 1 << 30));
        p.wrong = static_cast<int>(integer(value, "wrong", path, 0, 1 << 30));
        p.lastQuiz = integer(value, "last_quiz", path, 0, quizzes);
        read.emplace(key, p);
    }
    return QuizProgress(quizzes, std::move(read));
}

} // namespace ves
