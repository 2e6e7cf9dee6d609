#include "core/lesson/Lesson.hpp"

#include <array>
#include <set>

#include <nlohmann/json.hpp>

#include "core/Resources.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/JsonReader.hpp"
#include "core/io/SessionFile.hpp"
#include "core/util/Strings.hpp"
#include "core/util/TextFile.hpp"

namespace ves {

using nlohmann::json;

namespace {

constexpr const char* kFormatName = "vesalius-lesson";
// Texts longer than this are not a step a student reads beside the view.
constexpr std::size_t kMaxTextBytes = 20000;
constexpr std::size_t kMaxNames = 1000; // per list of a step

// The built-in lessons, in the order offered (embedded from anatomy/lessons/).
constexpr std::array kBuiltInFiles{"lessons/upper-abdomen.json", "lessons/digestive-tract.json",
                                   "lessons/urinary-system.json", "lessons/great-vessels.json", "lessons/chest.json"};

// The camera directions of "from": the menu's words and the anatomical ones.
const std::array<std::pair<const char*, StandardView>, 6> kFromWords{{{"front", StandardView::Anterior},
                                                                      {"back", StandardView::Posterior},
                                                                      {"left", StandardView::Left},
                                                                      {"right", StandardView::Right},
                                                                      {"top", StandardView::Superior},
                                                                      {"bottom", StandardView::Inferior}}};

std::optional<StandardView> fromWord(const std::string& word)
{
    for (const auto& [name, view] : kFromWords)
        if (word == name)
            return view;
    return standardViewFromString(word);
}

std::string wordOf(StandardView view)
{
    for (const auto& [name, v] : kFromWords)
        if (v == view)
            return name;
    return toString(view);
}

// The shared reader (core/io/JsonReader.hpp) with the two kinds of value lessons add: texts that
// may be required and have a length limit, and lists of structure names.
class Reader : public json_reader::Reader {
public:
    using json_reader::Reader::Reader;

    std::string text(const json& object, const std::string& key, const std::string& path, bool required,
                     std::size_t maxBytes = 1000) const
    {
        if (!object.contains(key)) {
            if (required)
                fail(path + key, "is missing");
            return {};
        }
        if (!object[key].is_string())
            fail(path + key, "must be a string, got " + std::string(object[key].type_name()));
        std::string s = object[key].get<std::string>();
        if (required && trimView(s).empty())
            fail(path + key, "is empty");
        if (s.size() > maxBytes)
            fail(path + key, "is " + std::to_string(s.size()) + " bytes long; at most " + std::to_string(maxBytes));
        return s;
    }

