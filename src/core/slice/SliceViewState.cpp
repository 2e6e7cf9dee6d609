#include "core/slice/SliceViewState.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ves {

std::string toString(ViewLayout layout)
{
    switch (layout) {
    case ViewLayout::Only3d:
        return "3d";
    case ViewLayout::FourUp:
        return "four-up";
    case ViewLayout::OneSlice:
        return "one-slice";
    }
    return "3d";
}

std::optional<ViewLayout> viewLayoutFromString(const std::string& name)
{
    for (const ViewLayout l : {ViewLayout::Only3d, ViewLayout::FourUp, ViewLayout::OneSlice})
        if (toString(l) == name)
            return l;
    return std::nullopt;
}

glm::vec3 sliceColor(SliceOrientation orientation)
{
    switch (orientation) {
    case SliceOrientation::Axial:
        return {0.95f, 0.33f, 0.30f};
    case SliceOrientation::Coronal:
        return {0.35f, 0.80f, 0.35f};
    case SliceOrientation::Sagittal:
        return {0.95f, 0.85f, 0.30f};
    }
    return glm::vec3(1.0f);
}

glm::dvec3 crosshairPointMm(const SliceViewState& state, const VolumeGrid& grid)
{
    glm::dvec3 point(0.0);
    for (const SliceOrientation o : kSliceOrientations) {
        const int axis = normalWorldAxis(o);
        const SliceGeometry centre = SliceGeometry::atCentre(grid, o);
        const SliceGeometry at = state.crosshairMm ? centre.atPositionMm((*state.crosshairMm)[axis]) : centre;
        point[axis] = at.positionOfSliceMm(at.sliceIndex());
    }
    return point;
}

SliceGeometry sliceThroughCrosshair(const SliceViewState& state, const VolumeGrid& grid, SliceOrientation orientation)
{
    return SliceGeometry(grid, orientation, crosshairPointMm(state, grid)[normalWorldAxis(orientation)]);
}

void stepSlice(SliceViewState& state, const VolumeGrid& grid, SliceOrientation orientation, int slices)
{
    glm::dvec3 point = crosshairPointMm(state, grid);
    const SliceGeometry slice(grid, orientation, point[normalWorldAxis(orientation)]);
    point[normalWorldAxis(orientation)] = slice.positionOfSliceMm(slice.sliceIndex() + slices);
    state.crosshairMm = point;
}

std::optional<glm::dvec3> segmentsCentreVoxelMm(const LabelMap& labels, const std::vector<std::size_t>& segments)
{
    std::vector<bool> wanted(labels.labelValues.size(), false);
    for (const std::size_t s : segments)
        if (s > 0 && s < wanted.size())
            wanted[s] = true;
    const glm::ivec3 dims = labels.grid.dims;
    // Centroid in voxel coordinates, then the member voxel nearest to it (in world mm).
    glm::dvec3 sum(0.0);
    double count = 0.0;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const std::uint16_t s = labels.at(i, j, k);
                if (s < wanted.size() && wanted[s]) {
                    sum += glm::dvec3(i, j, k);
                    count += 1.0;
                }
            }
    if (count == 0.0)
        return std::nullopt;
    const glm::dvec3 centroid = labels.grid.worldOf(sum / count);
    double best = std::numeric_limits<double>::max();
    glm::dvec3 bestMm(0.0);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const std::uint16_t s = labels.at(i, j, k);
                if (s >= wanted.size() || !wanted[s])
                    continue;
                const glm::dvec3 p = labels.grid.worldOf(glm::dvec3(i, j, k));
                const glm::dvec3 d = p - centroid;
                const double d2 = glm::dot(d, d);
                if (d2 < best) {
                    best = d2;
                    bestMm = p;
                }
            }
    return bestMm;
}

CtWindow draggedWindow(const CtWindow& start, double dxPx, double dyPx)
{
    // 1/256 of the width per pixel (at least 1 HU): dragging across a 512-pixel view doubles it.
    const double huPerPixel = std::max(1.0, start.widthHu / 256.0);
    CtWindow w;
    w.widthHu = std::clamp(start.widthHu + dxPx * huPerPixel, kMinWindowWidthHu, kMaxWindowWidthHu);
    w.levelHu = std::clamp(start.levelHu + dyPx * huPerPixel, -kMaxWindowLevelHu, kMaxWindowLevelHu);
    return w;
}

} // namespace ves
