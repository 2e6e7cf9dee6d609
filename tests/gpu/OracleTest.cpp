// Tests with an independent oracle (issue 13): every expected pixel is computed here, by explicit
// arithmetic from the formulas of docs/RENDERING.md (opacity per millimetre, front-to-back and
// importance-aware composition in their textbook form, Blinn-Phong and tone shading, the
// silhouetteness), never through the shared TF table, src/core/Composition.hpp or the CPU
// reference renderer, so an error in that shared code cannot pass here. The scenes are built so
// that the geometry is known exactly: a homogeneous slab, an analytic sphere, and a stack of thin
// slabs that puts exactly one sample of known colour, opacity and importance on a ray per slab.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "../unit/TestUtil.hpp"
#include "GpuTestSupport.hpp"
#include "core/io/Dataset.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ImageMetrics.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "core/raycast/TfTable.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

using Rgb = glm::dvec3;

// 8-bit output rounding (0.5/255) plus float arithmetic and fixed-point texture filtering.
constexpr double kPixelTolerance = 1.5 / 255.0;

// The pixel at (x, y), y counted from the bottom as in GL, of an RGBA8 image read top row first.
Rgb pixelAt(const std::vector<std::uint8_t>& rgba, int width, int height, int x, int y)
{
    const std::size_t i = (static_cast<std::size_t>(height - 1 - y) * width + x) * 4;
    return Rgb(rgba[i], rgba[i + 1], rgba[i + 2]) / 255.0;
}

void expectPixel(const Rgb& got, const Rgb& expected, double tolerance, const std::string& what)
{
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], expected[c], tolerance)
            << what << ", channel " << c << " (expected " << expected.r << " " << expected.g << " " << expected.b
            << ", got " << got.r << " " << got.g << " " << got.b << ")";
}

// HU of the centre of TF texel i (the TF domain [kTfMinHu, kTfMaxHu] spread over kTfWidth texels,
// first and last texel centres on the domain ends).
double texelHu(int i)
{
    return kTfMinHu + i * (kTfMaxHu - kTfMinHu) / (kTfWidth - 1);
}

// ---------------------------------------------------------------------------------------------
// A homogeneous slab: the whole volume, 12 x 16 x 12 voxels of 2 mm, seen from the front: the
// central ray of an odd-sized image runs along y through L = 32 mm of material.

constexpr double kSlabVoxelMm = 2.0, kSlabDepthMm = 32.0;

Volume slabVolume(float hu)
{
    Volume ct;
    ct.grid.dims = {12, 16, 12};
    ct.grid.voxelToWorld = glm::dmat4(kSlabVoxelMm);
    ct.grid.voxelToWorld[3] = glm::dvec4(-11.0, -15.0, -11.0, 1.0);
    ct.values.assign(ct.grid.voxelCount(), hu);
    return ct;
}

// Expected colour of a ray through `lengthMm` of material of opacity `opacityPerMm` per mm and
// colour `color`, in front of `background`: the ray takes its samples at (k + 1/2) steps while
// inside, so the material counts for n whole steps, n = L / step rounded to the nearest integer
// (docs/RENDERING.md, "Ray ends"); alpha = 1 - exp(-sigma n step), sigma = -ln(1 - a).
Rgb slabPixel(double opacityPerMm, double stepMm, double lengthMm, const Rgb& color, const Rgb& background,
              bool quantized = true)
{
    const double sigma = -std::log(1.0 - opacityPerMm);
    const double pathMm = quantized ? std::floor(lengthMm / stepMm + 0.5) * stepMm : lengthMm;
    const double alpha = 1.0 - std::exp(-sigma * pathMm);
    return alpha * color + (1.0 - alpha) * background;
}

Scene slabScene(const Volume& ct, const TransferFunction& tf)
{
    static const Anatomy anatomy;
    Scene scene = Scene::forData(nullptr, anatomy);
    scene.globalTf = tf;
    scene.settings.shading = ShadingMode::None;
    scene.settings.jitter = false;
    scene.settings.ertThreshold = 1.0;
    scene.settings.background = {0.1f, 0.2f, 0.3f};
    scene.camera = viewCamera(ct.grid, StandardView::Anterior);
    return scene;
}

TransferFunction constantTf(const Rgb& color, double opacityPerMm)
{
    TransferFunction tf;
    tf.color = {{kTfMinHu, glm::vec3(color)}, {kTfMaxHu, glm::vec3(color)}};
    tf.opacity = {{kTfMinHu, opacityPerMm}, {kTfMaxHu, opacityPerMm}};
    return tf;
}

