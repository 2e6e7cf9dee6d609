#include "core/io/SessionFile.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "core/SettingRanges.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/JsonReader.hpp"
#include "core/io/SessionCuts.hpp"
#include "core/model/RenderSettingsSchema.hpp"
#include "core/util/Strings.hpp"
#include "core/util/TextFile.hpp"

namespace ves {

using nlohmann::json;

namespace {

using JsonReader = json_reader::Reader;
using json_reader::summarize;

const std::array<NumericRange, 3> kColor{ranges::kColorComponent, ranges::kColorComponent, ranges::kColorComponent};

constexpr int kVersion = 1;

json vec(const glm::dvec3& v)
{
    return {v.x, v.y, v.z};
}
json vec(const glm::vec3& v)
{
    return {v.x, v.y, v.z};
}

// One setting's JSON value: a number, true/false, the choice's word or [r, g, b].
json settingJson(const SettingField& f, const RenderSettings& s)
{
    switch (f.kind) {
    case SettingKind::Number:
        return f.get(s);
    case SettingKind::Toggle:
        return f.get(s) != 0.0;
    case SettingKind::Choice:
        return f.valueText(s);
    case SettingKind::Color:
        return vec(f.getColor(s));
    }
    return nullptr;
}

// Every setting of the schema (core/model/RenderSettingsSchema.hpp) under its key.
json settingsJson(const RenderSettings& s)
{
    json j = json::object();
    for (const SettingField& f : renderSettingFields())
        j[std::string(f.key)] = settingJson(f, s);
    for (const SettingGroup& g : renderSettingGroups()) {
        json members = g.sessionArray ? json::array() : json::object();
        for (const SettingField& f : g.members)
            if (g.sessionArray)
                members.push_back(settingJson(f, s));
            else
                members[std::string(f.key)] = settingJson(f, s);
        j[std::string(g.key)] = members;
    }
    return j;
}

// Reads one setting of object `s` onto `o`; `path` is the key's prefix in messages ("settings.").
void readSetting(const JsonReader& r, const json& s, const std::string& path, const SettingField& f, RenderSettings& o)
{
    const std::string key(f.key);
    switch (f.kind) {
    case SettingKind::Number:
        f.set(o, r.number(s, key, path, f.range, f.get(o)));
        return;
    case SettingKind::Toggle:
        f.set(o, r.boolean(s, key, path, f.get(o) != 0.0) ? 1.0 : 0.0);
        return;
    case SettingKind::Choice: {
        const std::string word = r.string(s, key, path, f.valueText(o));
        const SettingChoice* choice = f.choiceByWord(word);
        if (!choice)
            r.fail(path + key, "is \"" + word + "\"; expected " + f.choiceWords());
        f.set(o, choice->value);
        return;
    }
    case SettingKind::Color:
        f.setColor(o, glm::vec3(r.vector3(s, key, path, glm::dvec3(f.getColor(o)), {f.range, f.range, f.range})));
        return;
    }
}

// Reads the "settings" object `s` onto `o`; throws (through `r`) before returning on a bad value, so
// callers apply `o` only when this returns.
void readSettings(const JsonReader& r, const json& s, RenderSettings& o)
{
    std::set<std::string> known;
    for (const SettingField& f : renderSettingFields())
        known.emplace(f.key);
    for (const SettingGroup& g : renderSettingGroups())
        known.emplace(g.key);
    r.checkKeys(s, "settings", known);
    for (const SettingField& f : renderSettingFields())
        readSetting(r, s, "settings.", f, o);
    for (const SettingGroup& g : renderSettingGroups()) {
        const std::string key(g.key);
        if (!s.contains(key))
            continue;
        if (g.sessionArray) {
            // Only arrays of three members exist (the silhouette's s1, s2, p).
            std::array<NumericRange, 3> memberRanges;
            glm::dvec3 fallback;
            for (std::size_t i = 0; i < 3; ++i) {
                memberRanges[i] = g.members[i].range;
                fallback[static_cast<int>(i)] = g.members[i].get(o);
            }
            const glm::dvec3 v = r.vector3(s, key, "settings.", fallback, memberRanges);
            for (std::size_t i = 0; i < 3; ++i)
                g.members[i].set(o, v[static_cast<int>(i)]);
        } else {
            const json& members = s[key];
            std::set<std::string> memberKeys;
            for (const SettingField& f : g.members)
                memberKeys.emplace(f.key);
            r.checkKeys(members, "settings." + key, memberKeys);
            for (const SettingField& f : g.members)
                readSetting(r, members, "settings." + key + ".", f, o);
        }
    }
}

// The structures of a data set by name, for matching a session saved on other data: lower-case
// default caption first, then every localized caption and synonym (TotalSegmentator class names
// are synonyms). Only structures present in the scene's label map are found.
class StructureNames {
public:
    StructureNames(const Scene& scene, const Anatomy* anatomy)
    {
        if (!anatomy || !scene.segmented)
            return;
        std::unordered_map<std::int64_t, int> segmentOfValue;
        for (std::size_t s = 1; s < scene.segments.size(); ++s)
            segmentOfValue.emplace(scene.segments[s].labelValue, static_cast<int>(s));
        const auto add = [&](const AnatomyLabel& label, const std::string& name) {
            const auto it = segmentOfValue.find(label.id);
            if (it != segmentOfValue.end() && !name.empty())
                m_segments.emplace(toLowerAscii(name), it->second); // the first claim of a name wins
        };
        anatomy->forEachLabel([&](const AnatomyLabel& label) { add(label, label.defaultCaption()); });
        anatomy->forEachLabel([&](const AnatomyLabel& label) {
            for (const auto& [language, caption] : label.caption)
                add(label, caption);
            for (const std::string& synonym : label.allSynonyms())
                add(label, synonym);
        });
        m_available = true;
    }

