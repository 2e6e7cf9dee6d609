#pragma once
// vesalius-bench's cut section (--only cut): what a cut costs against the uncut 3D frame, side by
// side in interleaved rounds (median), for cut planes, a crop box and a plane that removes nothing
// (the cost of clipping alone). Writes cut.csv and a Markdown table.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "core/io/Dataset.hpp"

namespace ves {

struct CutBenchData {
    std::string name; // "phantom" or "ct"
    const Dataset* dataset = nullptr;
};

void cutBench(const std::vector<CutBenchData>& data, int frames, int rounds, int sizePx,
              const std::filesystem::path& outDir, std::ostream& md);

} // namespace ves
