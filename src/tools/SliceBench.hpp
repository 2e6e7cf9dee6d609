#pragma once
// vesalius-bench's slice section: what redrawing a slice view costs, the CPU cross-section of
// core/slice (renderSlice: CT under a window, the label map filled or outlined, the segment of
// every pixel) at 512 x 512, stepping through the slices as the wheel does. Medians and the 90th
// percentile over the steps; rounds interleaved, median over rounds.
#include <iosfwd>
#include <string>
#include <vector>

#include "core/io/Dataset.hpp"

namespace ves {

struct SliceBenchData {
    std::string name; // "phantom" or "ct"
    const Dataset* dataset = nullptr;
};

// Writes section "9. Slice views" to `md` and slice_views.csv to `csvPath`.
void sliceBench(const std::vector<SliceBenchData>& data, int rounds, bool quick, const std::string& csvPath,
                std::ostream& md);

} // namespace ves
