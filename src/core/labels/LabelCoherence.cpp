#include "core/labels/LabelCoherence.hpp"

#include <unordered_map>

namespace ves {

LayoutDisplacement compareLayouts(const LabelLayout& before, const LabelLayout& after)
{
    std::unordered_map<std::uint32_t, const PlacedLabel*> bySegment;
    for (const PlacedLabel& label : before.labels)
        bySegment.emplace(label.segment, &label);
    LayoutDisplacement result;
    double sumPx = 0.0;
    for (const PlacedLabel& label : after.labels) {
        const auto it = bySegment.find(label.segment);
        if (it == bySegment.end())
            continue;
        ++result.labelsInBoth;
        result.displacementsPx.push_back(glm::length(label.boxPx.centre() - it->second->boxPx.centre()));
        sumPx += result.displacementsPx.back();
        result.sideChanges += label.side != it->second->side;
    }
    if (result.labelsInBoth > 0)
        result.meanBoxDisplacementPx = sumPx / result.labelsInBoth;
    return result;
}

} // namespace ves
