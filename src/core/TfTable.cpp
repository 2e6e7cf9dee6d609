#include "TfTable.hpp"

#include <algorithm>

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
    for (const SegmentState& seg : scene.segments)
        if (seg.visibility != SegmentVisibility::Hidden)
            maxSegment = std::max(maxSegment, seg.importance);
    double bound = w.intensity + w.gradient + w.silhouette;
    if (variant.has(kMeasureSegment))
        bound += w.segment * maxSegment;
    if (variant.has(kMeasureBackground))
        bound = std::max(bound, w.background);
    return bound;
}

} // namespace ves
