#pragma once
// Shader variants (R7), GL-free so that the renderer and the CPU reference share them: a bitmask of the effects a scene
// calls for. Each set bit becomes one #define; everything else is compiled out of the ray caster, not branched around.
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/Scene.hpp"

namespace ves {

enum VariantFlag : std::uint32_t {
    kSegmented = 1u << 0, // label texture and per-segment TF rows
    kShadingBlinnPhong = 1u << 1,
    kShadingTone = 1u << 2,
    kImportance = 1u << 3, // importance-aware composition
    kMeasureIntensity = 1u << 4,
    kMeasureGradient = 1u << 5,
    kMeasureSilhouette = 1u << 6,
    kMeasureSegment = 1u << 7,
    kMeasureBackground = 1u << 8,
    kLens = 1u << 9,      // focus lens weight on the importance
    kIdOutput = 1u << 10, // second render target: segment id and depth
    kSilhouetteDarkening = 1u << 11,
    kEmptySpaceSkipping = 1u << 12, // jump over blocks the occupancy grid marks empty
    kSmoothBoundaries = 1u << 13,   // trilinear label membership and its gradient (R9)
    kVariantFlagCount = 14,
};

struct ShaderVariant {
    std::uint32_t flags = 0;

    // The variant a scene needs: only effects with a visible result are switched on.
    static ShaderVariant forScene(const Scene& scene, bool segmented, bool idOutput);
    bool has(VariantFlag f) const { return (flags & f) != 0; }
    bool needsGradient() const;
    // Empty when the combination is valid, else why not.
    std::string invalidReason() const;
    std::vector<std::string> defines() const;
    std::string name() const;
};

// Every valid variant (for the test that compiles and renders each once).
std::vector<ShaderVariant> allValidVariants();

} // namespace ves
