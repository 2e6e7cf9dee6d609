#include "core/labels/IntervalSpreading.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ves {

std::vector<double> spreadInterval(const std::vector<double>& desiredCentresPx, const std::vector<double>& sizesPx,
                                   double marginPx, double loPx, double hiPx)
{
    const std::size_t n = desiredCentresPx.size();
    if (sizesPx.size() != n)
        throw std::invalid_argument("spreadInterval: " + std::to_string(n) + " centres but " +
                                    std::to_string(sizesPx.size()) + " sizes");
    if (n == 0)
        return {};
    std::vector<double> offset(n, 0.0); // sum of sizes and margins before box i
    for (std::size_t i = 1; i < n; ++i)
        offset[i] = offset[i - 1] + sizesPx[i - 1] + marginPx;
    const double zLo = loPx, zHi = hiPx - sizesPx[n - 1] - offset[n - 1];
    if (zHi < zLo)
        return {};
    // Pool adjacent violators on targets t_i = desired_i - size_i / 2 - offset_i.
    std::vector<double> blockMean;
    std::vector<std::size_t> blockCount;
    blockMean.reserve(n);
    blockCount.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        double mean = desiredCentresPx[i] - 0.5 * sizesPx[i] - offset[i];
        std::size_t count = 1;
        while (!blockMean.empty() && blockMean.back() >= mean) {
            mean = (mean * static_cast<double>(count) + blockMean.back() * static_cast<double>(blockCount.back())) /
                   static_cast<double>(count + blockCount.back());
            count += blockCount.back();
            blockMean.pop_back();
            blockCount.pop_back();
        }
        blockMean.push_back(mean);
        blockCount.push_back(count);
    }
    std::vector<double> startsPx(n);
    std::size_t i = 0;
    for (std::size_t b = 0; b < blockMean.size(); ++b) {
        const double z = std::clamp(blockMean[b], zLo, zHi);
        for (std::size_t k = 0; k < blockCount[b]; ++k, ++i)
            startsPx[i] = z + offset[i];
    }
    return startsPx;
}

} // namespace ves
