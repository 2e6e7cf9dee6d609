#include "core/raycast/ReferenceRenderer.hpp"

#include "core/raycast/TfTable.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include "core/raycast/Composition.hpp"
#include "core/raycast/CutClipping.hpp"
#include "core/raycast/GradientField.hpp"
#include "core/raycast/LabelSmoothing.hpp"

namespace ves {

namespace {

constexpr double kTfRangeHu = kTfMaxHu - kTfMinHu;

// The CT as the GPU stores it: R16 normalized over the TF domain (twin of normalizedHu in
// VolumeRenderer.cpp), the quantization to 1/65535 included.
class IntensityTexture {
public:
    explicit IntensityTexture(const Volume& ct) : m_dims(ct.grid.dims), m_values(ct.values.size())
    {
        std::vector<std::uint16_t> normalized(ct.values.size());
        for (std::size_t i = 0; i < ct.values.size(); ++i) {
            const double t = std::clamp((static_cast<double>(ct.values[i]) - kTfMinHu) / kTfRangeHu, 0.0, 1.0);
            normalized[i] = static_cast<std::uint16_t>(std::lround(t * 65535.0));
            m_values[i] = static_cast<double>(normalized[i]) / 65535.0;
        }
        const std::vector<std::int16_t> packed = packCentralDifferences(normalized, m_dims);
        m_differences.resize(packed.size());
        for (std::size_t i = 0; i < packed.size(); ++i)
            m_differences[i] = centralDifferenceValue(packed[i]);
    }

    // texture(u_intensity, p).w with GL_LINEAR and GL_CLAMP_TO_EDGE.
    double sample(const glm::dvec3& p) const
    {
        return trilinear(p, [this](std::size_t v) { return m_values[v]; });
    }

    // The decoded texture(u_intensity, p).xyz: the voxels' packed central differences, filtered like the CT.
    glm::dvec3 differences(const glm::dvec3& p) const
    {
        return trilinear(p, [this](std::size_t v) {
            return glm::dvec3(m_differences[3 * v], m_differences[3 * v + 1], m_differences[3 * v + 2]);
        });
    }

private:
    // GL's trilinear filter with clamp-to-edge of the per-voxel values valueAt(voxel index).
    template <typename ValueAt>
    std::invoke_result_t<ValueAt, std::size_t> trilinear(const glm::dvec3& p, ValueAt valueAt) const
    {
        const LinearTaps x = linearTaps(p.x, m_dims.x), y = linearTaps(p.y, m_dims.y), z = linearTaps(p.z, m_dims.z);
        const auto at = [&](int i, int j, int k) {
            return valueAt(
                static_cast<std::size_t>(i) +
                static_cast<std::size_t>(m_dims.x) *
                    (static_cast<std::size_t>(j) + static_cast<std::size_t>(m_dims.y) * static_cast<std::size_t>(k)));
        };
        const auto lerp = [](const auto& a, const auto& b, double w) { return a + (b - a) * w; };
        const auto row = [&](int j, int k) { return lerp(at(x.i0, j, k), at(x.i1, j, k), x.weight); };
        const auto front = lerp(row(y.i0, z.i0), row(y.i1, z.i0), y.weight);
        const auto back = lerp(row(y.i0, z.i1), row(y.i1, z.i1), y.weight);
        return lerp(front, back, z.weight);
    }