Rgb renderCentre(VolumeRenderer& renderer, const Scene& scene, int size = 33)
{
    OffscreenTarget target(size, size);
    renderer.render(scene, target.target());
    return pixelAt(target.readPixels(), size, size, size / 2, size / 2);
}

} // namespace

TEST(AnalyticImages, HomogeneousSlabIsOneMinusExpOfSigmaTimesThickness)
{
    context();
    const Volume ct = slabVolume(100.0f);
    const Rgb color(0.9, 0.5, 0.2), background(0.1, 0.2, 0.3);
    VolumeRenderer renderer;
    renderer.setData(ct, nullptr);
    // Steps that divide the thickness: the pixel is the continuous Beer-Lambert value.
    for (const double opacityPerMm : {0.01, 0.05, 0.2})
        for (const double samplesPerVoxel : {1.0, 4.0}) {
            Scene scene = slabScene(ct, constantTf(color, opacityPerMm));
            scene.settings.samplesPerVoxel = samplesPerVoxel;
            const double stepMm = kSlabVoxelMm / samplesPerVoxel;
            expectPixel(renderCentre(renderer, scene), slabPixel(opacityPerMm, stepMm, kSlabDepthMm, color, background),
                        kPixelTolerance,
                        "opacity " + std::to_string(opacityPerMm) + "/mm, " + std::to_string(samplesPerVoxel) +
                            " samples per voxel");
        }
    // Blinn-Phong on a region without gradient (the whole volume is uniform): unlit, every
    // sample's colour times ambient + diffuse.
    Scene lit = slabScene(ct, constantTf(color, 0.05));
    lit.settings.shading = ShadingMode::BlinnPhong;
    const Rgb unlit = color * (lit.settings.ambient + lit.settings.diffuse);
    expectPixel(renderCentre(renderer, lit), slabPixel(0.05, kSlabVoxelMm, kSlabDepthMm, unlit, background),
                kPixelTolerance, "unlit Blinn-Phong");
}

TEST(AnalyticImages, RayEndsAreQuantizedToWholeSteps)
{
    context();
    const Volume ct = slabVolume(100.0f);
    const Rgb color(1.0, 1.0, 1.0), background(0.0, 0.0, 0.0);
    VolumeRenderer renderer;
    renderer.setData(ct, nullptr);
    Scene scene = slabScene(ct, constantTf(color, 0.05));
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    // A step of 13.33 mm through 32 mm: samples at 6.67 and 20 mm, so the slab counts as 26.67 mm.
    scene.settings.samplesPerVoxel = 0.15;
    const double stepMm = kSlabVoxelMm / 0.15;
    const Rgb got = renderCentre(renderer, scene);
    expectPixel(got, slabPixel(0.05, stepMm, kSlabDepthMm, color, background), kPixelTolerance, "2 whole steps");
    // The continuous thickness would be visibly brighter: the quantization is real, not hidden
    // in the tolerance.
    EXPECT_GT(slabPixel(0.05, stepMm, kSlabDepthMm, color, background, false).r - got.r, 10.0 / 255.0);
}

TEST(AnalyticImages, OpacityRampBetweenTfTexelsIsInterpolatedAtTheRightIntensity)
{
    // Opacity rising linearly from 0 at texel 300 to 0.04 per mm at texel 308; a CT value at
    // texel 304 has 0.02 per mm. A lookup off by half a texel reads 0.0225 or 0.0175: 10/255.
    context();
    const double hu = texelHu(304);
    const Volume ct = slabVolume(static_cast<float>(hu));
    TransferFunction tf = constantTf({1.0, 1.0, 1.0}, 0.0);
    tf.opacity = {{kTfMinHu, 0.0}, {texelHu(300), 0.0}, {texelHu(308), 0.04}, {kTfMaxHu, 0.04}};
    VolumeRenderer renderer;
    renderer.setData(ct, nullptr);
    Scene scene = slabScene(ct, tf);
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    expectPixel(renderCentre(renderer, scene), slabPixel(0.02, kSlabVoxelMm, kSlabDepthMm, Rgb(1.0), Rgb(0.0)),
                kPixelTolerance, "opacity 0.02/mm mid-ramp");
}