    // Whether the data names its structures (a description and a label map).
    bool available() const { return m_available; }
    // Segment of the structure called `name` (case-insensitive), or -1.
    int segmentNamed(const std::string& name) const
    {
        const auto it = m_segments.find(toLowerAscii(name));
        return it == m_segments.end() ? -1 : it->second;
    }

private:
    std::unordered_map<std::string, int> m_segments;
    bool m_available = false;
};

// The slice views' state as the session's "slices" object.
json slicesJson(const SliceViewState& s)
{
    return {{"layout", toString(s.layout)},
            {"large_slice", toString(s.largeSlice)},
            {"crosshair_mm", s.crosshairMm ? vec(*s.crosshairMm) : json(nullptr)},
            {"window_width_hu", s.window.widthHu},
            {"window_level_hu", s.window.levelHu},
            {"labels", toString(s.labels)},
            {"planes_in_3d", s.planesIn3d},
            {"leader_labels",
             {{"axial", s.leaderLabels[0]}, {"coronal", s.leaderLabels[1]}, {"sagittal", s.leaderLabels[2]}}}};
}

// Reads "slices" into `out` (the fields it holds), failing on a bad value.
void readSlices(const JsonReader& r, const json& j, SliceViewState& out)
{
    r.checkKeys(j, "slices",
                {"layout", "large_slice", "crosshair_mm", "window_width_hu", "window_level_hu", "labels",
                 "planes_in_3d", "leader_labels"});
    const std::string layout = r.string(j, "layout", "slices.", toString(out.layout));
    const std::optional<ViewLayout> l = viewLayoutFromString(layout);
    if (!l)
        r.fail("slices.layout", "is \"" + layout + "\"; expected 3d, four-up or one-slice");
    out.layout = *l;
    const std::string large = r.string(j, "large_slice", "slices.", toString(out.largeSlice));
    const std::optional<SliceOrientation> o = sliceOrientationFromString(large);
    if (!o)
        r.fail("slices.large_slice", "is \"" + large + "\"; expected axial, coronal or sagittal");
    out.largeSlice = *o;
    if (j.contains("crosshair_mm")) {
        if (j["crosshair_mm"].is_null())
            out.crosshairMm.reset();
        else
            out.crosshairMm = r.vector3(j, "crosshair_mm", "slices.", glm::dvec3(0.0),
                                        {ranges::kCameraTargetMm, ranges::kCameraTargetMm, ranges::kCameraTargetMm});
    }
    const NumericRange width{kMinWindowWidthHu, kMaxWindowWidthHu, "HU"};
    const NumericRange level{-kMaxWindowLevelHu, kMaxWindowLevelHu, "HU"};
    out.window.widthHu = r.number(j, "window_width_hu", "slices.", width, out.window.widthHu);
    out.window.levelHu = r.number(j, "window_level_hu", "slices.", level, out.window.levelHu);
    const std::string labels = r.string(j, "labels", "slices.", toString(out.labels));
    const std::optional<SliceLabelMode> m = sliceLabelModeFromString(labels);
    if (!m)
        r.fail("slices.labels", "is \"" + labels + "\"; expected fill, outline or none");
    out.labels = *m;
    out.planesIn3d = r.boolean(j, "planes_in_3d", "slices.", out.planesIn3d);
    if (j.contains("leader_labels")) {
        const json& leader = j["leader_labels"];
        r.checkKeys(leader, "slices.leader_labels", {"axial", "coronal", "sagittal"});
        for (const SliceOrientation view : kSliceOrientations) {
            const auto i = static_cast<std::size_t>(view);
            out.leaderLabels[i] = r.boolean(leader, toString(view), "slices.leader_labels.", out.leaderLabels[i]);
        }
    }
}

} // namespace

std::string writeSessionJson(const Scene& scene, const Anatomy* anatomy, const SliceViewState* slices,
                             const std::vector<Lesson>* lessons)
{
    json j;
    j["version"] = kVersion;
    const Camera& c = scene.camera;
    j["camera"] = {{"target_mm", vec(c.targetMm)},
                   {"distance_mm", c.distanceMm},
                   {"orientation_wxyz", {c.orientation.w, c.orientation.x, c.orientation.y, c.orientation.z}},
                   {"fov_y_degrees", c.fovYDegrees}};
    j["settings"] = settingsJson(scene.settings);
    j["cuts"] = cutsJson(scene.cuts);
    j["lens"] = {{"enabled", scene.lens.enabled},
                 {"centre", {scene.lens.centre.x, scene.lens.centre.y}},
                 {"radius", scene.lens.radius},
                 {"soft_width", scene.lens.softWidth}};
    if (slices)
        j["slices"] = slicesJson(*slices);
    if (lessons && !lessons->empty()) {
        j["lessons"] = json::array();
        for (const Lesson& lesson : *lessons)
            j["lessons"].push_back(json::parse(writeLessonJson(lesson)));
    }
    // The structure's default caption, by which another data set finds it; none for the unlabelled
    // tissue (label 0, the same in every label map) and for values the description does not name.
    const auto described = anatomy ? anatomy->labelIndex() : std::unordered_map<std::int64_t, const AnatomyLabel*>{};
    const auto nameOf = [&](const SegmentState& seg) -> const std::string* {
        if (!anatomy || seg.labelValue == 0 || !scene.segmented)
            return nullptr;
        const auto it = described.find(seg.labelValue);
        const AnatomyLabel* label = it != described.end() ? it->second : nullptr;
        return label && !label->defaultCaption().empty() ? &label->defaultCaption() : nullptr;
    };
    const bool selected = scene.selectedSegment >= 0 && scene.selectedSegment < static_cast<int>(scene.segments.size());
    j["selected_label"] =
        selected ? json(scene.segments[static_cast<std::size_t>(scene.selectedSegment)].labelValue) : json(nullptr);
    if (selected)
        if (const std::string* name = nameOf(scene.segments[static_cast<std::size_t>(scene.selectedSegment)]))
            j["selected_name"] = *name;
    if (!scene.pins.empty()) {
        j["pins"] = json::array();
        for (const Pin& pin : scene.pins) {
            json entry = {{"position_mm", vec(pin.positionMm)}, {"note", pin.note}, {"label", pin.labelValue}};
            const int s = pin.labelValue != 0 ? scene.segmentOfLabel(pin.labelValue) : -1;
            if (s > 0)
                if (const std::string* name = nameOf(scene.segments[static_cast<std::size_t>(s)]))
                    entry["name"] = *name;
            j["pins"].push_back(std::move(entry));
        }
    }
    j["segments"] = json::array();
    for (const SegmentState& seg : scene.segments) {
        json entry = {{"label", seg.labelValue},
                      {"visibility", toString(seg.visibility)},
                      {"importance", seg.importance},
                      {"color", vec(seg.color)},
                      {"opacity_per_mm", seg.opacityPerMm}};
        if (const std::string* name = nameOf(seg))
            entry["name"] = *name;
        j["segments"].push_back(std::move(entry));
    }
    return j.dump(2) + "\n";
}

void applySessionJson(Scene& scene, std::string_view text, const std::string& sourceName, Diagnostics& diagnostics,
                      const Anatomy* anatomy, SliceViewState* slices, std::vector<Lesson>* lessons)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) { // parse_error, and out_of_range for numbers like 1e999
        throw LoadError(sourceName + ": not a valid session file (malformed JSON: " + std::string(e.what()) + ")");
    }
    Diagnostics local;
    const JsonReader r(sourceName, local);
    r.checkKeys(j, "",
                {"version", "camera", "settings", "lens", "cuts", "selected_label", "selected_name", "segments",
                 "slices", "lessons", "pins"});
    if (!j.contains("version") || !j["version"].is_number_integer())
        r.fail("version", "is missing or not an integer; not a Vesalius session file");
    if (j["version"].get<long long>() > kVersion)
        r.fail("version", "is " + j["version"].dump() + "; this Vesalius reads sessions up to version " +
                              std::to_string(kVersion) + " (update Vesalius)");
    Scene next = scene; // validated copy; assigned only when everything is read
    if (j.contains("camera")) {
        const json& c = j["camera"];
        r.checkKeys(c, "camera", {"target_mm", "distance_mm", "orientation_wxyz", "fov_y_degrees"});
        next.camera.targetMm = r.vector3(c, "target_mm", "camera.", scene.camera.targetMm,
                                         {ranges::kCameraTargetMm, ranges::kCameraTargetMm, ranges::kCameraTargetMm});
        next.camera.distanceMm =
            r.number(c, "distance_mm", "camera.", ranges::kCameraDistanceMm, scene.camera.distanceMm);
        next.camera.fovYDegrees =
            r.number(c, "fov_y_degrees", "camera.", ranges::kFieldOfViewDegrees, scene.camera.fovYDegrees);
        if (c.contains("orientation_wxyz")) {
            const json& q = c["orientation_wxyz"];
            if (!q.is_array() || q.size() != 4 ||
                !std::all_of(q.begin(), q.end(), [](const json& v) { return v.is_number(); }))
                r.fail("camera.orientation_wxyz", "must be an array of four numbers");
            const glm::dquat quat(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
            const double len = glm::length(quat);
            if (!std::isfinite(len) || len < 1e-6)
                r.fail("camera.orientation_wxyz", "is not a rotation (zero or non-finite quaternion)");
            next.camera.orientation = glm::normalize(quat);
        }
    }
    if (j.contains("settings"))
        readSettings(r, j["settings"], next.settings);
    SliceViewState nextSlices = slices ? *slices : SliceViewState{};
    if (j.contains("slices") && slices)
        readSlices(r, j["slices"], nextSlices);
    std::optional<std::vector<Lesson>> nextLessons;
    if (j.contains("lessons") && lessons) {
        if (!j["lessons"].is_array())
            r.fail("lessons", "must be a list of lessons");
        nextLessons.emplace();
        for (std::size_t i = 0; i < j["lessons"].size(); ++i)
            nextLessons->push_back(
                readLessonJson(j["lessons"][i].dump(), sourceName + " lessons[" + std::to_string(i) + "]", local));
    }
    if (j.contains("cuts"))
        next.cuts = readCutsJson(j["cuts"], next.cuts, sourceName, local);
    if (j.contains("lens")) {
        const json& l = j["lens"];
        r.checkKeys(l, "lens", {"enabled", "centre", "radius", "soft_width"});
        next.lens.enabled = r.boolean(l, "enabled", "lens.", next.lens.enabled);
        if (l.contains("centre")) {
            const json& c = l["centre"];
            if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
                r.fail("lens.centre", "must be an array of two numbers");
            next.lens.centre = {c[0].get<double>(), c[1].get<double>()};
            for (int i = 0; i < 2; ++i)
                if (!ranges::kLensCentre.contains(next.lens.centre[i]))
                    r.fail("lens.centre",
                           "holds " + c.dump() + "; element " + std::to_string(i + 1) + " " +
                               outsideRangeMessage(c[static_cast<std::size_t>(i)].dump(), ranges::kLensCentre));
        }
        next.lens.radius = r.number(l, "radius", "lens.", ranges::kLensRadius, next.lens.radius);
        next.lens.softWidth = r.number(l, "soft_width", "lens.", ranges::kLensSoftWidth, next.lens.softWidth);
    }
    const StructureNames names(next, anatomy);
    if (j.contains("segments")) {
        const json& segs = j["segments"];
        if (!segs.is_array())
            r.fail("segments", "must be an array");
        if (segs.size() > kMaxSessionSegments)
            r.fail("segments", "holds " + std::to_string(segs.size()) + " entries; a scene has at most " +
                                   std::to_string(kMaxSessionSegments) + " segments");
        std::size_t index = 0;
        // Structures not in the loaded data, reported once: by name, and label values of entries
        // without one.
        std::vector<std::string> absentNames, absentLabels;
        for (const json& s : segs) {
            const std::string path = "segments[" + std::to_string(index++) + "].";
            r.checkKeys(s, path.substr(0, path.size() - 1),
                        {"label", "name", "visibility", "importance", "color", "opacity_per_mm"});
            if (!s.contains("label") || !s["label"].is_number_integer())
                r.fail(path + "label", "is missing or not an integer");
            const std::string name = r.string(s, "name", path, "");
            // By name when both the session and the data name their structures: label values
            // differ between data sets (liver is 5 in one and 1 in another). Old sessions and the
            // unlabelled tissue (label 0 everywhere) by value.
            const bool byName = !name.empty() && names.available();
            const int segment = byName ? names.segmentNamed(name) : next.segmentOfLabel(s["label"].get<std::int64_t>());
            if (segment < 0) {
                (byName ? absentNames : absentLabels).push_back(byName ? name : s["label"].dump());
                continue;
            }
            SegmentState& state = next.segments[static_cast<std::size_t>(segment)];
            const std::string vis = r.string(s, "visibility", path, toString(state.visibility));
            const auto v = segmentVisibilityFromString(vis);
            if (!v)
                r.fail(path + "visibility", "is \"" + vis + "\"; expected visible, ghosted or hidden");
            state.visibility = *v;
            state.importance = r.number(s, "importance", path, ranges::kSegmentImportance, state.importance);
            state.color = glm::vec3(r.vector3(s, "color", path, glm::dvec3(state.color), kColor));
            state.opacityPerMm = r.number(s, "opacity_per_mm", path, ranges::kOpacityPerMm, state.opacityPerMm);
        }
        if (!absentNames.empty())
            local.warn(sourceName + ": " +
                       summarize(absentNames, absentNames.size() == 1 ? "structure " : "structures ", 12) +
                       (absentNames.size() == 1 ? " is" : " are") + " not in the loaded data; ignored");
        if (!absentLabels.empty())
            local.warn(sourceName + ": " + summarize(absentLabels, absentLabels.size() == 1 ? "label " : "labels ") +
                       (absentLabels.size() == 1 ? " is" : " are") + " not in the loaded data; ignored");
    }
    if (j.contains("pins")) {
        const json& pins = j["pins"];
        if (!pins.is_array())
            r.fail("pins", "must be a list of pins");
        if (pins.size() > kMaxPins)
            r.fail("pins", "holds " + std::to_string(pins.size()) + " pins; at most " + std::to_string(kMaxPins));
        next.pins.clear();
        for (std::size_t i = 0; i < pins.size(); ++i) {
            const std::string path = "pins[" + std::to_string(i) + "]";
            const json& p = pins[i];
            r.checkKeys(p, path, {"position_mm", "note", "label", "name"});
            if (!p.contains("position_mm"))
                r.fail(path + ".position_mm", "is missing");
            Pin pin;
            pin.positionMm = r.vector3(p, "position_mm", path + ".", glm::dvec3(0.0),
                                       {ranges::kCameraTargetMm, ranges::kCameraTargetMm, ranges::kCameraTargetMm});
            pin.note = r.string(p, "note", path + ".", "");
            if (pin.note.size() > kMaxPinNoteBytes)
                r.fail(path + ".note", "is " + std::to_string(pin.note.size()) + " bytes long; a note has at most " +
                                           std::to_string(kMaxPinNoteBytes));
            if (p.contains("label") && !p["label"].is_number_integer())
                r.fail(path + ".label", "must be an integer label value");
            // The structure it sits on, by name on other data (as the segments are), else by value.
            const std::string name = r.string(p, "name", path + ".", "");
            const int segment = !name.empty() && names.available()
                                    ? names.segmentNamed(name)
                                    : (p.contains("label") ? next.segmentOfLabel(p["label"].get<std::int64_t>()) : -1);
            pin.labelValue = segment > 0 ? next.segments[static_cast<std::size_t>(segment)].labelValue : 0;
            next.pins.push_back(std::move(pin));
        }
    }
    if (j.contains("selected_label") || j.contains("selected_name")) {
        const std::string name = r.string(j, "selected_name", "", "");
        const json sel = j.contains("selected_label") ? j["selected_label"] : json(nullptr);
        if (!sel.is_null() && !sel.is_number_integer())
            r.fail("selected_label", "must be an integer label value or null");
        if (!name.empty() && names.available())
            next.selectedSegment = names.segmentNamed(name);
        else if (sel.is_null())
            next.selectedSegment = -1;
        else
            next.selectedSegment = next.segmentOfLabel(sel.get<std::int64_t>());
    }
    next.touch();
    scene = std::move(next);
    if (slices)
        *slices = nextSlices;
    if (nextLessons)
        *lessons = std::move(*nextLessons);
    for (std::string& w : local.warnings)
        diagnostics.warn(std::move(w));
}

