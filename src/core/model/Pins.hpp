#pragma once
// Pins (issue 17, item 4): numbered marks a student puts on a surface, each with a note. A pin is
// placed where a click meets the rendered surface (the ID map's depth along the pixel's ray) and
// labelled like a structure, by the same label layout. Plain data and geometry, no GL, no Qt.
// The geometry is the renderer's: a pixel's ray starts where it enters the volume's box (or at
// the near plane, when that is inside the box), and the ID map's depth is in mm from there.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Camera.hpp"
#include "core/model/Volume.hpp"

namespace ves {

inline constexpr std::size_t kMaxPins = 99;             // numbers of one or two digits
inline constexpr std::size_t kMaxPinNoteBytes = 500;    // a note, not an essay
inline constexpr std::size_t kPinCaptionNoteChars = 40; // of the note in the pin's label

struct Pin {
    glm::dvec3 positionMm{0.0};
    std::string note;
    std::int64_t labelValue = 0; // the structure it was placed on (0: none); hidden with it
    bool operator==(const Pin&) const = default;
};

// The label of pin `index` (numbered from 1): "3: Portal vein enters here", or "3" without a
// note; a note longer than kPinCaptionNoteChars characters (UTF-8 aware) is cut with "...", and
// line breaks become spaces.
std::string pinCaption(std::size_t index, const std::string& note);

// The world point the renderer shows at `ndc` (-1..1, y up) when the ID map's depth there is
// `depthMm`: `camera` seeing the box of `grid` in a view of width / height `aspect`, with the
// renderer's near plane (sceneRadiusMm). Nullopt when the ray misses the box or
// the depth is negative (nothing was hit).
std::optional<glm::dvec3> pointAtDepth(const Camera& camera, double aspect, const VolumeGrid& grid, glm::dvec2 ndc,
                                       double depthMm);

// The same for pixel (x, yDown) of an ID map of width x height pixels (row 0 at the top), through
// the pixel's centre as the renderer cast its ray there: what Shift + click and --pin place a pin on.
std::optional<glm::dvec3> pointAtPixel(const Camera& camera, const VolumeGrid& grid, int width, int height, int x,
                                       int yDown, double depthMm);

// Where a world point appears in the view: its ndc and its depth along that pixel's ray in mm
// from where the ray enters the box (the ID map's depth of a surface at that point). Nullopt
// behind the camera or outside the view.
struct ScreenPoint {
    glm::dvec2 ndc{0.0};
    double depthMm = 0.0;
};
std::optional<ScreenPoint> projectToScreen(const Camera& camera, double aspect, const VolumeGrid& grid,
                                           const glm::dvec3& pointMm);
// The scene radius of the renderer's projection (Camera::projectionMatrix) for `grid`: half the
// longest diagonal of its box.
double sceneRadiusMm(const VolumeGrid& grid);

// Whether a pin at depth `pinDepthMm` is seen when the ID map shows depth `mapDepthMm` at its
// pixel: nothing in front of it by more than `toleranceMm` (a map without a hit, depth < 0, hides
// nothing).
bool pinSeen(double pinDepthMm, double mapDepthMm, double toleranceMm);

} // namespace ves