TEST(AnalyticImages, DownsampledUploadRendersTheSameSlab)
{
    // A volume over the GPU budget is uploaded at half resolution: the step doubles (4 mm) and the
    // exact opacity correction keeps the slab's opacity: the same pixel as at full resolution.
    context();
    const Volume ct = slabVolume(100.0f);
    const Rgb color(0.2, 0.6, 0.9), background(0.1, 0.2, 0.3);
    VolumeRenderer full, reduced;
    full.setData(ct, nullptr);
    VolumeRenderer::Limits limits;
    limits.gpuBudgetBytes = ct.grid.voxelCount() * 2 / 4; // a quarter of the 16-bit intensities
    reduced.setData(ct, nullptr, limits);
    ASSERT_EQ(reduced.downsampleFactor(), 2);
    const Scene scene = slabScene(ct, constantTf(color, 0.05));
    const Rgb expected = slabPixel(0.05, 2.0 * kSlabVoxelMm, kSlabDepthMm, color, background);
    expectPixel(renderCentre(full, scene), expected, kPixelTolerance, "full resolution");
    expectPixel(renderCentre(reduced, scene), expected, kPixelTolerance, "downsampled by 2");
    // And the whole picture: the box outline may move by the coarser grid, nothing else.
    OffscreenTarget a(48, 48), b(48, 48);
    full.render(scene, a.target());
    reduced.render(scene, b.target());
    EXPECT_GE(compareImages(a.readPixels(), b.readPixels(), 48, 48).psnrDb, 30.0);
}

namespace {

// ---------------------------------------------------------------------------------------------
// An analytic sphere: CT = 180 HU/mm * (R - distance to the centre), clamped to +-1000 HU, an
// opacity step from 0 to 1 per mm at 0 HU: the surface is the sphere of radius R and the CT
// gradient (180 HU/mm, |g| = 0.6 of the 300 HU/mm full scale) is radial.

constexpr double kSphereVoxelMm = 3.0, kSphereRadiusMm = 24.0, kSphereSlopeHuPerMm = 180.0;
constexpr int kSphereDims = 24;

Volume sphereVolume()
{
    Volume ct;
    ct.grid.dims = glm::ivec3(kSphereDims);
    ct.grid.voxelToWorld = glm::dmat4(kSphereVoxelMm);
    ct.grid.voxelToWorld[3][3] = 1.0;
    ct.values.resize(ct.grid.voxelCount());
    const glm::dvec3 centre = ct.grid.worldOf(glm::dvec3((kSphereDims - 1) / 2.0));
    for (int k = 0; k < kSphereDims; ++k)
        for (int j = 0; j < kSphereDims; ++j)
            for (int i = 0; i < kSphereDims; ++i) {
                const double d = glm::length(ct.grid.worldOf(glm::dvec3(i, j, k)) - centre);
                ct.values[ct.index(i, j, k)] =
                    static_cast<float>(std::clamp(kSphereSlopeHuPerMm * (kSphereRadiusMm - d), -1000.0, 1000.0));
            }
    return ct;
}

// GLSL's smoothstep, written out.
double smoothStep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// sil = |g|^p * smoothstep(s1, s2, 1 - |V.N|) (docs/RENDERING.md).
double silhouetteOf(double gradientMagnitude, double viewDotNormal, const RenderSettings& s)
{
    return std::pow(gradientMagnitude, s.silhouetteP) *
           smoothStep(s.silhouetteS1, s.silhouetteS2, 1.0 - std::abs(viewDotNormal));
}

// The headlit colour of a surface point of TF colour `c` with N.V = nv: Blinn-Phong (H = V for
// a headlight) or Gooch tone (docs/RENDERING.md), then silhouette darkening exp(-rho sil).
Rgb shadedColor(const Rgb& c, double nv, const RenderSettings& s, double gradientMagnitude)
{
    const double spec = nv > 0.0 ? std::pow(nv, s.shininess) : 0.0;
    Rgb out;
    if (s.shading == ShadingMode::Tone) {
        const double t = (1.0 + nv) / 2.0;
        const Rgb cool = Rgb(glm::dvec3(s.coolColor)) + s.coolFactor * c;
        const Rgb warm = Rgb(glm::dvec3(s.warmColor)) + s.warmFactor * c;
        out = s.ambient * c + s.diffuse * (t * warm + (1.0 - t) * cool) + Rgb(s.specular * spec);
    } else {
        out = c * (s.ambient + s.diffuse * nv) + Rgb(s.specular * spec);
    }
    return out * std::exp(-s.silhouetteDarkening * silhouetteOf(gradientMagnitude, nv, s));
}

} // namespace

