#include "core/raycast/ShaderVariant.hpp"

#include <array>

namespace ves {

namespace {

const std::array<const char*, kVariantFlagCount> kDefineNames = {
    "SEGMENTED",        "SHADING_BLINN_PHONG",  "SHADING_TONE",         "IMPORTANCE",         "MEASURE_INTENSITY",
    "MEASURE_GRADIENT", "MEASURE_SILHOUETTE",   "MEASURE_SEGMENT",      "MEASURE_BACKGROUND", "LENS",
    "ID_OUTPUT",        "SILHOUETTE_DARKENING", "EMPTY_SPACE_SKIPPING", "SMOOTH_BOUNDARIES",
};

} // namespace

ShaderVariant ShaderVariant::forScene(const Scene& scene, bool segmented, bool idOutput)
{
    const RenderSettings& s = scene.settings;
    ShaderVariant v;
    if (segmented)
        v.flags |= kSegmented;
    if (s.shading == ShadingMode::BlinnPhong)
        v.flags |= kShadingBlinnPhong;
    else if (s.shading == ShadingMode::Tone)
        v.flags |= kShadingTone;
    if (s.emptySpaceSkipping)
        v.flags |= kEmptySpaceSkipping;
    if (s.smoothBoundaries && segmented)
        v.flags |= kSmoothBoundaries;
    if (s.silhouetteDarkening > 0.0)
        v.flags |= kSilhouetteDarkening;
    const ImportanceWeights& w = s.weights;
    // The lens always composites importance-aware inside (Scene::importanceCompositionActive).
    if (scene.importanceCompositionActive() && w.global > 0.0 && w.anyMeasure()) {
        bool segmentMeasure = false;
        if (segmented && w.segment > 0.0)
            for (const double importance : scene.effectiveImportances())
                segmentMeasure = segmentMeasure || importance > 0.0;
        const std::uint32_t measures =
            (w.intensity > 0 ? kMeasureIntensity : 0u) | (w.gradient > 0 ? kMeasureGradient : 0u) |
            (w.silhouette > 0 ? kMeasureSilhouette : 0u) | (segmentMeasure ? kMeasureSegment : 0u) |
            (w.background > 0 ? kMeasureBackground : 0u);
        if (measures != 0) {
            v.flags |= kImportance | measures;
            if (scene.lens.enabled)
                v.flags |= kLens;
        }
    }
    if (idOutput && segmented)
        v.flags |= kIdOutput;
    return v;
}

bool ShaderVariant::needsGradient() const
{
    return has(kShadingBlinnPhong) || has(kShadingTone) || has(kMeasureGradient) || has(kMeasureSilhouette) ||
           has(kSilhouetteDarkening);
}

std::string ShaderVariant::invalidReason() const
{
    if (flags >> kVariantFlagCount)
        return "unknown flag bits";
    if (has(kShadingBlinnPhong) && has(kShadingTone))
        return "two shading modes";
    const std::uint32_t measures =
        kMeasureIntensity | kMeasureGradient | kMeasureSilhouette | kMeasureSegment | kMeasureBackground;
    if (has(kImportance) && !(flags & measures))
        return "importance-aware composition without any measure";
    if (!has(kImportance) && ((flags & measures) || has(kLens)))
        return "importance measures or lens without importance-aware composition";
    if (!has(kSegmented) && (has(kMeasureSegment) || has(kIdOutput) || has(kSmoothBoundaries)))
        return "segment measure, ID output or smooth boundaries without a label map";
    return {};
}

std::vector<std::string> ShaderVariant::defines() const
{
    std::vector<std::string> out;
    for (unsigned bit = 0; bit < kVariantFlagCount; ++bit)
        if (flags & (1u << bit))
            out.emplace_back(kDefineNames[bit]);
    if (needsGradient())
        out.emplace_back("NEEDS_GRADIENT");
    return out;
}

std::string ShaderVariant::name() const
{
    std::string n;
    for (const std::string& d : defines())
        n += (n.empty() ? "" : "+") + d;
    return n.empty() ? "PLAIN" : n;
}

std::vector<ShaderVariant> allValidVariants()
{
    std::vector<ShaderVariant> out;
    for (std::uint32_t f = 0; f < (1u << kVariantFlagCount); ++f) {
        const ShaderVariant v{f};
        if (v.invalidReason().empty())
            out.push_back(v);
    }
    return out;
}

} // namespace ves
