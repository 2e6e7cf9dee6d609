#pragma once
// Transfer functions: piecewise-linear colour and opacity over Hounsfield units. Opacity is per
// millimetre of path (VTK's scalar opacity with unit distance 1 mm); the renderer corrects it for
// its step length with a_step = 1 - (1 - a)^stepMm.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

struct TransferFunction {
    struct ColorPoint {
        double hu;
        glm::vec3 rgb;
    };
    struct OpacityPoint {
        double hu;
        double opacityPerMm;
    };
    std::vector<ColorPoint> color;     // sorted by hu
    std::vector<OpacityPoint> opacity; // sorted by hu

    glm::vec3 colorAt(double hu) const;
    double opacityAt(double hu) const;
};

// {"color": [[hu, r, g, b], ...], "opacity": [[hu, a], ...]}; r, g, b, a in 0..1. Throws
// LoadError (with the source name) for malformed JSON, wrong shapes, values out of range or
// unsorted points.
TransferFunction parseTransferFunctionJson(std::string_view json, const std::string& sourceName);
// A TF of thousands of points is a few hundred KiB; larger files are rejected before reading.
inline constexpr std::uintmax_t kMaxTransferFunctionFileBytes = std::uintmax_t(16) << 20;
TransferFunction readTransferFunctionFile(const std::filesystem::path& path);
std::string writeTransferFunctionJson(const TransferFunction& tf);

// The default TF of a segment: its colour everywhere, opacity ramping from 0 at -950 HU to
// `opacityPerMm` at -750 HU so that air inside a label (bowel gas, partial-volume rims) stays clear.
TransferFunction segmentTransferFunction(const glm::vec3& color, double opacityPerMm);

// A CT preset for unsegmented volumes: soft tissue faint, bone opaque.
TransferFunction defaultCtTransferFunction();

// Opacity of one step of `stepMm` from a per-mm opacity, computed in double (exact for any step;
// 0 and 1 stay exactly 0 and 1).
double correctedOpacity(double opacityPerMm, double stepMm);

} // namespace ves