TEST(AnalyticImages, SphereIsShadedAndOutlinedAsTheFormulasSay)
{
    context();
    const Volume ct = sphereVolume();
    const glm::dvec3 centre = ct.grid.worldOf(glm::dvec3((kSphereDims - 1) / 2.0));
    const Rgb color(0.6, 0.5, 0.4);
    TransferFunction tf = constantTf(color, 0.0);
    const int edge = static_cast<int>(std::lround((0.0 - kTfMinHu) / (kTfMaxHu - kTfMinHu) * (kTfWidth - 1)));
    tf.opacity = {{kTfMinHu, 0.0}, {texelHu(edge - 1), 0.0}, {texelHu(edge), 1.0}, {kTfMaxHu, 1.0}};
    static const Anatomy anatomy;
    Scene scene = Scene::forData(nullptr, anatomy);
    scene.globalTf = tf;
    scene.settings.jitter = false;
    scene.settings.samplesPerVoxel = 4.0;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    scene.settings.silhouetteS2 = 1.0; // a silhouette ramp that reaches the lit part of the sphere
    scene.camera = viewCamera(ct.grid, StandardView::Anterior);
    VolumeRenderer renderer;
    renderer.setData(ct, nullptr);
    const int size = 64;
    OffscreenTarget target(size, size);
    const glm::dmat4 view = scene.camera.viewMatrix();
    const glm::dmat4 projection = scene.camera.projectionMatrix(1.0, renderer.radiusMm());
    const double gradientMagnitude = kSphereSlopeHuPerMm / scene.settings.gradientFullScaleHuPerMm;

    struct Mode {
        ShadingMode shading;
        double darkening;
        const char* name;
    };
    for (const Mode mode : {Mode{ShadingMode::BlinnPhong, 0.0, "Blinn-Phong"}, Mode{ShadingMode::Tone, 0.0, "tone"},
                            Mode{ShadingMode::BlinnPhong, 1.5, "Blinn-Phong, silhouette darkening"}}) {
        scene.settings.shading = mode.shading;
        scene.settings.silhouetteDarkening = mode.darkening;
        renderer.render(scene, target.target());
        const auto rgba = target.readPixels();
        double sum = 0.0, worst = 0.0;
        int lit = 0, outlineErrors = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::dvec4 viewport(0, 0, size, size);
                const glm::dvec3 a = glm::unProject(glm::dvec3(x + 0.5, y + 0.5, 0.0), view, projection, viewport);
                const glm::dvec3 b = glm::unProject(glm::dvec3(x + 0.5, y + 0.5, 1.0), view, projection, viewport);
                const glm::dvec3 d = glm::normalize(b - a);
                const double along = glm::dot(centre - a, d);
                const double missMm = glm::length(a + along * d - centre); // closest approach
                const Rgb got = pixelAt(rgba, size, size, x, y);
                // The outline: background beyond R + 1 mm, covered inside R - 1 mm.
                if (missMm > kSphereRadiusMm + 1.0 && got != Rgb(0.0))
                    ++outlineErrors;
                if (missMm < kSphereRadiusMm - 1.0 && got.r + got.g + got.b < 0.1)
                    ++outlineErrors;
                if (missMm >= kSphereRadiusMm)
                    continue;
                const glm::dvec3 hit = a + (along - std::sqrt(kSphereRadiusMm * kSphereRadiusMm - missMm * missMm)) * d;
                const double nv = glm::dot(glm::normalize(hit - centre), -d);
                if (nv < 0.35)
                    continue; // near the outline the first sample may lie a step inside
                const Rgb expected = glm::clamp(shadedColor(color, nv, scene.settings, gradientMagnitude), 0.0, 1.0);
                for (int c = 0; c < 3; ++c) {
                    sum += std::abs(got[c] - expected[c]);
                    worst = std::max(worst, std::abs(got[c] - expected[c]));
                }
                ++lit;
            }
        // The first opaque sample lies up to one step (0.75 mm) inside the surface, which tilts
        // the normal by up to 0.03 rad: up to 5/255 where N.V = 0.35. Darkening adds the error of
        // |g| (central differences of the trilinear ramp, 1-2 %) through exp(-rho sil) on the
        // steep part of the silhouette ramp: up to 8/255.
        const double meanTolerance = (mode.darkening > 0.0 ? 2.0 : 1.5) / 255.0;
        const double maxTolerance = (mode.darkening > 0.0 ? 9.0 : 6.0) / 255.0;
        std::cout << "[analytic sphere] " << mode.name << ": mean error " << sum / (3 * lit) * 255 << "/255, max "
                  << worst * 255 << "/255 over " << lit << " pixels\n";
        EXPECT_GT(lit, 300) << mode.name;
        EXPECT_EQ(outlineErrors, 0) << mode.name;
        EXPECT_LE(sum / (3 * lit), meanTolerance) << mode.name;
        EXPECT_LE(worst, maxTolerance) << mode.name;
    }
}

