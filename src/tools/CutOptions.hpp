#pragma once
// vesalius-render's cut options: --cut ORIENTATION[:MM] (repeatable), --crop x0,x1,y0,y1,z0,z1 and
// --cut-face ct|labels, parsed from text and applied to a scene's cuts (core/model/Cuts.hpp) once
// the data set, and so the default positions and the volume's extent, are known.
#include <optional>
#include <string>
#include <vector>

#include "core/model/Scene.hpp"
#include "core/model/Volume.hpp"
#include "core/slice/SliceGeometry.hpp"

namespace ves {

struct CutRequest {
    SliceOrientation orientation = SliceOrientation::Axial;
    std::optional<double> positionMm; // along the world normal; none: the volume's centre
    std::string text;                 // as given, for messages
};

// What --cut, --crop and --cut-face asked for (each optional: what is absent keeps the session's).
struct CutOptions {
    std::vector<CutRequest> planes; // replace the session's planes when not empty
    std::optional<CropBox> crop;
    std::optional<CutFace> face;
    std::optional<CtWindow> window; // --window: the caps' grey (as for slices)
    bool any() const { return !planes.empty() || crop || face; }
};

// Each returns the message for a bad value (naming the option and what to give), or nullopt.
std::optional<std::string> parseCutOption(const std::string& text, CutOptions& options);
std::optional<std::string> parseCropOption(const std::string& text, CutOptions& options);
std::optional<std::string> parseCutFaceOption(const std::string& text, CutOptions& options);

// Applies `options` to `scene.cuts` for a volume on `grid`. Throws std::runtime_error with a
// message naming the option for a plane outside the volume's extent, more planes than
// kMaxCutPlanes, or cuts that cannot be rendered (invalidReason: e.g. an inverted crop box).
void applyCutOptions(const CutOptions& options, const VolumeGrid& grid, Scene& scene);

} // namespace ves
