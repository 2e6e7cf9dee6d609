#include "core/raycast/GradientField.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/util/ParallelFor.hpp"

namespace ves {

std::vector<std::int16_t> packCentralDifferences(const std::vector<std::uint16_t>& intensity, const glm::ivec3& dims)
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0 ||
        intensity.size() !=
            static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * static_cast<std::size_t>(dims.z))
        throw std::invalid_argument("packCentralDifferences: " + std::to_string(intensity.size()) +
                                    " intensities for a grid of " + std::to_string(dims.x) + " x " +
                                    std::to_string(dims.y) + " x " + std::to_string(dims.z));
    std::vector<std::int16_t> packed(3 * intensity.size());
    const std::size_t row = static_cast<std::size_t>(dims.x);
    const std::size_t plane = row * static_cast<std::size_t>(dims.y);
    // v[i+1] - v[i-1] in 1/65535 units (-65535..65535) to the nearest k / 32767.
    const auto pack = [](int difference) {
        return static_cast<std::int16_t>(std::lround(difference * (32767.0 / 65535.0)));
    };
    parallelFor(0, dims.z, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    const std::size_t i = static_cast<std::size_t>(x) + row * static_cast<std::size_t>(y) +
                                          plane * static_cast<std::size_t>(z);
                    const std::size_t xm = x > 0 ? i - 1 : i, xp = x + 1 < dims.x ? i + 1 : i;
                    const std::size_t ym = y > 0 ? i - row : i, yp = y + 1 < dims.y ? i + row : i;
                    const std::size_t zm = z > 0 ? i - plane : i, zp = z + 1 < dims.z ? i + plane : i;
                    packed[3 * i] = pack(int(intensity[xp]) - int(intensity[xm]));
                    packed[3 * i + 1] = pack(int(intensity[yp]) - int(intensity[ym]));
                    packed[3 * i + 2] = pack(int(intensity[zp]) - int(intensity[zm]));
                }
    });
    return packed;
}

void packCtTexels(const std::vector<std::uint16_t>& intensity, const std::vector<std::int16_t>& differences,
                  const glm::ivec3& dims, int firstPlane, int planes, std::vector<std::uint16_t>& texels)
{
    const std::size_t plane = static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y);
    const std::size_t first = plane * static_cast<std::size_t>(firstPlane);
    for (std::size_t i = 0; i < plane * static_cast<std::size_t>(planes); ++i) {
        for (std::size_t c = 0; c < 3; ++c)
            texels[4 * i + c] = static_cast<std::uint16_t>(differences[3 * (first + i) + c] + kCtTexelDifferenceOffset);
        texels[4 * i + 3] = intensity[first + i];
    }
}

} // namespace ves
