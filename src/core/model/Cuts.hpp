#pragma once
// Cut planes and the crop box: which parts of the volume the 3D view removes, and what the cut
// faces (the caps) show. Plain data in the scene (Scene::cuts), shared by the window, the CLI, the
// sessions, the GPU renderer and its CPU twin. Positions are world RAS mm (+x toward the patient's
// right, +y anterior, +z superior); the renderers turn the cuts into texture-space half-spaces per
// frame (core/raycast/CutClipping.hpp).
//
// The cap rule (docs/RENDERING.md, "Cuts"): where a ray enters the kept part of the volume through
// a cut plane or a crop-box face, and the CT there is at least kCapMinHu, the ray's first sample
// is an opaque cap: the CT's grey under `window` (or, with CutFace::Labels, the colour of the
// visible structure there). Over air (below kCapMinHu) there is no cap and the ray goes on.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/CtWindow.hpp"

namespace ves {

// Which side of a cut plane is removed: the half-space the camera is in (re-decided every frame,
// so orbiting to the other side opens the body from there), or always the side the normal points
// to (Positive) or the other one (Negative).
enum class CutSide { FacingCamera, Positive, Negative };
std::string toString(CutSide side); // "camera", "positive", "negative"
std::optional<CutSide> cutSideFromString(const std::string& name);

// What a cap shows: the CT under the cut window, or the label colours (CT grey where no visible
// structure is).
enum class CutFace { Ct, Labels };
std::string toString(CutFace face); // "ct", "labels"
std::optional<CutFace> cutFaceFromString(const std::string& name);

// A plane through `pointMm` with the unit normal `normal` (world).
struct CutPlane {
    glm::dvec3 pointMm{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};
    CutSide removes = CutSide::FacingCamera;

    // The plane perpendicular to world axis `axis` (0 = x: sagittal, 1 = y: coronal, 2 = z: axial)
    // at `positionMm` along it, the normal the +axis.
    static CutPlane alongWorldAxis(int axis, double positionMm, CutSide removes = CutSide::FacingCamera);
    // The world axis the normal is (+ or -), or -1 for an oblique plane.
    int worldAxis() const;
    // The position along worldAxis() (the point's component), for axis-aligned planes.
    double positionMm() const;
};

// An axis-aligned box in world mm; with `enabled`, everything outside it is removed.
struct CropBox {
    bool enabled = false;
    glm::dvec3 minMm{0.0}, maxMm{0.0};
};

// The CT value below which a cut face is open (air): air is about -1000 HU, lung parenchyma
// -900..-700 HU and fat about -100 HU, so air around the body and gas in the bowel leave holes,
// the lungs and every tissue are capped.
inline constexpr double kCapMinHu = -900.0;
// Cut planes at once; with the crop box's six faces the renderers clip by at most this + 6.
inline constexpr std::size_t kMaxCutPlanes = 3;
inline constexpr std::size_t kMaxClipHalfSpaces = kMaxCutPlanes + 6;

struct Cuts {
    std::vector<CutPlane> planes; // at most kMaxCutPlanes
    CropBox crop;
    CutFace face = CutFace::Ct;
    CtWindow window = kSoftTissueWindow; // the grey of CT caps

    bool active() const { return !planes.empty() || crop.enabled; }
};

// Empty when `cuts` can be rendered, else what is wrong and what to do: too many planes, a point
// or normal that is not finite, a normal of zero length, a crop box that is not finite, inverted
// (min above max) or empty (min equal to max) along an axis (named), a window width <= 0.
std::string invalidReason(const Cuts& cuts);

// A world half-space that is removed: the points x with dot(normal, x) > offsetMm. Entering the
// kept part through its boundary is a cut face (for cut planes and crop faces alike).
struct RemovedHalfSpace {
    glm::dvec3 normal{0.0};
    double offsetMm = 0.0;
};

// The half-spaces the cuts remove for a camera at `cameraMm`: one per plane (a FacingCamera plane
// removes the camera's side; a camera exactly on the plane removes the + side) and, with the crop
// box, its six faces. Normals unit length. Preconditions: invalidReason(cuts) is empty.
std::vector<RemovedHalfSpace> removedHalfSpaces(const Cuts& cuts, const glm::dvec3& cameraMm);

} // namespace ves