namespace {

// ---------------------------------------------------------------------------------------------
// One sample per slab: 5 x 5 x 12 voxels of 2 mm; layers z = 3k, 3k + 1, 3k + 2 hold slab k's CT,
// only the middle layer carries its label (the others are label 0, hidden). Seen along z with one
// sample per voxel and no jitter, the central ray of an odd image samples every layer at its
// centre: exactly one visible sample per slab, four in all. The CT of slab k rises along x with
// its own slope and is constant along y and z, so at the middle layer the gradient is exactly
// (slope, 0, 0): perpendicular to the ray (V.N = 0) with a known magnitude.

constexpr double kStackVoxelMm = 2.0;
constexpr int kSlabs = 4, kStackSize = 33;

// What the test sets for the slab met at position i along the ray (i = 0 first).
struct StackSample {
    Rgb color;
    double opacityPerMm;
    double importance; // of its segment
    double hu;         // CT at the ray
    double slopeHuPerVoxel;
};

struct Stack {
    Volume ct;
    LabelMap labels;
    Scene scene;
    std::vector<StackSample> samples;
    std::vector<int> slabAt; // slab (and label - 1) of ray position i
};

Stack stackOf(const std::vector<StackSample>& samples)
{
    Stack s;
    s.samples = samples;
    s.ct.grid.dims = {5, 5, 3 * kSlabs};
    s.ct.grid.voxelToWorld = glm::dmat4(kStackVoxelMm);
    s.ct.grid.voxelToWorld[3][3] = 1.0;
    // Which slab does the ray meet first? The camera looks along z from the superior side.
    const Camera camera = viewCamera(s.ct.grid, StandardView::Superior);
    const glm::dvec3 eye = camera.positionMm();
    std::vector<int> order(kSlabs);
    std::iota(order.begin(), order.end(), 0);
    const auto distance = [&](int k) { return glm::length(s.ct.grid.worldOf(glm::dvec3(2, 2, 3 * k + 1)) - eye); };
    std::sort(order.begin(), order.end(), [&](int a, int b) { return distance(a) < distance(b); });
    s.slabAt = order;
    std::vector<int> positionOf(kSlabs);
    for (int i = 0; i < kSlabs; ++i)
        positionOf[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
    s.ct.values.resize(s.ct.grid.voxelCount());
    std::vector<std::int64_t> raw(s.ct.grid.voxelCount(), 0);
    for (int z = 0; z < 3 * kSlabs; ++z)
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 5; ++x) {
                const StackSample& v = samples[static_cast<std::size_t>(positionOf[static_cast<std::size_t>(z / 3)])];
                s.ct.values[s.ct.index(x, y, z)] = static_cast<float>(v.hu + v.slopeHuPerVoxel * (x - 2));
                raw[s.ct.index(x, y, z)] = z % 3 == 1 ? z / 3 + 1 : 0;
            }
    s.labels = makeLabelMap(s.ct.grid, ScalarType::UInt8, raw, "stack");
    static const Anatomy anatomy;
    s.scene = Scene::forData(&s.labels, anatomy);
    s.scene.segments[static_cast<std::size_t>(s.scene.segmentOfLabel(0))].visibility = SegmentVisibility::Hidden;
    for (int i = 0; i < kSlabs; ++i) {
        const StackSample& v = samples[static_cast<std::size_t>(i)];
        SegmentState& seg = s.scene.segments[static_cast<std::size_t>(s.scene.segmentOfLabel(order[i] + 1))];
        seg.color = glm::vec3(v.color);
        seg.opacityPerMm = v.opacityPerMm;
        seg.importance = v.importance;
    }
    RenderSettings& rs = s.scene.settings;
    rs.shading = ShadingMode::None;
    rs.smoothBoundaries = false;
    rs.jitter = false;
    rs.samplesPerVoxel = 1.0;
    rs.ertThreshold = 1.0;
    rs.background = {0.1f, 0.2f, 0.3f};
    s.scene.camera = camera;
    return s;
}

// The ordinary set: step opacities 0.3, 0.5, 0.75, 0.64 (per mm 1 - sqrt(1 - a)), importances,
// intensities and gradient magnitudes 0.1 .. 0.7 all different.
std::vector<StackSample> ordinarySamples()
{
    const auto perMm = [](double stepAlpha) { return 1.0 - std::sqrt(1.0 - stepAlpha); };
    return {{{0.9, 0.1, 0.1}, perMm(0.3), 0.2, 0.0, 60.0},
            {{0.1, 0.8, 0.2}, perMm(0.5), 2.0, 300.0, 180.0},
            {{0.2, 0.3, 0.9}, perMm(0.75), 0.5, 600.0, 300.0},
            {{0.9, 0.9, 0.2}, perMm(0.64), 3.0, 900.0, 420.0}};
}

struct Expected {
    Rgb color;
    int idPosition = -1; // ray position of the largest (1 - A) a
};

// The pixel by docs/RENDERING.md, written out in its textbook form (with the divisions and
// logarithms the shader avoids), in double; `focus` is W_focus of the pixel.
Expected expectedStackPixel(const Stack& s, double focus)
{
    const RenderSettings& rs = s.scene.settings;
    const ImportanceWeights& w = rs.weights;
    const bool importance = rs.composition == CompositionMode::ImportanceAware && w.global > 0.0;
    Rgb C(0.0);
    double A = 0.0, J = 0.0, bestContribution = 0.0;
    Expected e;
    const auto composite = [&](Rgb c, double a, double I) {
        if (!importance) {
            C += (1.0 - A) * a * c;
            A += (1.0 - A) * a;
            return;
        }
        double m = 1.0;
        if (I > J) {
            const double vis = 1.0 - std::exp(J - I);
            if (1.0 - A < vis)
                m = (1.0 - vis) / A;
        }
        const Rgb Ch = m * C + (1.0 - m * A) * a * c;
        const double Ah = m * A + (1.0 - m * A) * a;
        const double newA = A + (1.0 - A) * a;
        C = Ah > 0.0 ? newA * Ch / Ah : Rgb(0.0);
        A = newA;
        J = std::max(J, I + std::log(a + (1.0 - a) * std::exp(J - I)));
    };
    for (int i = 0; i < kSlabs; ++i) {
        const StackSample& v = s.samples[static_cast<std::size_t>(i)];
        const double a = 1.0 - std::pow(1.0 - v.opacityPerMm, kStackVoxelMm); // opacity of one 2 mm step
        const double intensity = (v.hu - kTfMinHu) / (kTfMaxHu - kTfMinHu);
        const double g = std::min(v.slopeHuPerVoxel / kStackVoxelMm / rs.gradientFullScaleHuPerMm, 1.0);
        const double sil = silhouetteOf(g, 0.0, rs); // the gradient is perpendicular to the ray
        const double measure = w.intensity * intensity + w.gradient * g + w.silhouette * sil + w.segment * v.importance;
        const Rgb c = v.color * std::exp(-rs.silhouetteDarkening * sil);
        if ((1.0 - A) * a > bestContribution) {
            bestContribution = (1.0 - A) * a;
            e.idPosition = i;
        }
        composite(c, a, w.global * focus * measure);
    }
    const Rgb background(glm::dvec3(rs.background));
    if (importance && w.background > 0.0) {
        composite(background, 1.0, w.global * focus * w.background);
        e.color = C;
    } else {
        e.color = C + (1.0 - A) * background;
    }
    return e;
}

void expectStackPixel(Stack& s, double focus, const std::string& what)
{
    VolumeRenderer renderer;
    renderer.setData(s.ct, &s.labels);
    OffscreenTarget target(kStackSize, kStackSize);
    renderer.render(s.scene, target.target(), {true});
    const int c = kStackSize / 2;
    const Expected e = expectedStackPixel(s, focus);
    expectPixel(pixelAt(target.readPixels(), kStackSize, kStackSize, c, c), e.color, kPixelTolerance, what);
    // The ID map names the sample of the largest (1 - A) a and its depth: the middle of its layer,
    // z = 3 i + 1 from the entry face, so (3 i + 1.5) voxels along the ray.
    const IdMap ids = renderer.readIdMap();
    const std::size_t centre = static_cast<std::size_t>(c) * kStackSize + c;
    ASSERT_GE(e.idPosition, 0);
    EXPECT_EQ(s.scene.segments[ids.segment[centre]].labelValue, s.slabAt[static_cast<std::size_t>(e.idPosition)] + 1)
        << what << ": ID map";
    EXPECT_NEAR(ids.depthMm[centre], (3 * e.idPosition + 1.5) * kStackVoxelMm, 1e-3) << what << ": ID depth";
}

} // namespace

