#include "core/model/Scene.hpp"

#include <algorithm>
#include <charconv>
#include <functional>
#include <map>

#include "core/Error.hpp"
#include "core/util/Strings.hpp"

namespace ves {

std::string toString(SegmentVisibility visibility)
{
    switch (visibility) {
    case SegmentVisibility::Visible:
        return "visible";
    case SegmentVisibility::Ghosted:
        return "ghosted";
    case SegmentVisibility::Hidden:
        return "hidden";
    }
    return "visible";
}

std::optional<SegmentVisibility> segmentVisibilityFromString(const std::string& name)
{
    for (SegmentVisibility v : {SegmentVisibility::Visible, SegmentVisibility::Ghosted, SegmentVisibility::Hidden})
        if (toString(v) == name)
            return v;
    return std::nullopt;
}

std::string toString(ShadingMode mode)
{
    switch (mode) {
    case ShadingMode::None:
        return "none";
    case ShadingMode::BlinnPhong:
        return "blinn-phong";
    case ShadingMode::Tone:
        return "tone";
    }
    return "blinn-phong";
}

std::optional<ShadingMode> shadingModeFromString(const std::string& name)
{
    for (ShadingMode m : {ShadingMode::None, ShadingMode::BlinnPhong, ShadingMode::Tone})
        if (toString(m) == name)
            return m;
    return std::nullopt;
}

std::string toString(CompositionMode mode)
{
    return mode == CompositionMode::ImportanceAware ? "importance" : "dvr";
}

std::optional<CompositionMode> compositionModeFromString(const std::string& name)
{
    if (name == "dvr" || name == "front-to-back")
        return CompositionMode::FrontToBack;
    if (name == "importance")
        return CompositionMode::ImportanceAware;
    return std::nullopt;
}

double SegmentState::effectiveOpacityPerMm() const
{
    switch (visibility) {
    case SegmentVisibility::Visible:
        return opacityPerMm;
    case SegmentVisibility::Ghosted:
        return opacityPerMm * kGhostOpacityFactor;
    case SegmentVisibility::Hidden:
        return 0.0;
    }
    return 0.0;
}

Scene Scene::forData(const LabelMap* labels, const Anatomy& anatomy)
{
    Scene scene;
    if (!labels) {
        scene.segments.resize(1);
        return scene;
    }
    scene.segmented = true;
    scene.segments.resize(labels->segmentCount());
    // Unlabelled tissue: faint skin-coloured context, so the body outline stays visible.
    SegmentState& context = scene.segments[0];
    context.labelValue = 0;
    context.visibility = SegmentVisibility::Ghosted;
    context.color = {0.93f, 0.78f, 0.67f};
    context.opacityPerMm = 0.5; // ghosted: 0.5 * kGhostOpacityFactor per mm
    context.importance = kContextImportance;
    const std::map<std::int64_t, AnatomyRole> roles = resolveRoles(anatomy);
    const auto described = anatomy.labelIndex();
    for (std::size_t s = 1; s < labels->segmentCount(); ++s) {
        SegmentState& state = scene.segments[s];
        state.labelValue = labels->labelValues[s];
        // Structures the description does not name are focus: they were segmented for a reason.
        const auto role = roles.find(state.labelValue);
        state.importance =
            role != roles.end() && role->second == AnatomyRole::Context ? kContextImportance : kFocusImportance;
        if (const auto it = described.find(state.labelValue); it != described.end()) {
            const AnatomyLabel* label = it->second;
            state.color = label->color.value_or(distinctColor(s));
            state.opacityPerMm = label->opacity.value_or(0.5);
            state.visibility = segmentVisibilityFromString(label->initialState).value_or(SegmentVisibility::Visible);
        } else {
            state.color = distinctColor(s);
        }
    }
    return scene;
}

int Scene::segmentOfLabel(std::int64_t labelValue) const
{
    for (std::size_t s = 0; s < segments.size(); ++s)
        if (segments[s].labelValue == labelValue)
            return static_cast<int>(s);
    return -1;
}

TransferFunction Scene::segmentTf(std::size_t segment) const
{
    if (!segmented)
        return globalTf;
    const SegmentState& state = segments.at(segment);
    if (segment == 0) {
        // Context: soft tissue and bone of unlabelled voxels; air and fat stay clear.
        TransferFunction tf;
        tf.color = {{-1024.0, state.color}, {200.0, state.color}, {600.0, {0.95f, 0.93f, 0.85f}}};
        tf.opacity = {{-300.0, 0.0}, {-150.0, state.effectiveOpacityPerMm()}};
        return tf;
    }
    const bool highlighted = static_cast<int>(segment) == selectedSegment ||
                             std::find(highlightedSegments.begin(), highlightedSegments.end(),
                                       static_cast<int>(segment)) != highlightedSegments.end();
    if (highlighted && state.visibility != SegmentVisibility::Hidden) {
        // The selected structure (or a selected system's members) keeps its hue, mildly brightened
        // (the outline drawn from the ID map marks the selected one), and is at least as opaque as a
        // visible one, so it shows even when ghosted.
        const glm::vec3 brightened = glm::mix(state.color, glm::vec3(1.0f), kSelectionBrightening);
        return segmentTransferFunction(brightened, std::max(state.effectiveOpacityPerMm(), state.opacityPerMm));
    }
    return segmentTransferFunction(state.color, state.effectiveOpacityPerMm());
}

std::vector<double> Scene::effectiveImportances() const
{
    std::vector<double> out(segments.size(), 0.0);
    double highestOther = 0.0;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        if (segments[s].visibility == SegmentVisibility::Hidden)
            continue;
        out[s] = segments[s].importance;
        if (static_cast<int>(s) != selectedSegment)
            highestOther = std::max(highestOther, out[s]);
    }
    if (selectedSegment >= 0 && static_cast<std::size_t>(selectedSegment) < segments.size() &&
        segments[static_cast<std::size_t>(selectedSegment)].visibility != SegmentVisibility::Hidden) {
        double& selected = out[static_cast<std::size_t>(selectedSegment)];
        selected = std::max(selected, highestOther + kSelectedImportanceMargin);
    }
    return out;
}

} // namespace ves