    std::vector<std::string> names(const json& object, const std::string& key, const std::string& path) const
    {
        std::vector<std::string> out;
        if (!object.contains(key))
            return out;
        const json& list = object[key];
        if (list.is_string()) // one name without brackets
            return {list.get<std::string>()};
        if (!list.is_array())
            fail(path + key, "must be a list of structure names");
        if (list.size() > kMaxNames)
            fail(path + key, "holds " + std::to_string(list.size()) + " names; at most " + std::to_string(kMaxNames));
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (!list[i].is_string() || trimView(list[i].get<std::string>()).empty())
                fail(path + key + "[" + std::to_string(i) + "]", "must be a structure name (a non-empty string)");
            out.push_back(list[i].get<std::string>());
        }
        return out;
    }
};

LessonStep readStep(const Reader& r, const json& s, const std::string& path, const std::string& sourceName)
{
    r.checkKeys(
        s, path,
        {"title", "text", "view", "others", "visible", "ghosted", "hidden", "select", "from", "frame", "question"});
    const std::string prefix = path + ".";
    LessonStep step;
    step.title = r.text(s, "title", prefix, false);
    step.text = r.text(s, "text", prefix, true, kMaxTextBytes);
    if (s.contains("view")) {
        json view = s["view"];
        if (!view.is_object())
            r.fail(prefix + "view", "must be an object in the session format");
        view.erase("version");
        // Validated now, so that a bad step is found when the lesson is opened: the session object
        // applied to a scene holding a segment for each label value it names checks every value.
        json probe = view;
        probe["version"] = 1;
        Scene scratch;
        std::set<std::int64_t> labels;
        if (view.contains("segments") && view["segments"].is_array() && view["segments"].size() <= kMaxSessionSegments)
            for (const json& entry : view["segments"])
                if (entry.is_object() && entry.contains("label") && entry["label"].is_number_integer() &&
                    labels.insert(entry["label"].get<std::int64_t>()).second) {
                    SegmentState state;
                    state.labelValue = entry["label"].get<std::int64_t>();
                    scratch.segments.push_back(state);
                }
        Diagnostics ignored;
        SliceViewState scratchSlices; // so that the slice views' values are checked too
        applySessionJson(scratch, probe.dump(), sourceName + " " + prefix + "view", ignored, nullptr, &scratchSlices);
        step.viewJson = view.dump();
    }
    if (s.contains("others")) {
        const std::string word = r.text(s, "others", prefix, true);
        step.others = segmentVisibilityFromString(word);
        if (!step.others)
            r.fail(prefix + "others", "is \"" + word + "\"; expected visible, ghosted or hidden");
    }
    step.visible = r.names(s, "visible", prefix);
    step.ghosted = r.names(s, "ghosted", prefix);
    step.hidden = r.names(s, "hidden", prefix);
    step.select = r.text(s, "select", prefix, false);
    if (s.contains("from")) {
        const std::string word = r.text(s, "from", prefix, true);
        step.from = fromWord(word);
        if (!step.from)
            r.fail(prefix + "from", "is \"" + word + "\"; expected front, back, left, right, top or bottom");
    }
    step.frame = r.names(s, "frame", prefix);
    if (s.contains("question")) {
        const json& q = s["question"];
        r.checkKeys(q, prefix + "question", {"ask", "answer", "explanation"});
        step.question = LessonQuestion{r.text(q, "ask", prefix + "question.", true),
                                       r.text(q, "answer", prefix + "question.", true),
                                       r.text(q, "explanation", prefix + "question.", false, kMaxTextBytes)};
    }
    return step;
}

json stepJson(const LessonStep& step)
{
    json s = json::object();
    if (!step.title.empty())
        s["title"] = step.title;
    s["text"] = step.text;
    if (!step.viewJson.empty())
        s["view"] = json::parse(step.viewJson);
    if (step.others)
        s["others"] = toString(*step.others);
    const auto list = [&](const char* key, const std::vector<std::string>& names) {
        if (!names.empty())
            s[key] = names;
    };
    list("visible", step.visible);
    list("ghosted", step.ghosted);
    list("hidden", step.hidden);
    if (!step.select.empty())
        s["select"] = step.select;
    if (step.from)
        s["from"] = wordOf(*step.from);
    list("frame", step.frame);
    if (step.question) {
        s["question"] = {{"ask", step.question->ask}, {"answer", step.question->answer}};
        if (!step.question->explanation.empty())
            s["question"]["explanation"] = step.question->explanation;
    }
    return s;
}

} // namespace

Lesson readLessonJson(std::string_view text, const std::string& sourceName, Diagnostics& diagnostics)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) { // malformed JSON, invalid UTF-8, numbers out of range
        throw LoadError(sourceName + ": not a valid lesson file (malformed JSON: " + std::string(e.what()) + ")");
    }
    Diagnostics local;
    const Reader r(sourceName, local);
    if (!j.is_object())
        throw LoadError(sourceName + ": not a lesson file (expected a JSON object with \"format\": \"" +
                        std::string(kFormatName) + "\")");
    r.checkKeys(j, "", {"format", "version", "id", "title", "summary", "steps"});
    if (!j.contains("format") || j["format"] != kFormatName)
        r.fail("format", std::string("must be \"") + kFormatName + "\"; not a Vesalius lesson file");
    if (!j.contains("version") || !j["version"].is_number_integer())
        r.fail("version", "is missing or not an integer");
    if (j["version"].get<long long>() > kLessonFormatVersion)
        r.fail("version", "is " + j["version"].dump() + "; this Vesalius reads lessons up to version " +
                              std::to_string(kLessonFormatVersion) + " (update Vesalius)");
    Lesson lesson;
    lesson.title = r.text(j, "title", "", true);
    lesson.id = j.contains("id") ? r.text(j, "id", "", true) : lessonIdFromTitle(lesson.title);
    if (!validLessonId(lesson.id))
        r.fail("id", "is \"" + lesson.id + "\"; an id is 1-64 characters of a-z, 0-9 and '-'");
    lesson.summary = r.text(j, "summary", "", false, kMaxTextBytes);
    if (!j.contains("steps") || !j["steps"].is_array() || j["steps"].empty())
        r.fail("steps", "must be a non-empty list of steps");
    const json& steps = j["steps"];
    if (steps.size() > kMaxLessonSteps)
        r.fail("steps", "holds " + std::to_string(steps.size()) + " steps; a lesson has at most " +
                            std::to_string(kMaxLessonSteps));
    for (std::size_t i = 0; i < steps.size(); ++i)
        lesson.steps.push_back(readStep(r, steps[i], "steps[" + std::to_string(i) + "]", sourceName));
    for (std::string& w : local.warnings)
        diagnostics.warn(std::move(w));
    return lesson;
}

