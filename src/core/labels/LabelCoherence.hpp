#pragma once
// Temporal coherence measure between two label layouts (e.g. consecutive frames of a rotation).
#include <vector>

#include "core/labels/LabelLayout.hpp"

namespace ves {

struct LayoutDisplacement {
    double meanBoxDisplacementPx = 0.0;  // mean distance between box centres, px; 0 when none in common
    int labelsInBoth = 0;                // labels (by segment) present in both layouts
    int sideChanges = 0;                 // of those, how many changed side
    std::vector<double> displacementsPx; // per label in both, in `after`'s order, px
};

// Compares labels by segment. Divide meanBoxDisplacementPx by the rotation between the frames to
// report displacement per degree.
LayoutDisplacement compareLayouts(const LabelLayout& before, const LabelLayout& after);

} // namespace ves
