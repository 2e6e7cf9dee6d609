#pragma once
// Runs a loop over [begin, end) on the machine's cores: the range is cut into contiguous slabs, one
// per thread (at most 8, never more than the range has items), and `slab(first, last)` runs once
// per slab. Callers make every item's result independent of the split, so the output is the same
// on any machine. The first exception a slab throws is rethrown after all threads have joined.
#include <functional>

namespace ves {

void parallelFor(int begin, int end, const std::function<void(int first, int last)>& slab);

} // namespace ves