std::string writeLessonJson(const Lesson& lesson)
{
    json j = {{"format", kFormatName}, {"version", kLessonFormatVersion}, {"id", lesson.id}, {"title", lesson.title}};
    if (!lesson.summary.empty())
        j["summary"] = lesson.summary;
    j["steps"] = json::array();
    for (const LessonStep& step : lesson.steps)
        j["steps"].push_back(stepJson(step));
    return j.dump(2) + "\n";
}

Lesson loadLessonFile(const std::filesystem::path& path, Diagnostics& diagnostics)
{
    return readLessonJson(readTextFile(path, "lesson file", kMaxLessonFileBytes), path.string(), diagnostics);
}

void saveLessonFile(const Lesson& lesson, const std::filesystem::path& path)
{
    writeFileAtomically(path, writeLessonJson(lesson));
}

const std::vector<Lesson>& builtInLessons()
{
    static const std::vector<Lesson> lessons = [] {
        std::vector<Lesson> out;
        for (const char* file : kBuiltInFiles) {
            Diagnostics ignored; // the data tests check that the built-in files are clean
            out.push_back(readLessonJson(anatomyResource(file), std::string("built-in ") + file, ignored));
        }
        return out;
    }();
    return lessons;
}

const Lesson* findLesson(const std::vector<Lesson>& lessons, std::string_view id)
{
    for (const Lesson& lesson : lessons)
        if (lesson.id == id)
            return &lesson;
    return nullptr;
}

bool validLessonId(std::string_view id)
{
    if (id.empty() || id.size() > 64)
        return false;
    for (const char c : id)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'))
            return false;
    return true;
}

std::string lessonIdFromTitle(std::string_view title)
{
    std::string id;
    for (const char c : title) {
        const char lower = lowerAscii(c);
        if ((lower >= 'a' && lower <= 'z') || (lower >= '0' && lower <= '9'))
            id += lower;
        else if (!id.empty() && id.back() != '-')
            id += '-';
        if (id.size() == 64)
            break;
    }
    while (!id.empty() && id.back() == '-')
        id.pop_back();
    return id.empty() ? "lesson" : id;
}

std::vector<LessonTextPart> parseLessonText(std::string_view text)
{
    std::vector<LessonTextPart> parts;
    const auto addPlain = [&](std::string_view s) {
        if (s.empty())
            return;
        if (!parts.empty() && parts.back().target.empty())
            parts.back().text += s;
        else
            parts.push_back({std::string(s), {}});
    };
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t open = text.find("[[", pos);
        if (open == std::string_view::npos)
            break;
        const std::size_t close = text.find("]]", open + 2);
        if (close == std::string_view::npos)
            break;
        const std::string_view inner = text.substr(open + 2, close - open - 2);
        const std::size_t bar = inner.find('|');
        const std::string target = trimmedString(inner.substr(0, bar));
        const std::string shown = bar == std::string_view::npos ? target : trimmedString(inner.substr(bar + 1));
        addPlain(text.substr(pos, open - pos));
        if (target.empty() || shown.empty() || inner.find("[[") != std::string_view::npos)
            addPlain(text.substr(open, close + 2 - open)); // not a link: shown as written
        else
            parts.push_back({shown, target});
        pos = close + 2;
    }
    addPlain(text.substr(pos));
    return parts;
}

std::string plainLessonText(std::string_view text)
{
    std::string out;
    for (const LessonTextPart& part : parseLessonText(text))
        out += part.text;
    return out;
}

} // namespace ves
