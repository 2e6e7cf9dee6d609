#pragma once
// 1D spreading of label boxes along one side of a figure: keeps the boxes in their order,
// at least a margin apart and inside an interval, as close as possible to where they want to be.
#include <vector>

namespace ves {

// Box i occupies [start_i, start_i + sizesPx[i]] along the axis (px). Returns the starts that
// minimize sum_i (start_i + sizesPx[i] / 2 - desiredCentresPx[i])^2 subject to
// start_{i+1} >= start_i + sizesPx[i] + marginPx, start_0 >= loPx, start_last + size_last <= hiPx.
// Substituting z_i = start_i - (sizes and margins before i) turns the order constraints into
// z non-decreasing, so this is isotonic regression (pool adjacent violators, O(n)); clamping the
// isotonic solution into the bounds is optimal for the bounded problem. Returns an empty vector
// when the boxes do not fit (or there are none). Sizes must be >= 0.
std::vector<double> spreadInterval(const std::vector<double>& desiredCentresPx, const std::vector<double>& sizesPx,
                                   double marginPx, double loPx, double hiPx);

} // namespace ves
