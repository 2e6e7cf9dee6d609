#include "core/slice/SliceSections.hpp"

#include <cmath>
#include <limits>

#include "core/slice/SliceViewState.hpp"

namespace ves {
namespace {

// The voxel axis of `grid` whose step runs most nearly along world axis `worldAxis`.
int voxelAxisAlong(const VolumeGrid& grid, int worldAxis)
{
    int best = 0;
    double bestCosine = -1.0;
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 step(grid.voxelToWorld[a]);
        const double length = glm::length(step);
        const double cosine = length > 0.0 ? std::abs(step[worldAxis]) / length : 0.0;
        if (cosine > bestCosine) {
            bestCosine = cosine;
            best = a;
        }
    }
    return best;
}

} // namespace

std::map<int, std::array<SliceSection, 3>> largestSections(const LabelMap& labels, const std::vector<int>& segments)
{
    const glm::ivec3 dims = labels.grid.dims;
    // Compact index of each requested segment (-1: not requested).
    std::vector<int> slot(labels.segmentCount(), -1);
    std::vector<int> requested;
    for (const int s : segments)
        if (s > 0 && static_cast<std::size_t>(s) < slot.size() && slot[static_cast<std::size_t>(s)] < 0 &&
            labels.voxelCounts[static_cast<std::size_t>(s)] > 0) {
            slot[static_cast<std::size_t>(s)] = static_cast<int>(requested.size());
            requested.push_back(s);
        }
    std::map<int, std::array<SliceSection, 3>> out;
    if (requested.empty() || dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
        return out;

    std::array<int, 3> axisOf{}; // orientation -> voxel axis
    for (std::size_t o = 0; o < 3; ++o)
        axisOf[o] = voxelAxisAlong(labels.grid, normalWorldAxis(kSliceOrientations[o]));
    const std::array<int, 3> planes{dims.x, dims.y, dims.z};
    const std::size_t n = requested.size();
    const auto forEachMember = [&](auto&& visit) {
        for (int k = 0; k < dims.z; ++k)
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i) {
                    const int c = slot[labels.at(i, j, k)];
                    if (c >= 0)
                        visit(static_cast<std::size_t>(c), glm::ivec3(i, j, k));
                }
    };

    // Pass 1: voxels per plane of each voxel axis, per segment.
    std::array<std::vector<std::size_t>, 3> counts;
    for (int a = 0; a < 3; ++a)
        counts[static_cast<std::size_t>(a)].assign(n * static_cast<std::size_t>(planes[static_cast<std::size_t>(a)]),
                                                   0);
    forEachMember([&](std::size_t c, glm::ivec3 v) {
        for (int a = 0; a < 3; ++a)
            ++counts[static_cast<std::size_t>(a)][c * static_cast<std::size_t>(planes[static_cast<std::size_t>(a)]) +
                                                  static_cast<std::size_t>(v[a])];
    });
    // The largest plane per segment and voxel axis (the lowest of equal ones).
    std::vector<std::array<int, 3>> bestPlane(n);
    std::vector<std::array<std::size_t, 3>> bestCount(n);
    for (std::size_t c = 0; c < n; ++c)
        for (int a = 0; a < 3; ++a) {
            const auto p = static_cast<std::size_t>(planes[static_cast<std::size_t>(a)]);
            const std::size_t* row = &counts[static_cast<std::size_t>(a)][c * p];
            std::size_t best = 0;
            for (std::size_t i = 1; i < p; ++i)
                if (row[i] > row[best])
                    best = i;
            bestPlane[c][static_cast<std::size_t>(a)] = static_cast<int>(best);
            bestCount[c][static_cast<std::size_t>(a)] = row[best];
        }
    // Pass 2: the centroid of each best plane, in voxel coordinates.
    std::vector<std::array<glm::dvec3, 3>> centroid(n, {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)});
    forEachMember([&](std::size_t c, glm::ivec3 v) {
        for (std::size_t a = 0; a < 3; ++a)
            if (v[static_cast<int>(a)] == bestPlane[c][a])
                centroid[c][a] += glm::dvec3(v) / static_cast<double>(bestCount[c][a]);
    });
    // Pass 3: the plane's voxel nearest to that centroid (world distance).
    std::vector<std::array<double, 3>> nearest(
        n,
        {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()});
    std::vector<std::array<glm::dvec3, 3>> pointMm(n);
    std::vector<std::array<glm::dvec3, 3>> centroidMm(n);
    for (std::size_t c = 0; c < n; ++c)
        for (std::size_t a = 0; a < 3; ++a)
            centroidMm[c][a] = labels.grid.worldOf(centroid[c][a]);
    forEachMember([&](std::size_t c, glm::ivec3 v) {
        for (std::size_t a = 0; a < 3; ++a) {
            if (v[static_cast<int>(a)] != bestPlane[c][a])
                continue;
            const glm::dvec3 p = labels.grid.worldOf(glm::dvec3(v));
            const glm::dvec3 d = p - centroidMm[c][a];
            const double d2 = glm::dot(d, d);
            if (d2 < nearest[c][a]) {
                nearest[c][a] = d2;
                pointMm[c][a] = p;
            }
        }
    });
    for (std::size_t c = 0; c < n; ++c) {
        std::array<SliceSection, 3>& sections = out[requested[c]];
        for (std::size_t o = 0; o < 3; ++o) {
            const auto a = static_cast<std::size_t>(axisOf[o]);
            sections[o] = {kSliceOrientations[o], bestCount[c][a], pointMm[c][a]};
        }
    }
    return out;
}

} // namespace ves
