#include "core/model/Camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace ves {

std::string toString(StandardView view)
{
    switch (view) {
    case StandardView::Anterior:
        return "anterior";
    case StandardView::Posterior:
        return "posterior";
    case StandardView::Left:
        return "left";
    case StandardView::Right:
        return "right";
    case StandardView::Superior:
        return "superior";
    case StandardView::Inferior:
        return "inferior";
    }
    return "anterior";
}

std::optional<StandardView> standardViewFromString(const std::string& name)
{
    for (StandardView v : {StandardView::Anterior, StandardView::Posterior, StandardView::Left, StandardView::Right,
                           StandardView::Superior, StandardView::Inferior})
        if (toString(v) == name)
            return v;
    return std::nullopt;
}

glm::dvec3 Camera::forward() const
{
    return orientation * glm::dvec3(0, 0, -1);
}
glm::dvec3 Camera::up() const
{
    return orientation * glm::dvec3(0, 1, 0);
}
glm::dvec3 Camera::right() const
{
    return orientation * glm::dvec3(1, 0, 0);
}
glm::dvec3 Camera::positionMm() const
{
    return targetMm - forward() * distanceMm;
}

glm::dmat4 Camera::viewMatrix() const
{
    return glm::lookAt(positionMm(), targetMm, up());
}

glm::dmat4 Camera::projectionMatrix(double aspect, double sceneRadiusMm) const
{
    // Both planes follow the scene's extent, whatever its scale (1e-4 mm voxels as 1e4 mm ones):
    // the sphere lies within 2 radii of the target (the target may sit on its rim), and a camera
    // inside it gets a near plane of 1e-4 of the far one (no depth buffer depends on the ratio).
    double farMm = distanceMm + 2.0 * sceneRadiusMm;
    if (!(farMm > 0.0) || !std::isfinite(farMm))
        farMm = 1.0; // an empty scene seen from its target: any valid frustum
    const double nearMm = std::max(distanceMm - 2.0 * sceneRadiusMm, farMm * 1e-4);
    return glm::perspective(glm::radians(fovYDegrees), aspect, nearMm, farMm);
}

void Camera::orbit(const glm::dvec3& axis, double degrees)
{
    if (glm::length(axis) <= 0.0)
        return;
    orientation = glm::normalize(glm::angleAxis(glm::radians(degrees), glm::normalize(axis)) * orientation);
}

Camera standardViewCamera(StandardView view, const glm::dvec3& centreMm, double radiusMm, double fovYDegrees)
{
    // Direction from the target to the camera, and the world direction shown as "up".
    glm::dvec3 toCamera, up;
    switch (view) {
    case StandardView::Anterior:
        toCamera = {0, 1, 0};
        up = {0, 0, 1};
        break;
    case StandardView::Posterior:
        toCamera = {0, -1, 0};
        up = {0, 0, 1};
        break;
    case StandardView::Left:
        toCamera = {-1, 0, 0};
        up = {0, 0, 1};
        break;
    case StandardView::Right:
        toCamera = {1, 0, 0};
        up = {0, 0, 1};
        break;
    case StandardView::Superior:
        toCamera = {0, 0, 1};
        up = {0, 1, 0};
        break;
    case StandardView::Inferior:
        toCamera = {0, 0, -1};
        up = {0, 1, 0};
        break;
    }
    const glm::dvec3 back = toCamera; // camera +z
    const glm::dvec3 right = glm::normalize(glm::cross(up, back));
    const glm::dmat3 axes(right, glm::cross(back, right), back);
    Camera camera;
    camera.targetMm = centreMm;
    camera.orientation = glm::normalize(glm::quat_cast(axes));
    camera.fovYDegrees = fovYDegrees;
    camera.distanceMm = radiusMm / std::sin(glm::radians(fovYDegrees) * 0.5) * 1.05;
    return camera;
}

} // namespace ves
