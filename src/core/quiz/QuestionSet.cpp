#include "core/quiz/QuestionSet.hpp"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "core/io/JsonReader.hpp"
#include "core/util/Strings.hpp"
#include "core/util/TextFile.hpp"

namespace ves {

using nlohmann::json;

namespace {

constexpr const char* kFormatName = "vesalius-question-set";

} // namespace

std::string toString(QuizPlace place)
{
    switch (place) {
    case QuizPlace::View3d:
        return "3d";
    case QuizPlace::Slices:
        return "slices";
    case QuizPlace::Both:
        return "both";
    }
    return "both";
}

QuestionSet readQuestionSetJson(std::string_view text, const std::string& sourceName, Diagnostics& diagnostics)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw LoadError(sourceName + ": not a valid question set (malformed JSON: " + std::string(e.what()) + ")");
    }
    const json_reader::Reader r(sourceName, diagnostics);
    const auto fail = [&](const std::string& key, const std::string& problem) { r.fail(key, problem); };
    if (!j.is_object())
        throw LoadError(sourceName + ": not a question set (expected a JSON object with \"format\": \"" +
                        std::string(kFormatName) + "\")");
    r.checkKeys(j, "", {"format", "version", "title", "structures", "ask", "where", "questions"});
    if (!j.contains("format") || j["format"] != kFormatName)
        fail("format", std::string("must be \"") + kFormatName + "\"; not a Vesalius question set");
    if (!j.contains("version") || !j["version"].is_number_integer())
        fail("version", "is missing or not an integer");
    if (j["version"].get<long long>() > 1)
        fail("version", "is " + j["version"].dump() + "; this Vesalius reads question sets up to version 1");
    QuestionSet set;
    if (!j.contains("title") || !j["title"].is_string() || trimView(j["title"].get<std::string>()).empty())
        fail("title", "must be a non-empty string");
    set.title = j["title"].get<std::string>();
    if (!j.contains("structures") || !j["structures"].is_array() || j["structures"].empty())
        fail("structures", "must be a non-empty list of structure names");
    if (j["structures"].size() > kMaxQuestionSetStructures)
        fail("structures", "holds " + std::to_string(j["structures"].size()) + " names; at most " +
                               std::to_string(kMaxQuestionSetStructures));
    for (std::size_t i = 0; i < j["structures"].size(); ++i) {
        const json& name = j["structures"][i];
        if (!name.is_string() || trimView(name.get<std::string>()).empty())
            fail("structures[" + std::to_string(i) + "]", "must be a structure name (a non-empty string)");
        set.structures.push_back(trimmedString(name.get<std::string>()));
    }
    if (j.contains("ask")) {
        const std::string word = j["ask"].is_string() ? j["ask"].get<std::string>() : j["ask"].dump();
        if (word == "names")
            set.mode = QuizMode::Names;
        else if (word == "clicks")
            set.mode = QuizMode::Clicks;
        else if (word == "mixed")
            set.mode = QuizMode::Mixed;
        else
            fail("ask", "is " + word + "; expected names, clicks or mixed");
    }
    if (j.contains("where")) {
        const std::string word = j["where"].is_string() ? j["where"].get<std::string>() : j["where"].dump();
        for (const QuizPlace p : {QuizPlace::View3d, QuizPlace::Slices, QuizPlace::Both})
            if (word == toString(p))
                set.where = p;
        if (!set.where)
            fail("where", "is " + word + "; expected 3d, slices or both");
    }
    if (j.contains("questions")) {
        if (!j["questions"].is_number_integer() || j["questions"].get<long long>() < 1 ||
            j["questions"].get<long long>() > kMaxQuizQuestions)
            fail("questions", "must be a whole number from 1 to " + std::to_string(kMaxQuizQuestions));
        set.questionCount = j["questions"].get<int>();
    }
    return set;
}

std::string writeQuestionSetJson(const QuestionSet& set)
{
    json j = {{"format", kFormatName}, {"version", 1}, {"title", set.title}, {"structures", set.structures}};
    if (set.mode)
        j["ask"] = *set.mode == QuizMode::Names ? "names" : *set.mode == QuizMode::Clicks ? "clicks" : "mixed";
    if (set.where)
        j["where"] = toString(*set.where);
    if (set.questionCount)
        j["questions"] = *set.questionCount;
    return j.dump(2) + "\n";
}

QuestionSet loadQuestionSetFile(const std::filesystem::path& path, Diagnostics& diagnostics)
{
    return readQuestionSetJson(readTextFile(path, "question set", kMaxQuestionSetFileBytes), path.string(),
                               diagnostics);
}

std::vector<int> questionSetSegments(const QuestionSet& set, const Anatomy& anatomy, const Scene& scene,
                                     std::vector<std::string>& missing)
{
    std::set<int> segments;
    for (const std::string& name : set.structures) {
        try {
            for (const std::size_t s : segmentsMatching(anatomy, scene, name))
                if (s > 0)
                    segments.insert(static_cast<int>(s));
        } catch (const LoadError&) {
            missing.push_back(name);
        }
    }
    return {segments.begin(), segments.end()};
}

} // namespace ves