void saveSessionFile(const Scene& scene, const std::filesystem::path& path, const Anatomy* anatomy,
                     const SliceViewState* slices, const std::vector<Lesson>* lessons)
{
    writeFileAtomically(path, writeSessionJson(scene, anatomy, slices, lessons));
}

void loadSessionFile(Scene& scene, const std::filesystem::path& path, Diagnostics& diagnostics, const Anatomy* anatomy,
                     SliceViewState* slices, std::vector<Lesson>* lessons)
{
    applySessionJson(scene, readTextFile(path, "session file", kMaxSessionFileBytes), path.string(), diagnostics,
                     anatomy, slices, lessons);
}

std::string writeRenderSettingsJson(const RenderSettings& settings)
{
    const json all = settingsJson(settings);
    const json defaults = settingsJson(RenderSettings{});
    json changed = json::object();
    for (const auto& [key, value] : all.items())
        if (!defaults.contains(key) || defaults[key] != value)
            changed[key] = value;
    return changed.dump();
}

RenderSettings readRenderSettingsJson(std::string_view text, const std::string& sourceName, Diagnostics& diagnostics)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw LoadError(sourceName + ": not valid render settings (malformed JSON: " + std::string(e.what()) + ")");
    }
    Diagnostics local;
    const JsonReader r(sourceName, local);
    RenderSettings settings; // what the JSON leaves out stays at the defaults
    readSettings(r, j, settings);
    for (std::string& w : local.warnings)
        diagnostics.warn(std::move(w));
    return settings;
}

} // namespace ves