TEST(AnalyticComposition, FourSamplesFrontToBackAndTheIdMap)
{
    context();
    Stack s = stackOf(ordinarySamples());
    // Contributions (1 - A) a: 0.3, 0.35, 0.26, 0.06: the second sample is the ID; a weight
    // (1 - A) + a would pick the first.
    expectStackPixel(s, 1.0, "front-to-back");
    s.scene.settings.silhouetteDarkening = 3.0;
    expectStackPixel(s, 1.0, "front-to-back, silhouette darkening");
}

TEST(AnalyticComposition, FourSamplesImportanceAwareForEveryMeasure)
{
    context();
    struct Measure {
        ImportanceWeights weights;
        const char* name;
    };
    const Measure measures[] = {
        {{1.0, 0.0, 0.0, 0.0, 1.0, 0.0}, "segment"},
        {{1.5, 2.0, 0.0, 0.0, 0.0, 0.0}, "intensity"},
        {{1.0, 0.0, 3.0, 0.0, 0.0, 0.0}, "gradient"},
        {{1.0, 0.0, 0.0, 8.0, 0.0, 0.0}, "silhouette"},
        {{1.0, 0.0, 0.0, 0.0, 1.0, 2.5}, "segment and background"},
        {{0.7, 1.0, 1.0, 2.0, 0.5, 1.0}, "all"},
    };
    for (const Measure& m : measures) {
        Stack s = stackOf(ordinarySamples());
        s.scene.settings.composition = CompositionMode::ImportanceAware;
        s.scene.settings.weights = m.weights;
        expectStackPixel(s, 1.0, m.name);
    }
}

