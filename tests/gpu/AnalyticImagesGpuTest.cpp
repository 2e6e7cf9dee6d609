// Analytic images: a homogeneous slab and an analytic sphere, every expected pixel
// computed here from the formulas of docs/RENDERING.md (see OracleSupport.hpp). The slab's
// geometry is known exactly; the sphere's CT gradient is radial with a known magnitude.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "OracleSupport.hpp"
#include "core/raycast/ImageMetrics.hpp"
#include "core/raycast/TfTable.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

namespace {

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
    limits.gpuBudgetBytes = ct.grid.voxelCount() * 8 / 4; // a quarter of the intensities and their gradient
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