    glm::ivec3 m_dims;
    std::vector<double> m_values;
    std::vector<double> m_differences; // three per voxel: packCentralDifferences as the GPU reads them
};

// GLSL smoothstep.
double smoothstep(double edge0, double edge1, double x)
{
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Smooth segment boundaries (R9) from their definition (core/raycast/LabelSmoothing.hpp), without the
// GPU's shortcut (the one-fetch interior path): a segment's membership at p is the trilinear blend of
// the 8 nearest voxels' shares of it, and its gradient the blend of their own-share differences
// (negated at voxels of another label). Reads the words the GPU reads (packSmoothLabels, in the format the GPU picks
// for these labels when it does not downsample them: the compact words' differences are rounded).
class SmoothLabels {
public:
    SmoothLabels(const LabelMap& labels)
        : m_dims(labels.grid.dims), m_format(smoothWordFormat(labels.segmentIndex)),
          m_words(packSmoothLabels(labels.segmentIndex, m_dims, SmoothWordOrder::XFastest, m_format))
    {
    }

    // A voxel's share of `segment` (clamped to the volume): its own share, or 1 - that for another label.
    double share(glm::ivec3 v, int segment) const
    {
        const SmoothVoxel voxel = voxelAt(v);
        const double own = voxel.share / 255.0;
        return voxel.label == segment ? own : 1.0 - own;
    }

    double membership(const glm::dvec3& p, int segment) const
    {
        const Corners c = corners(p);
        double m = 0.0;
        for (int i = 0; i < 8; ++i)
            m += c.weight[i] * share(c.voxel[i], segment);
        return m;
    }

    // The segment with the largest summed trilinear weight among the 8 corners (the first corner's
    // label wins a tie, as in the shader's loop).
    int segmentAt(const glm::dvec3& p) const
    {
        const Corners c = corners(p);
        double bestWeight = -1.0;
        int best = 0;
        for (int i = 0; i < 8; ++i) {
            const int label = labelAt(c.voxel[i]);
            double weight = 0.0;
            for (int j = 0; j < 8; ++j)
                weight += labelAt(c.voxel[j]) == label ? c.weight[j] : 0.0;
            if (weight > bestWeight) {
                bestWeight = weight;
                best = label;
            }
        }
        return best;
    }

    // Texture-space gradient of the membership of `segment`: per corner the central difference of
    // its own label's share over one voxel each way (negated where the corner has another label:
    // its share of `segment` is then 1 - its own), blended with the trilinear weights.
    glm::dvec3 membershipGradient(const glm::dvec3& p, int segment) const
    {
        const Corners c = corners(p);
        glm::dvec3 g(0.0);
        for (int i = 0; i < 8; ++i) {
            const SmoothVoxel voxel = voxelAt(c.voxel[i]);
            const double sign = voxel.label == segment ? 1.0 : -1.0;
            g += c.weight[i] * sign * voxel.difference;
        }
        // Differences span two voxels and are in 1/255 units.
        return g * (0.5 / 255.0) * glm::dvec3(m_dims);
    }

private:
    struct Corners {
        glm::ivec3 voxel[8];
        double weight[8];
    };
    Corners corners(const glm::dvec3& p) const
    {
        const glm::dvec3 c = p * glm::dvec3(m_dims) - 0.5;
        const glm::dvec3 base = glm::floor(c), f = c - base;
        Corners out;
        for (int i = 0; i < 8; ++i) {
            const glm::ivec3 o(i & 1, (i >> 1) & 1, (i >> 2) & 1);
            out.voxel[i] = glm::ivec3(base) + o;
            const glm::dvec3 w = glm::mix(1.0 - f, f, glm::dvec3(o));
            out.weight[i] = w.x * w.y * w.z;
        }
        return out;
    }
    std::size_t indexOf(glm::ivec3 v) const
    {
        v = glm::clamp(v, glm::ivec3(0), m_dims - 1);
        return static_cast<std::size_t>(v.x) +
               static_cast<std::size_t>(m_dims.x) *
                   (static_cast<std::size_t>(v.y) + static_cast<std::size_t>(m_dims.y) * v.z);
    }
    SmoothVoxel voxelAt(glm::ivec3 v) const
    {
        return decodeSmoothVoxel(&m_words[static_cast<std::size_t>(smoothWordsPerVoxel(m_format)) * indexOf(v)],
                                 m_format);
    }
    int labelAt(glm::ivec3 v) const
    {
        return smoothWordLabel(m_words[static_cast<std::size_t>(smoothWordsPerVoxel(m_format)) * indexOf(v)], m_format);
    }

    glm::ivec3 m_dims;
    SmoothWordFormat m_format;
    std::vector<std::uint32_t> m_words; // packSmoothLabels, x fastest
};

// Per-frame constants: what VolumeRenderer::render sets as uniforms, in double.
struct Frame {
    ShaderVariant effects;
    glm::ivec3 dims{0};
    glm::dmat4 clipToTexture{1.0};
    glm::dmat3 textureToWorldDir{1.0};
    glm::dmat3 gradientToWorld{1.0};
    double stepMm = 1.0;
    TfTable tf;                            // the floats the GPU samples
    std::vector<double> segmentImportance; // u_segmentImportance: 0 for hidden segments
    double gradientScale = 1.0;            // normalized gradient per mm that counts as |g| = 1
    double importanceBound = 0.0;
    glm::dvec4 lens{0.0}; // centre x, y, radius, soft width in pixels
    CutFrame cuts;        // u_clipPlanes, u_cap
};

// clipRay() of the shader: the kept interval [start, end) in mm from the box entry, and whether
// the start lies on a cut.
struct Clip {
    double startMm = 0.0, endMm = 0.0;
    bool onCut = false;
};

Clip clipRay(const Frame& f, const glm::dvec3& entry, const glm::dvec3& direction, double lengthMm)
{
    Clip c{0.0, lengthMm, false};
    for (const glm::dvec4& plane : f.cuts.planes) {
        const glm::dvec3 n(plane);
        const double removedAtEntry = glm::dot(n, entry) - plane.w;
        const double perMm = glm::dot(n, direction) / lengthMm;
        if (perMm == 0.0) {
            if (removedAtEntry > 0.0)
                c.endMm = -1.0;
            continue;
        }
        const double tMm = -removedAtEntry / perMm;
        if (perMm > 0.0) {
            c.endMm = std::min(c.endMm, tMm);
        } else if (tMm > c.startMm) {
            c.startMm = tMm;
            c.onCut = true;
        }
    }
    return c;
}

// focusWeight() of the shader at window position (x, y) in pixels.
double focusWeight(const Frame& f, double x, double y)
{
    if (!f.effects.has(kLens))
        return 1.0;
    const double d = glm::length(glm::dvec2(x, y) - glm::dvec2(f.lens.x, f.lens.y));
    const double soft = std::max(f.lens.w, 1.0);
    return 1.0 - smoothstep(f.lens.z - 0.5 * soft, f.lens.z + 0.5 * soft, d);
}

// worldGradient() of the shader: the filtered central differences over two voxels (GradientField.hpp).
glm::dvec3 worldGradient(const Frame& f, const IntensityTexture& intensity, const glm::dvec3& p)
{
    return f.gradientToWorld * (intensity.differences(p) * (0.5 * glm::dvec3(f.dims)));
}

// The entry and exit points of the pixel's ray in texture space, as the entry/exit pass
// rasterizes them: the box's front face, or the near plane where the front face is clipped; no
// exit (background pixel) when the back face is clipped or the ray misses the box.
bool entryExit(const Frame& f, const glm::dvec2& ndc, glm::dvec3& entry, glm::dvec3& exit)
{
    const auto unproject = [&](double z) {
        const glm::dvec4 q = f.clipToTexture * glm::dvec4(ndc, z, 1.0);
        return glm::dvec3(q) / q.w;
    };
    const glm::dvec3 nearPoint = unproject(-1.0);
    const glm::dvec3 d = unproject(1.0) - nearPoint; // s in [0, 1] spans near to far plane
    double s0 = -std::numeric_limits<double>::infinity(), s1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (nearPoint[a] < 0.0 || nearPoint[a] > 1.0)
                return false;
            continue;
        }
        const double ta = (0.0 - nearPoint[a]) / d[a], tb = (1.0 - nearPoint[a]) / d[a];
        s0 = std::max(s0, std::min(ta, tb));
        s1 = std::min(s1, std::max(ta, tb));
    }
    if (s0 > s1 || s1 < 0.0 || s1 > 1.0)
        return false;
    entry = nearPoint + std::max(s0, 0.0) * d;
    exit = nearPoint + s1 * d;
    return true;
}

glm::dvec3 castRay(const Frame& f, const Scene& scene, const IntensityTexture& intensity, const LabelMap* labels,
                   const SmoothLabels* smooth, int px, int py, int width, int height)
{
    const RenderSettings& rs = scene.settings;
    const ShaderVariant& e = f.effects;
    const glm::dvec3 bg(rs.background);
    const double fragX = px + 0.5, fragY = py + 0.5; // gl_FragCoord.xy
    const glm::dvec2 ndc(2.0 * fragX / width - 1.0, 2.0 * fragY / height - 1.0);
    glm::dvec3 entry, exit;
    if (!entryExit(f, ndc, entry, exit))
        return bg;
    const glm::dvec3 rayTexture = exit - entry;
    const double lengthMm = glm::length(f.textureToWorldDir * rayTexture);
    RayState<double> ray;
    const double importanceScale = rs.weights.global * focusWeight(f, fragX, fragY);
    if (lengthMm > 0.0) {
        const glm::dvec3 viewDir = glm::normalize(-(f.textureToWorldDir * rayTexture));
        // sampleAt() of the shader: the CT, the segment and the classified sample at p.
        const auto sampleAt = [&](const glm::dvec3& p, double& value, int& segment, double& membership) {
            value = intensity.sample(p);
            segment = 0;
            membership = 1.0;
            if (smooth) {
                segment = smooth->segmentAt(p);
                membership = smooth->membership(p, segment);
            } else if (e.has(kSegmented)) {
                const glm::ivec3 voxel =
                    glm::clamp(glm::ivec3(glm::floor(p * glm::dvec3(f.dims))), glm::ivec3(0), f.dims - 1);
                segment = labels->at(voxel.x, voxel.y, voxel.z);
            }
            glm::dvec4 classified = classifySample(f.tf, value, segment);
            if (smooth)
                classified.a *= smoothstep(0.3, 0.7, membership); // the surface at membership 0.5
            return classified;
        };
        // sampleImportance() and composite() of the shader; true when the ray may stop.
        const auto composite = [&](const glm::dvec3& color, double alpha, double value, double gradientMagnitude,
                                   double sil, int segment) {
            if (e.has(kImportance)) {
                double measure = 0.0;
                if (e.has(kMeasureIntensity))
                    measure += rs.weights.intensity * value;
                if (e.has(kMeasureGradient))
                    measure += rs.weights.gradient * gradientMagnitude;
                if (e.has(kMeasureSilhouette))
                    measure += rs.weights.silhouette * sil;
                if (e.has(kMeasureSegment) && static_cast<std::size_t>(segment) < f.segmentImportance.size())
                    measure += rs.weights.segment * f.segmentImportance[static_cast<std::size_t>(segment)];
                compositeImportanceAware(ray, color, alpha, importanceScale * measure);
                // The early exit of shaders/lib/raymarch.glsl, with the same slack.
                return ray.alpha >= rs.ertThreshold &&
                       ray.importance + importanceExitSlack(rs) >= importanceScale * f.importanceBound;
            }
            compositeFrontToBack(ray, color, alpha);
            return ray.alpha >= rs.ertThreshold;
        };
        const Clip clip = clipRay(f, entry, rayTexture, lengthMm);
        bool stopped = false;
        if (clip.onCut && clip.startMm < clip.endMm) {
            // capCut() of the shader: an opaque, unshaded first sample over tissue.
            double value = 0.0, membership = 1.0;
            int segment = 0;
            const glm::dvec4 classified =
                sampleAt(entry + rayTexture * (clip.startMm / lengthMm), value, segment, membership);
            if (value >= f.cuts.cap.z) {
                glm::dvec3 color(std::clamp((value - f.cuts.cap.x) / f.cuts.cap.y, 0.0, 1.0));
                if (f.cuts.cap.w > 0.5 && segment > 0 && classified.a > 0.0)
                    color = glm::dvec3(classified);
                stopped = composite(color, 1.0, value, 0.0, 0.0, segment);
            }
        }
        // The first sample at or after the clipped start on the lattice (k + 0.5) * step; the GPU
        // accumulates tMm in float, here sample k is at exactly (k + 0.5) * step.
        const long firstK =
            clip.startMm > 0.5 * f.stepMm ? static_cast<long>(std::ceil(clip.startMm / f.stepMm - 0.5)) : 0;
        for (long k = firstK; !stopped; ++k) {
            const double tMm = (static_cast<double>(k) + 0.5) * f.stepMm;
            if (!(tMm < clip.endMm))
                break;
            const glm::dvec3 p = entry + rayTexture * (tMm / lengthMm);
            double value = 0.0, membership = 1.0;
            int segment = 0;
            const glm::dvec4 classified = sampleAt(p, value, segment, membership);
            if (classified.a <= 0.0)
                continue; // only visible samples are shaded and composited
            glm::dvec3 color(classified);
            double gLength = 0.0, gradientMagnitude = 0.0;
            glm::dvec3 normal = viewDir;
            if (e.needsGradient()) {
                // On a segment boundary the membership gradient, scaled to read like intensity.
                const glm::dvec3 g =
                    smooth && membership < 0.999
                        ? f.gradientToWorld * smooth->membershipGradient(p, segment) * (f.gradientScale * 4.0)
                        : worldGradient(f, intensity, p);
                gLength = glm::length(g);
                normal = gLength > 1e-6 ? -g / gLength : viewDir;
                gradientMagnitude = std::min(gLength / f.gradientScale, 1.0);
            }
            if (e.has(kShadingBlinnPhong) || e.has(kShadingTone)) {
                if (gLength > 1e-6)
                    color = e.has(kShadingTone) ? shadeTone(color, normal, viewDir, rs.ambient, rs.diffuse, rs.specular,
                                                            rs.shininess, glm::dvec3(rs.warmColor),
                                                            glm::dvec3(rs.coolColor), rs.warmFactor, rs.coolFactor)
                                                : shadeBlinnPhong(color, normal, viewDir, rs.ambient, rs.diffuse,
                                                                  rs.specular, rs.shininess);
                else
                    color *= rs.ambient + rs.diffuse; // homogeneous region: unlit
            }
            double sil = 0.0;
            if (e.has(kMeasureSilhouette) || e.has(kSilhouetteDarkening))
                sil = silhouetteness(gradientMagnitude, glm::dot(viewDir, normal), rs.silhouetteS1, rs.silhouetteS2,
                                     rs.silhouetteP);
            if (e.has(kSilhouetteDarkening))
                color *= std::exp(-rs.silhouetteDarkening * sil);
            if (composite(color, classified.a, value, gradientMagnitude, sil, segment))
                break;
        }
    }
    if (e.has(kMeasureBackground)) {
        // The background is the ray's last sample: opaque, with its own importance.
        compositeImportanceAware(ray, bg, 1.0, importanceScale * rs.weights.background);
        return ray.color;
    }
    return ray.color + (1.0 - ray.alpha) * bg;
}

} // namespace

