#include "core/raycast/TfTable.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "core/raycast/Composition.hpp"

namespace ves {

namespace {

// Row texels of `tf` into `out` (kTfWidth * 4 floats); rgb 0 when `withColour` is false.
void sampleRow(const TransferFunction& tf, double stepMm, bool withColour, float* out)
{
    for (int x = 0; x < kTfWidth; ++x) {
        const double hu = kTfMinHu + (kTfMaxHu - kTfMinHu) * x / (kTfWidth - 1);
        float* t = out + static_cast<std::size_t>(x) * 4;
        if (withColour) {
            const glm::vec3 c = tf.colorAt(hu);
            t[0] = c.r;
            t[1] = c.g;
            t[2] = c.b;
        }
        t[3] = static_cast<float>(correctedOpacity(tf.opacityAt(hu), stepMm));
    }
}

// The colour of `tf` when it is the same at every HU (what colorAt gives for no points too).
std::optional<glm::vec3> constantColour(const TransferFunction& tf)
{
    if (tf.color.empty())
        return glm::vec3(1.0f);
    for (const TransferFunction::ColorPoint& p : tf.color)
        if (p.rgb != tf.color.front().rgb)
            return std::nullopt;
    return tf.color.front().rgb;
}

// What determines a compact row: the opacity points, and the colour points when the colour varies.
std::vector<double> rowKey(const TransferFunction& tf, bool colourInRow)
{
    std::vector<double> key;
    key.reserve(2 + 2 * tf.opacity.size() + (colourInRow ? 4 * tf.color.size() : 0));
    key.push_back(static_cast<double>(tf.opacity.size()));
    for (const TransferFunction::OpacityPoint& p : tf.opacity) {
        key.push_back(p.hu);
        key.push_back(p.opacityPerMm);
    }
    key.push_back(colourInRow ? static_cast<double>(tf.color.size()) : -1.0);
    if (colourInRow)
        for (const TransferFunction::ColorPoint& p : tf.color)
            key.insert(key.end(), {p.hu, p.rgb.r, p.rgb.g, p.rgb.b});
    return key;
}

} // namespace

std::vector<std::uint32_t> TfTable::segmentRows() const
{
    std::vector<std::uint32_t> out(segments.size());
    for (std::size_t s = 0; s < segments.size(); ++s)
        out[s] = static_cast<std::uint32_t>(rowOf(s));
    return out;
}

TfTable buildTfTable(const Scene& scene, double stepMm, std::size_t maxOwnRowSegments, int maxRowsPerLayer)
{
    const std::size_t segments = std::max<std::size_t>(1, scene.segments.size());
    const bool compact = segments > maxOwnRowSegments;
    TfTable table;
    table.segments.resize(segments);
    std::vector<TransferFunction> rowTfs; // per row, the TF it samples
    std::vector<bool> rowColour;          // per row, whether it holds the colour
    std::map<std::vector<double>, std::size_t> rowOfKey;
    for (std::size_t s = 0; s < segments; ++s) {
        TransferFunction tf = scene.segmentTf(s);
        const std::optional<glm::vec3> colour = compact ? constantColour(tf) : std::nullopt;
        std::size_t row = rowTfs.size();
        bool added = true;
        if (compact) {
            const auto inserted = rowOfKey.try_emplace(rowKey(tf, !colour), rowTfs.size());
            row = inserted.first->second;
            added = inserted.second;
        }
        if (added) {
            rowTfs.push_back(std::move(tf));
            rowColour.push_back(!colour);
        }
        table.segments[s] = glm::vec4(colour ? *colour : glm::vec3(-1.0f, 0.0f, 0.0f), static_cast<float>(row));
    }
    table.rows = static_cast<int>(rowTfs.size());
    table.layers = (table.rows + maxRowsPerLayer - 1) / maxRowsPerLayer;
    table.rowsPerLayer = (table.rows + table.layers - 1) / table.layers;
    table.texels.assign(static_cast<std::size_t>(table.layers) * table.rowsPerLayer * kTfWidth * 4, 0.0f);
    for (std::size_t r = 0; r < rowTfs.size(); ++r)
        sampleRow(rowTfs[r], stepMm, rowColour[r], &table.texels[r * kTfWidth * 4]);
    return table;
}
LinearTaps linearTaps(double u, int n)
{
    const double x = u * n - 0.5;
    const double base = std::floor(x);
    const int i = static_cast<int>(base);
    return {std::clamp(i, 0, n - 1), std::clamp(i + 1, 0, n - 1), x - base};
}

glm::dvec4 classifySample(const TfTable& table, double intensity, int segment)
{
    const glm::vec4& entry =
        table.segments[static_cast<std::size_t>(std::clamp(segment, 0, static_cast<int>(table.segments.size()) - 1))];
    const int row = static_cast<int>(entry.a);
    const int layer = row / table.rowsPerLayer;
    const double tfX = (intensity * (kTfWidth - 1) + 0.5) / kTfWidth;
    const LinearTaps x = linearTaps(tfX, kTfWidth);
    const LinearTaps y = linearTaps((row - layer * table.rowsPerLayer + 0.5) / table.rowsPerLayer, table.rowsPerLayer);
    const auto texel = [&](int i, int j) {
        const float* t =
            &table.texels[((static_cast<std::size_t>(layer) * table.rowsPerLayer + static_cast<std::size_t>(j)) *
                               kTfWidth +
                           static_cast<std::size_t>(i)) *
                          4];
        return glm::dvec4(t[0], t[1], t[2], t[3]);
    };
    const glm::dvec4 r0 = glm::mix(texel(x.i0, y.i0), texel(x.i1, y.i0), x.weight);
    const glm::dvec4 r1 = glm::mix(texel(x.i0, y.i1), texel(x.i1, y.i1), x.weight);
    glm::dvec4 classified = glm::mix(r0, r1, y.weight);
    if (entry.r >= 0.0f)
        classified = glm::dvec4(glm::dvec3(entry), classified.a);
    return classified;
}

double importanceBound(const Scene& scene, const ShaderVariant& variant)
{
    const ImportanceWeights& w = scene.settings.weights;
    double maxSegment = 0.0;
    for (const double importance : scene.effectiveImportances())
        maxSegment = std::max(maxSegment, importance);
    double bound = w.intensity + w.gradient + w.silhouette * silhouetteViewFactor(scene.settings);
    if (variant.has(kMeasureSegment))
        bound += w.segment * maxSegment;
    if (variant.has(kMeasureBackground))
        bound = std::max(bound, w.background);
    return bound;
}

double silhouetteViewFactor(const RenderSettings& settings)
{
    // smoothstep(s1, s2, x) never falls as x = 1 - |V.N| grows, and x <= 1.
    return silhouetteness(1.0, 0.0, settings.silhouetteS1, settings.silhouetteS2, 1.0);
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
    m.silhouetteViewFactor = silhouetteViewFactor(scene.settings);
    m.segmentImportance = scene.effectiveImportances();
    // With smooth boundaries normals come from the label membership: only |g| <= 1 holds.
    m.gradientPerDifference = variant.has(kSmoothBoundaries) ? HUGE_VAL : gradientPerDifference;
    return m;
}

} // namespace ves