TEST(AnalyticComposition, FourSamplesThroughTheLens)
{
    context();
    Stack s = stackOf(ordinarySamples());
    s.scene.settings.composition = CompositionMode::ImportanceAware;
    s.scene.settings.weights = {1.0, 0.0, 0.0, 0.0, 1.0, 2.5};
    s.scene.lens.enabled = true;
    s.scene.lens.radius = 0.2;    // 6.6 pixels of the 33
    s.scene.lens.softWidth = 0.2; // 6.6 pixels
    const double centrePx = kStackSize / 2 + 0.5, radiusPx = 0.2 * kStackSize, softPx = 0.2 * kStackSize;
    // The pixel at the lens centre: full focus.
    s.scene.lens.centre = {0.5, 0.5};
    expectStackPixel(s, 1.0, "lens centre");
    // Three quarters into the soft edge: W = 1 - smoothstep(0.75) = 0.15625.
    const double offsetPx = radiusPx + 0.25 * softPx;
    s.scene.lens.centre = {(centrePx + offsetPx) / kStackSize, 0.5};
    expectStackPixel(s, 1.0 - smoothStep(radiusPx - 0.5 * softPx, radiusPx + 0.5 * softPx, offsetPx), "lens edge");
    // Far outside: no focus, the plain composition.
    s.scene.lens.centre = {0.05, 0.05};
    expectStackPixel(s, 0.0, "outside the lens");
}

