#pragma once
// An orbit camera in world space (RAS, mm): it looks at `targetMm` from `distanceMm` away, with
// `orientation` rotating camera axes (x right, y up, looking down -z) into world axes.
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace ves {

enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };
std::string toString(StandardView view);
std::optional<StandardView> standardViewFromString(const std::string& name);

struct Camera {
    glm::dvec3 targetMm{0.0};
    double distanceMm = 1000.0;
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    double fovYDegrees = 30.0;

    glm::dvec3 positionMm() const;
    glm::dvec3 forward() const;
    glm::dvec3 up() const;
    glm::dvec3 right() const;
    glm::dmat4 viewMatrix() const;
    // Near and far planes chosen to enclose a sphere of `sceneRadiusMm` around the target.
    glm::dmat4 projectionMatrix(double aspect, double sceneRadiusMm) const;

    // Rotates about the target by `degrees` around the world axis `axis`.
    void orbit(const glm::dvec3& axis, double degrees);
};

// Camera looking at the box centre from the given anatomical side, at a distance that fits a
// sphere of `radiusMm` into the view. Anterior: from the patient's front (+y), head up.
Camera standardViewCamera(StandardView view, const glm::dvec3& centreMm, double radiusMm, double fovYDegrees = 30.0);

} // namespace ves
