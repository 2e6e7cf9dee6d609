#pragma once
// The camera of a standard view that fits a grid: the unit tests and the GPU tests frame their
// scenes with it (tests/gpu/GpuTestSupport.hpp includes it).
#include "core/io/Dataset.hpp"
#include "core/model/Camera.hpp"

namespace ves {

// The camera of a standard view that fits the grid's bounding sphere.
inline Camera viewCamera(const VolumeGrid& grid, StandardView view)
{
    glm::dvec3 centre;
    double radius = 1.0;
    boundingSphere(grid, centre, radius);
    return standardViewCamera(view, centre, radius);
}

} // namespace ves