TEST(AnalyticComposition, ImportanceExitWaitsForASampleJustAboveTheAccumulatedImportance)
{
    // Three samples of importance 1 and step opacity 0.9 take A to 0.999 and J to 0.9994; the
    // fourth (blue) is 0.05 more important: with delta = 1 - 0.99 = 0.01 the ray must go on and
    // show it (vis = 1 - exp(-0.05): 12/255 of blue); an exit slack several times delta would stop.
    context();
    const double perMm = 1.0 - std::sqrt(1.0 - 0.9);
    Stack s = stackOf({{{0.9, 0.1, 0.1}, perMm, 1.0, 0.0, 60.0},
                       {{0.9, 0.1, 0.1}, perMm, 1.0, 0.0, 60.0},
                       {{0.9, 0.1, 0.1}, perMm, 1.0, 0.0, 60.0},
                       {{0.0, 0.0, 1.0}, perMm, 1.05, 0.0, 60.0}});
    s.scene.settings.composition = CompositionMode::ImportanceAware;
    s.scene.settings.weights = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    s.scene.settings.ertThreshold = 0.99;
    expectStackPixel(s, 1.0, "importance exit");
    EXPECT_GT(expectedStackPixel(s, 1.0).color.b, 12.0 / 255.0);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Step-size invariance: the converged image does not depend on the step, and the exact opacity
// correction keeps the total opacity at coarse steps.

std::vector<std::uint8_t> renderImage(VolumeRenderer& renderer, const Scene& scene, int width, int height)
{
    OffscreenTarget target(width, height);
    renderer.render(scene, target.target());
    return target.readPixels();
}

void expectStepInvariance(const Volume& ct, const LabelMap* labels, Scene scene, const std::string& name)
{
    VolumeRenderer renderer;
    renderer.setData(ct, labels);
    scene.settings.jitter = false;
    scene.settings.ertThreshold = 1.0;
    scene.settings.emptySpaceSkipping = false;
    const int width = 64, height = 64;
    scene.settings.samplesPerVoxel = 16.0;
    const auto at16 = renderImage(renderer, scene, width, height);
    scene.settings.samplesPerVoxel = 32.0;
    const auto at32 = renderImage(renderer, scene, width, height);
    const double psnr = compareImages(at16, at32, width, height).psnrDb;
    std::cout << "[step invariance] " << name << ": 16 against 32 samples per voxel " << psnr << " dB\n";
    EXPECT_GE(psnr, 45.0) << name;

    // Mean opacity over the body at 0.5, 1 and 2 samples per voxel: white, unshaded, on black, so
    // a pixel's value is its accumulated opacity.
    for (SegmentState& seg : scene.segments)
        seg.color = {1.0f, 1.0f, 1.0f};
    scene.globalTf.color = {{kTfMinHu, {1.0f, 1.0f, 1.0f}}, {kTfMaxHu, {1.0f, 1.0f, 1.0f}}};
    scene.settings.shading = ShadingMode::None;
    scene.settings.silhouetteDarkening = 0.0;
    scene.settings.composition = CompositionMode::FrontToBack;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    std::vector<std::vector<std::uint8_t>> images;
    for (const double spv : {0.5, 1.0, 2.0}) {
        scene.settings.samplesPerVoxel = spv;
        images.push_back(renderImage(renderer, scene, width, height));
    }
    std::vector<double> means(images.size(), 0.0);
    int body = 0;
    for (std::size_t p = 0; p < images[2].size(); p += 4) {
        if (images[2][p] < 26) // the body: at least 0.1 opacity at the finest of the three steps
            continue;
        ++body;
        for (std::size_t i = 0; i < images.size(); ++i)
            means[i] += images[i][p] / 255.0;
    }
    ASSERT_GT(body, 200) << name;
    for (std::size_t i = 0; i < images.size(); ++i)
        means[i] /= body;
    std::cout << "[step invariance] " << name << ": mean opacity over " << body << " body pixels at 0.5, 1, 2 samples "
              << "per voxel: " << means[0] << ", " << means[1] << ", " << means[2] << "\n";
    EXPECT_NEAR(means[0] / means[2], 1.0, 0.005) << name << ": 0.5 against 2 samples per voxel";
    EXPECT_NEAR(means[1] / means[2], 1.0, 0.005) << name << ": 1 against 2 samples per voxel";
}

} // namespace

TEST(StepInvariance, PhantomConvergesAndKeepsItsOpacity)
{
    context();
    PhantomData phantom = generatePhantom(2.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    scene.camera = viewCamera(phantom.ct.grid, StandardView::Anterior);
    expectStepInvariance(phantom.ct, &phantom.labels, scene, "phantom 2 mm");
}

TEST(StepInvariance, RealCtConvergesAndKeepsItsOpacity)
{
    const auto dir = ves::test::realDataDir();
    if (!std::filesystem::exists(dir / "ct.nii.gz"))
        GTEST_SKIP() << "real data not found at " << dir << " (the real data set is optional)";
    context();
    Diagnostics d;
    const Dataset data = loadDataset(ves::test::realCtSpec(), d);
    Scene scene = makeInitialScene(data);
    scene.camera = viewCamera(data.ct.grid, StandardView::Anterior);
    expectStepInvariance(data.ct, data.labels ? &*data.labels : nullptr, scene, "totalseg-abdomen");
}

TEST(EmptySpaceSkipping, ChangesNoPixelOfThePhantomAtCoarseAndJitteredSteps)
{
    // Samples after an empty block interpolate into the next one: at coarse, jittered steps the
    // first of them is often visible, so a skip that lands one step too far shows.
    context();
    PhantomData phantom = generatePhantom(4.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    VolumeRenderer renderer;
    renderer.setData(phantom.ct, &phantom.labels);
    for (const StandardView view : {StandardView::Anterior, StandardView::Left})
        for (const double spv : {0.5, 1.3}) {
            scene.camera = viewCamera(phantom.ct.grid, view);
            scene.settings.samplesPerVoxel = spv;
            scene.settings.emptySpaceSkipping = true;
            const auto skipped = renderImage(renderer, scene, 64, 64);
            ASSERT_TRUE(renderer.lastVariant().has(kEmptySpaceSkipping));
            scene.settings.emptySpaceSkipping = false;
            EXPECT_EQ(renderImage(renderer, scene, 64, 64), skipped) << spv << " samples per voxel";
        }
}
