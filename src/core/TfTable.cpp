#include "TfTable.hpp"

#include <algorithm>
#include <cmath>

namespace ves {

std::vector<float> buildTfTexels(const Scene& scene, double stepMm)
{
    const std::size_t rows = std::max<std::size_t>(1, scene.segments.size());
    std::vector<float> texels(rows * kTfWidth * 4);
    for (std::size_t row = 0; row < rows; ++row) {
        const TransferFunction tf = scene.segmentTf(row);
        for (int x = 0; x < kTfWidth; ++x) {
            const double hu = kTfMinHu + (kTfMaxHu - kTfMinHu) * x / (kTfWidth - 1);
            const glm::vec3 c = tf.colorAt(hu);
            float* t = &texels[(row * kTfWidth + static_cast<std::size_t>(x)) * 4];
            t[0] = c.r;
            t[1] = c.g;
            t[2] = c.b;
            t[3] = static_cast<float>(correctedOpacity(tf.opacityAt(hu), stepMm));
        }
    }
    return texels;
}

double importanceBound(const Scene& scene, const ShaderVariant& variant)
{
    const ImportanceWeights& w = scene.settings.weights;
    double maxSegment = 0.0;
    for (const double importance : scene.effectiveImportances())
        maxSegment = std::max(maxSegment, importance);
    double bound = w.intensity + w.gradient + w.silhouette;
    if (variant.has(kMeasureSegment))
        bound += w.segment * maxSegment;
    if (variant.has(kMeasureBackground))
        bound = std::max(bound, w.background);
    return bound;
}

double importanceExitSlack(const RenderSettings& settings)
{
    return std::clamp(1.0 - settings.ertThreshold, 0.0, 1.0);
}

double gradientPerDifference(const glm::dmat4& textureToWorld, const glm::ivec3& dims, double gradientFullScaleHuPerMm)
{
    const glm::dmat3 gradientToWorld = glm::transpose(glm::inverse(glm::dmat3(textureToWorld)));
    double frobenius = 0.0;
    for (int c = 0; c < 3; ++c) {
        const glm::dvec3 column = gradientToWorld[c] * static_cast<double>(dims[c]);
        frobenius += glm::dot(column, column);
    }
    const double gradientScale = gradientFullScaleHuPerMm / (kTfMaxHu - kTfMinHu);
    return std::sqrt(frobenius) / 2.0 / gradientScale;
}

ImportanceMeasureBound importanceMeasureBound(const Scene& scene, const ShaderVariant& variant,
                                              double gradientPerDifference)
{
    const ImportanceWeights& w = scene.settings.weights;
    ImportanceMeasureBound m;
    m.intensityWeight = variant.has(kMeasureIntensity) ? w.intensity : 0.0;
    m.gradientWeight = variant.has(kMeasureGradient) ? w.gradient : 0.0;
    m.silhouetteWeight = variant.has(kMeasureSilhouette) ? w.silhouette : 0.0;
    m.segmentWeight = variant.has(kMeasureSegment) ? w.segment : 0.0;
    m.silhouetteP = scene.settings.silhouetteP;
    m.segmentImportance = scene.effectiveImportances();
    // With smooth boundaries normals come from the label membership: only |g| <= 1 holds.
    m.gradientPerDifference = variant.has(kSmoothBoundaries) ? HUGE_VAL : gradientPerDifference;
    return m;
}

} // namespace ves
