#pragma once
// A GPU frame against the double-precision CPU reference: per channel differences in 1/255, their
// mean, 99th percentile and maximum. Shared by the image tests that compare with the reference.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/raycast/ReferenceRenderer.hpp"

namespace ves::test {

struct ReferenceError {
    double mean = 0.0, percentile = 0.0, max = 0.0; // in 1/255; percentile: the 99th
};

// `gpu` is RGBA8 with the top row first (as readPixels gives); the reference is bottom row first.
inline ReferenceError compareWithReference(const std::vector<std::uint8_t>& gpu, const ReferenceImage& ref)
{
    std::vector<double> diffs;
    diffs.reserve(static_cast<std::size_t>(ref.width) * ref.height * 3);
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double g = gpu[(static_cast<std::size_t>(ref.height - 1 - y) * ref.width + x) * 4 + c];
                diffs.push_back(std::abs(g - 255.0 * std::clamp(ref.at(x, y)[c], 0.0, 1.0)));
            }
    ReferenceError e;
    if (diffs.empty())
        return e;
    for (const double d : diffs)
        e.mean += d;
    e.mean /= static_cast<double>(diffs.size());
    std::sort(diffs.begin(), diffs.end());
    e.percentile = diffs[static_cast<std::size_t>(0.99 * static_cast<double>(diffs.size() - 1))];
    e.max = diffs.back();
    return e;
}

} // namespace ves::test
