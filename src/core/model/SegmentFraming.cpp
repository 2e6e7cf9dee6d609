#include "core/model/SegmentFraming.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

namespace ves {

std::vector<WorldBox> segmentWorldBounds(const LabelMap& labels)
{
    const glm::ivec3 d = labels.grid.dims;
    // Voxel-index bounds first (cheap integer pass), then the 8 cell corners through the grid map.
    std::vector<glm::ivec3> lo(labels.segmentCount(), glm::ivec3(INT32_MAX)), hi(labels.segmentCount(), glm::ivec3(-1));
    std::size_t i = 0;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int x = 0; x < d.x; ++x, ++i) {
                const std::size_t s = labels.segmentIndex[i];
                if (s >= lo.size())
                    continue;
                glm::ivec3& a = lo[s];
                glm::ivec3& b = hi[s];
                a = glm::min(a, glm::ivec3(x, j, k));
                b = glm::max(b, glm::ivec3(x, j, k));
            }
    std::vector<WorldBox> boxes(labels.segmentCount());
    for (std::size_t s = 0; s < boxes.size(); ++s) {
        if (hi[s].x < 0)
            continue;
        const glm::dvec3 a = glm::dvec3(lo[s]) - 0.5, b = glm::dvec3(hi[s]) + 0.5;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 v((c & 1) ? b.x : a.x, (c & 2) ? b.y : a.y, (c & 4) ? b.z : a.z);
            boxes[s].extend(glm::dvec3(labels.grid.voxelToWorld * glm::dvec4(v, 1.0)));
        }
    }
    return boxes;
}

Camera frameBox(const Camera& camera, const WorldBox& box, double aspect, double fill)
{
    if (box.empty())
        return camera;
    Camera out = camera;
    out.targetMm = box.centre();
    const double tanV = std::tan(glm::radians(camera.fovYDegrees) * 0.5) * std::clamp(fill, 0.05, 1.0);
    const double tanH = tanV * std::max(aspect, 1e-3);
    const glm::dvec3 right = camera.right(), up = camera.up(), toCamera = -camera.forward();
    double distance = 10.0;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                           (c & 4) ? box.max.z : box.min.z);
        const glm::dvec3 o = p - out.targetMm;
        // A corner at depth z towards the camera and lateral offset x is inside the cone when
        // |x| <= tan * (distance - z).
        const double z = glm::dot(o, toCamera);
        distance = std::max({distance, z + std::abs(glm::dot(o, right)) / tanH, z + std::abs(glm::dot(o, up)) / tanV});
    }
    out.distanceMm = distance;
    return out;
}

int revealPixelTarget(int width, int height)
{
    const double view = static_cast<double>(std::max(0, width)) * std::max(0, height);
    return std::max(400, static_cast<int>(std::ceil(0.01 * view)));
}

std::vector<int> occludersOf(const IdImage& alone, const IdImage& full, int segment)
{
    validateIdImage(alone, "occludersOf");
    validateIdImage(full, "occludersOf");
    if (alone.width != full.width || alone.height != full.height)
        throw std::invalid_argument("occludersOf: the two ID images differ in size");
    std::map<int, int> pixels;
    for (std::size_t i = 0; i < alone.segmentIds.size(); ++i) {
        if (!alone.foreground[i] || alone.segmentIds[i] != static_cast<std::uint32_t>(segment) || !full.foreground[i])
            continue;
        const std::uint32_t other = full.segmentIds[i];
        if (other != 0 && other != static_cast<std::uint32_t>(segment) && other <= INT32_MAX)
            ++pixels[static_cast<int>(other)];
    }
    std::vector<std::pair<int, int>> sorted(pixels.begin(), pixels.end());
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::vector<int> out;
    for (const auto& entry : sorted)
        out.push_back(entry.first);
    return out;
}

} // namespace ves
