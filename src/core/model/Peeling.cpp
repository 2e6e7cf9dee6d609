#include "core/model/Peeling.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/util/Strings.hpp"

namespace ves {
namespace {

// The layer of every label below a top-level group, by the group's (default) name.
void collectLayers(const AnatomyGroup& group, PeelLayer systemLayer, bool integument,
                   std::unordered_map<std::int64_t, PeelLayer>& out)
{
    for (const AnatomyLabel& label : group.labels) {
        PeelLayer layer = systemLayer;
        if (integument && toLowerAscii(label.defaultCaption()).find("fat") != std::string::npos)
            layer = PeelLayer::Fat;
        out.emplace(label.id, layer); // the first of duplicate ids wins, as findLabel
    }
    for (const AnatomyGroup& child : group.groups)
        collectLayers(child, systemLayer, integument, out);
}

} // namespace

std::string toString(PeelLayer layer)
{
    switch (layer) {
    case PeelLayer::Skin:
        return "skin";
    case PeelLayer::Fat:
        return "fat";
    case PeelLayer::Muscle:
        return "muscles";
    case PeelLayer::Skeleton:
        return "skeleton";
    case PeelLayer::Organs:
        return "organs";
    }
    return "organs";
}

std::vector<PeelLayer> peelLayers(const Scene& scene, const Anatomy& anatomy)
{
    std::unordered_map<std::int64_t, PeelLayer> byLabel;
    // Labels directly under the root belong to no system: organs.
    for (const AnatomyLabel& label : anatomy.root.labels)
        byLabel.emplace(label.id, PeelLayer::Organs);
    for (const AnatomyGroup& system : anatomy.root.groups) {
        const std::string name = toLowerAscii(system.defaultName());
        const bool integument = name.find("integument") != std::string::npos || name.find("skin") != std::string::npos;
        const PeelLayer layer = integument                                 ? PeelLayer::Skin
                                : name.find("muscul") != std::string::npos ? PeelLayer::Muscle
                                : name.find("skelet") != std::string::npos ? PeelLayer::Skeleton
                                                                           : PeelLayer::Organs;
        collectLayers(system, layer, integument, byLabel);
    }
    std::vector<PeelLayer> layers(scene.segments.size(), PeelLayer::Organs);
    for (std::size_t s = 0; s < scene.segments.size(); ++s) {
        if (s == 0) {
            layers[s] = PeelLayer::Skin; // the unlabelled tissue: the body wall around everything
            continue;
        }
        const auto it = byLabel.find(scene.segments[s].labelValue);
        if (it != byLabel.end())
            layers[s] = it->second;
    }
    return layers;
}

std::vector<PeelLayer> presentLayers(const std::vector<PeelLayer>& layers)
{
    std::vector<PeelLayer> present;
    for (const PeelLayer l :
         {PeelLayer::Skin, PeelLayer::Fat, PeelLayer::Muscle, PeelLayer::Skeleton, PeelLayer::Organs})
        if (std::find(layers.begin(), layers.end(), l) != layers.end())
            present.push_back(l);
    return present;
}

VisibilityStates peeledStates(const VisibilityStates& base, const std::vector<PeelLayer>& layers,
                              const std::vector<PeelLayer>& present, int position)
{
    VisibilityStates out = base;
    const int last = 2 * static_cast<int>(present.size());
    position = std::clamp(position, 0, last);
    for (std::size_t k = 0; k < present.size(); ++k) {
        const int ghostAt = 2 * static_cast<int>(k) + 1;
        if (position < ghostAt)
            break;
        const SegmentVisibility to = position == ghostAt ? SegmentVisibility::Ghosted : SegmentVisibility::Hidden;
        for (std::size_t s = 0; s < out.size() && s < layers.size(); ++s)
            if (layers[s] == present[k] && out[s] != SegmentVisibility::Hidden &&
                !(to == SegmentVisibility::Ghosted && out[s] == SegmentVisibility::Ghosted))
                out[s] = to;
    }
    return out;
}

} // namespace ves
