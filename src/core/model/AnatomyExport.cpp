#include "core/model/AnatomyExport.hpp"

#include <unordered_map>

namespace ves {

Anatomy effectiveAnatomy(const Anatomy& anatomy, const Scene& scene)
{
    std::unordered_map<std::int64_t, const SegmentState*> byLabel; // segment 0 is unlabelled tissue
    for (std::size_t s = 1; s < scene.segments.size(); ++s)
        byLabel.try_emplace(scene.segments[s].labelValue, &scene.segments[s]);
    Anatomy effective = anatomy;
    effective.forEachLabel([&](AnatomyLabel& label) {
        const auto it = byLabel.find(label.id);
        if (it == byLabel.end())
            return;
        const SegmentState& state = *it->second;
        label.color = state.color;
        // The XML holds opacities in 0..1, the range of a segment's opacity per mm.
        if (state.opacityPerMm >= 0.0 && state.opacityPerMm <= 1.0)
            label.opacity = static_cast<float>(state.opacityPerMm);
        label.initialState = toString(state.visibility);
        label.generated = false; // named now: "Structure N" in the group "Unnamed structures"
    });
    return effective;
}

} // namespace ves
