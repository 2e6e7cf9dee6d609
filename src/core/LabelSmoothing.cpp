#include "LabelSmoothing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ves {

std::vector<std::uint8_t> ownLabelShare(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims)
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0 ||
        labels.size() != static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * dims.z)
        throw std::invalid_argument("ownLabelShare: label count does not match the dimensions");
    const auto index = [&dims](int x, int y, int z) {
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(dims.x) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims.y) * z);
    };
    static constexpr int kWeights[5] = {1, 4, 6, 4, 1}; // total 16 per axis, 4096 in all
    std::vector<std::uint8_t> share(labels.size());
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                const std::uint16_t own = labels[index(x, y, z)];
                int same = 0;
                for (int k = -2; k <= 2; ++k)
                    for (int j = -2; j <= 2; ++j)
                        for (int i = -2; i <= 2; ++i) {
                            const int xi = std::clamp(x + i, 0, dims.x - 1);
                            const int yj = std::clamp(y + j, 0, dims.y - 1);
                            const int zk = std::clamp(z + k, 0, dims.z - 1);
                            if (labels[index(xi, yj, zk)] == own)
                                same += kWeights[i + 2] * kWeights[j + 2] * kWeights[k + 2];
                        }
                // At least kMinOwnShare: a voxel always stays inside its own label's 0.5 surface, so
                // structures one voxel thin do not vanish in the blur.
                share[index(x, y, z)] =
                    static_cast<std::uint8_t>(std::max<long>(std::lround(same * 255.0 / 4096.0), kMinOwnShare));
            }
    return share;
}

} // namespace ves