namespace ves {

namespace {

bool textMatches(const LocalizedText& text, const std::string& query)
{
    return std::any_of(text.begin(), text.end(),
                       [&](const auto& entry) { return toLowerAscii(entry.second) == query; });
}

void collectLabels(const AnatomyGroup& group, std::vector<std::int64_t>& ids)
{
    for (const AnatomyLabel& l : group.labels)
        ids.push_back(l.id);
    for (const AnatomyGroup& g : group.groups)
        collectLabels(g, ids);
}

} // namespace

std::vector<std::size_t> segmentsMatching(const Anatomy& anatomy, const Scene& scene, const std::string& query)
{
    std::vector<std::int64_t> ids;
    std::int64_t id = 0;
    const auto [ptr, ec] = std::from_chars(query.data(), query.data() + query.size(), id);
    if (ec == std::errc() && ptr == query.data() + query.size()) {
        ids.push_back(id);
    } else {
        const std::string q = toLowerAscii(query);
        anatomy.forEachLabel([&](const AnatomyLabel& l) {
            const std::vector<std::string> synonyms = l.allSynonyms();
            if (textMatches(l.caption, q) || std::any_of(synonyms.begin(), synonyms.end(),
                                                         [&](const std::string& s) { return toLowerAscii(s) == q; }))
                ids.push_back(l.id);
        });
        const std::function<void(const AnatomyGroup&)> visit = [&](const AnatomyGroup& g) {
            if (textMatches(g.name, q))
                collectLabels(g, ids);
            for (const AnatomyGroup& child : g.groups)
                visit(child);
        };
        visit(anatomy.root);
    }
    std::vector<std::size_t> segments;
    for (const std::int64_t value : ids) {
        const int s = scene.segmentOfLabel(value);
        // Segment 0 (unlabelled tissue) only by its id 0, never through a name.
        if (s >= 0 && (s > 0 || ids.size() == 1) &&
            std::find(segments.begin(), segments.end(), static_cast<std::size_t>(s)) == segments.end())
            segments.push_back(static_cast<std::size_t>(s));
    }
    if (segments.empty())
        throw LoadError("no structure or group named '" + query +
                        "' is in the data (give a caption, synonym, group name or label id)");
    return segments;
}

} // namespace ves