double referenceStepMm(const Volume& ct, const Scene& scene)
{
    return ct.grid.minSpacingMm() / std::max(scene.settings.samplesPerVoxel, 1e-3);
}

ReferenceImage renderReference(const Volume& ct, const LabelMap* labels, const Scene& scene, int width, int height)
{
    return renderReference(ct, labels, scene, width, height, ShaderVariant::forScene(scene, labels != nullptr, false));
}

ReferenceImage renderReference(const Volume& ct, const LabelMap* labels, const Scene& scene, int width, int height,
                               const ShaderVariant& effects)
{
    if (ct.grid.voxelCount() == 0 || ct.values.size() != ct.grid.voxelCount())
        throw std::invalid_argument("renderReference: empty volume");
    if (labels && (!labels->grid.sameGridAs(ct.grid) || labels->segmentIndex.size() != ct.grid.voxelCount()))
        throw std::invalid_argument("renderReference: the label map is not on the CT's grid");
    if (effects.has(kSegmented) != (labels != nullptr))
        throw std::invalid_argument("renderReference: segmented effects need a label map and vice versa");
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("renderReference: empty image");
    if (scene.settings.jitter)
        throw std::invalid_argument("renderReference: jitter is not modelled; set scene.settings.jitter = false");

    const RenderSettings& rs = scene.settings;
    Frame f;
    f.effects = effects;
    f.dims = ct.grid.dims;
    // As VolumeRenderer::setData without downsampling: voxel centres at (i + 0.5) / dims.
    const glm::dmat4 textureToWorld = ct.grid.voxelToWorld * glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5)) *
                                      glm::scale(glm::dmat4(1.0), glm::dvec3(f.dims));
    const double radiusMm = halfLongestDiagonalMm(glm::dmat3(textureToWorld));
    const double aspect = static_cast<double>(width) / height;
    const glm::dmat4 textureToClip =
        scene.camera.projectionMatrix(aspect, radiusMm) * scene.camera.viewMatrix() * textureToWorld;
    f.clipToTexture = glm::inverse(textureToClip);
    f.textureToWorldDir = glm::dmat3(textureToWorld);
    f.gradientToWorld = glm::transpose(glm::inverse(f.textureToWorldDir));
    f.stepMm = referenceStepMm(ct, scene);
    f.tf = buildTfTable(scene, f.stepMm);
    f.gradientScale = rs.gradientFullScaleHuPerMm / kTfRangeHu;
    f.segmentImportance = scene.effectiveImportances();
    f.segmentImportance.resize(std::max<std::size_t>(1, scene.segments.size()), 0.0);
    f.importanceBound = importanceBound(scene, effects);
    const double lensUnit = std::min(width, height);
    f.lens = {scene.lens.centre.x * width, scene.lens.centre.y * height, scene.lens.radius * lensUnit,
              scene.lens.softWidth * lensUnit};
    f.cuts = cutFrame(scene, textureToWorld);

    const IntensityTexture intensity(ct);
    std::optional<SmoothLabels> smooth;
    if (effects.has(kSmoothBoundaries))
        smooth.emplace(*labels);
    ReferenceImage image;
    image.width = width;
    image.height = height;
    image.rgb.resize(static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.rgb[static_cast<std::size_t>(y) * width + x] =
                castRay(f, scene, intensity, labels, smooth ? &*smooth : nullptr, x, y, width, height);
    return image;
}

} // namespace ves
