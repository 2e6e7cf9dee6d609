#pragma once
// Shared by the GPU tests: one headless context per test binary, and standard-view cameras.
#include "core/io/Dataset.hpp"
#include "core/model/Camera.hpp"
#include "tools/EglContext.hpp"

namespace ves {

// Created on first use and kept for the whole test binary (creating EGL contexts is slow).
inline EglContext& context()
{
    static EglContext instance;
    return instance;
}

// The camera of a standard view that fits the grid's bounding sphere.
inline Camera viewCamera(const VolumeGrid& grid, StandardView view)
{
    glm::dvec3 centre;
    double radius = 1.0;
    boundingSphere(grid, centre, radius);
    return standardViewCamera(view, centre, radius);
}

} // namespace ves
