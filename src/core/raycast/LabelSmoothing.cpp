#include "core/raycast/LabelSmoothing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ves {

namespace {

void checkGrid(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims, const char* what)
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0 ||
        labels.size() != static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * dims.z)
        throw std::invalid_argument(std::string(what) + ": label count does not match the dimensions");
}

// Running minimum or maximum over a window of 2 radius + 1 along one axis, clamped at the faces
// (the window holds the edge voxel repeatedly, which does not change a minimum or maximum).
template <typename Pick>
void filterAxis(std::vector<std::uint16_t>& values, const glm::ivec3& dims, int axis, int radius, Pick pick)
{
    const std::size_t stride = axis == 0   ? 1
                               : axis == 1 ? static_cast<std::size_t>(dims.x)
                                           : static_cast<std::size_t>(dims.x) * dims.y;
    const int n = dims[axis];
    std::vector<std::uint16_t> line(static_cast<std::size_t>(n));
    const std::size_t total = values.size();
    for (std::size_t start = 0; start < total; ++start) {
        // Visit each line once, from its first voxel along `axis`.
        if ((start / stride) % static_cast<std::size_t>(n) != 0)
            continue;
        for (int i = 0; i < n; ++i)
            line[static_cast<std::size_t>(i)] = values[start + static_cast<std::size_t>(i) * stride];
        for (int i = 0; i < n; ++i) {
            std::uint16_t v = line[static_cast<std::size_t>(i)];
            for (int d = std::max(0, i - radius); d <= std::min(n - 1, i + radius); ++d)
                v = pick(v, line[static_cast<std::size_t>(d)]);
            values[start + static_cast<std::size_t>(i) * stride] = v;
        }
    }
}

} // namespace

std::vector<bool> uniformNeighbourhood(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims, int radius)
{
    checkGrid(labels, dims, "uniformNeighbourhood");
    // The box minimum and maximum are separable: three passes each.
    std::vector<std::uint16_t> low = labels, high = labels;
    for (int axis = 0; axis < 3; ++axis) {
        filterAxis(low, dims, axis, radius, [](std::uint16_t a, std::uint16_t b) { return std::min(a, b); });
        filterAxis(high, dims, axis, radius, [](std::uint16_t a, std::uint16_t b) { return std::max(a, b); });
    }
    std::vector<bool> uniform(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i)
        uniform[i] = low[i] == high[i];
    return uniform;
}

std::vector<std::uint8_t> ownLabelShare(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims)
{
    checkGrid(labels, dims, "ownLabelShare");
    const auto index = [&dims](int x, int y, int z) {
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(dims.x) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims.y) * z);
    };
    static constexpr int kWeights[3] = {1, 2, 1}; // total 4 per axis, 64 in all
    // A voxel whose whole 3x3x3 neighbourhood is its own has share 255 without the weighted sum;
    // only the voxels next to a boundary pay for the 27 terms.
    const std::vector<bool> uniform = uniformNeighbourhood(labels, dims, 1);
    std::vector<std::uint8_t> share(labels.size(), 255);
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                if (uniform[index(x, y, z)])
                    continue;
                const std::uint16_t own = labels[index(x, y, z)];
                int same = 0;
                for (int k = -1; k <= 1; ++k)
                    for (int j = -1; j <= 1; ++j)
                        for (int i = -1; i <= 1; ++i) {
                            const int xi = std::clamp(x + i, 0, dims.x - 1);
                            const int yj = std::clamp(y + j, 0, dims.y - 1);
                            const int zk = std::clamp(z + k, 0, dims.z - 1);
                            if (labels[index(xi, yj, zk)] == own)
                                same += kWeights[i + 1] * kWeights[j + 1] * kWeights[k + 1];
                        }
                // At least kMinOwnShare: a voxel always stays inside its own label's 0.5 surface, so
                // structures one voxel thin do not vanish in the blur.
                share[index(x, y, z)] =
                    static_cast<std::uint8_t>(std::max<long>(std::lround(same * 255.0 / 64.0), kMinOwnShare));
            }
    return share;
}

std::vector<std::uint32_t> packSmoothLabels(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims)
{
    const std::vector<std::uint8_t> share = ownLabelShare(labels, dims);
    // Radius 2: the 3x3x3 neighbours' own 3x3x3 neighbourhoods all lie in the 5x5x5 box.
    const std::vector<bool> interior = uniformNeighbourhood(labels, dims, 2);
    std::vector<std::uint32_t> packed(labels.size());
    for (std::size_t i = 0; i < packed.size(); ++i)
        packed[i] = labels[i] | (static_cast<std::uint32_t>(share[i]) << kSmoothShareShift) |
                    (interior[i] ? kSmoothInteriorBit : 0u);
    return packed;
}

} // namespace ves
