// Degenerate geometry and extreme settings through the whole GPU pipeline: every pixel finite and
// in range, and the GPU within tolerance of the double-precision reference.
#include <cmath>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "core/io/Dataset.hpp"
#include "core/raycast/ReferenceRenderer.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

struct Data {
    Volume ct;
    LabelMap labels;
};

// A volume of the given dims filled with `hu`, label 1 everywhere, 2 mm voxels.
Data uniform(glm::ivec3 dims, float hu)
{
    Data d;
    d.ct.grid.dims = dims;
    d.ct.grid.voxelToWorld = glm::dmat4(2.0);
    d.ct.grid.voxelToWorld[3][3] = 1.0;
    d.ct.values.assign(d.ct.grid.voxelCount(), hu);
    d.labels = makeLabelMap(d.ct.grid, ScalarType::UInt8, std::vector<std::int64_t>(d.ct.grid.voxelCount(), 1), "u");
    return d;
}

Scene sceneFor(const Data& d, StandardView view)
{
    Anatomy anatomy;
    Scene s = Scene::forData(&d.labels, anatomy);
    s.settings.jitter = false;
    s.segments[1].opacityPerMm = 0.2;
    s.segments[1].color = {0.9f, 0.6f, 0.3f};
    s.camera = viewCamera(d.ct.grid, view);
    return s;
}

// Renders on the GPU and in the reference; returns the largest channel difference in 1/255.
// `covered` receives the number of GPU pixels that differ from the background (what was drawn).
double renderAndCompare(const Data& d, const Scene& scene, int size = 24, int* covered = nullptr)
{
    VolumeRenderer renderer;
    renderer.setData(d.ct, &d.labels);
    OffscreenTarget target(size, size);
    renderer.render(scene, target.target());
    const auto gpu = target.readPixels();
    const ReferenceImage ref = renderReference(d.ct, &d.labels, scene, size, size);
    double worst = 0.0;
    if (covered) {
        *covered = 0;
        const glm::vec3 bg = scene.settings.background * 255.0f;
        for (std::size_t i = 0; i < gpu.size(); i += 4)
            *covered += std::abs(gpu[i] - bg.r) + std::abs(gpu[i + 1] - bg.g) + std::abs(gpu[i + 2] - bg.b) > 6.0f;
    }
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 3; ++c) {
                const double r = std::clamp(ref.at(x, size - 1 - y)[c], 0.0, 1.0) * 255.0;
                EXPECT_TRUE(std::isfinite(ref.at(x, size - 1 - y)[c]));
                worst = std::max(worst, std::abs(r - gpu[(static_cast<std::size_t>(y) * size + x) * 4 + c]));
            }
    return worst;
}

} // namespace

TEST(EdgeCases, SingleVoxelAndFlatVolumes)
{
    context();
    for (const glm::ivec3 dims : {glm::ivec3(1, 1, 1), glm::ivec3(1, 7, 5), glm::ivec3(6, 1, 4), glm::ivec3(9, 9, 1)})
        for (const StandardView view : {StandardView::Anterior, StandardView::Left, StandardView::Superior}) {
            const Data d = uniform(dims, 100.0f);
            int covered = 0;
            // Tolerance: 8-bit rounding plus llvmpipe's fixed-point filtering at the one-voxel edges.
            EXPECT_LE(renderAndCompare(d, sceneFor(d, view), 24, &covered), 3.0)
                << dims.x << "x" << dims.y << "x" << dims.z << " view " << toString(view);
            // Seen edge-on a flat volume may vanish; seen face-on it must be drawn.
            const bool edgeOn = (dims.y == 1 && view == StandardView::Anterior) ||
                                (dims.x == 1 && view == StandardView::Left) ||
                                (dims.z == 1 && view != StandardView::Superior);
            if (!edgeOn) {
                EXPECT_GT(covered, 0) << dims.x << "x" << dims.y << "x" << dims.z << " view " << toString(view);
            }
        }
}

TEST(EdgeCases, ConstantIntensityHasNoGradientAndStaysFinite)
{
    context();
    const Data d = uniform({10, 10, 10}, -1024.0f); // min = max, at the bottom of the TF range
    Scene s = sceneFor(d, StandardView::Anterior);
    // The default ramp makes -1024 HU transparent: background everywhere, no NaN from 0 * inf.
    s.segments[1].opacityPerMm = 1.0;
    EXPECT_LE(renderAndCompare(d, s), 1.0);
    const Data bright = uniform({10, 10, 10}, 3071.0f); // the top of the range
    for (ShadingMode mode : {ShadingMode::BlinnPhong, ShadingMode::Tone}) {
        Scene t = sceneFor(bright, StandardView::Left);
        t.settings.shading = mode;
        t.settings.composition = CompositionMode::ImportanceAware;
        t.settings.weights = {1, 1, 1, 1, 1, 1};
        EXPECT_LE(renderAndCompare(bright, t), 1.0) << toString(mode);
    }
}

TEST(EdgeCases, StepSizesFromAThousandthToTenVoxels)
{
    context();
    const Data d = uniform({8, 8, 8}, 200.0f);
    for (double samplesPerVoxel : {0.1, 0.5, 1.0, 4.0, 64.0}) {
        Scene s = sceneFor(d, StandardView::Anterior);
        s.settings.samplesPerVoxel = samplesPerVoxel;
        EXPECT_LE(renderAndCompare(d, s, 16), 1.0) << samplesPerVoxel << " samples per voxel";
    }
    // 1e-3 voxels per step (1000 samples per voxel) is beyond the settings range; the exact
    // opacity correction keeps the total opacity of the box the same as at coarse steps.
    const double coarse = 1.0 - std::pow(1.0 - correctedOpacity(0.2, 2.0), 8.0);
    const double fine = 1.0 - std::pow(1.0 - correctedOpacity(0.2, 0.002), 8000.0);
    EXPECT_NEAR(coarse, fine, 1e-9);
    // And rendered: 8000 samples per ray, each of opacity ~4.5e-4, in float, give the image of
    // the coarse steps (and of the reference) within the 8-bit rounding and float accumulation.
    Scene s = sceneFor(d, StandardView::Anterior);
    s.settings.samplesPerVoxel = 1000.0;
    int covered = 0;
    EXPECT_LE(renderAndCompare(d, s, 8, &covered), 2.0) << "1000 samples per voxel";
    EXPECT_GE(covered, 8) << "the box must be drawn at 1000 samples per voxel"; // 16 of the 64 pixels
}

TEST(EdgeCases, RaysAlongFacesEdgesAndCornersOfTheBox)
{
    context();
    const Data d = uniform({8, 8, 8}, 200.0f);
    Scene s = sceneFor(d, StandardView::Anterior);
    // Views that put the box's faces, edges and corners exactly on pixel rays.
    for (const glm::dvec3 axis : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0)})
        for (double degrees : {0.0, 45.0, 90.0}) {
            Scene t = s;
            t.camera.orbit(axis, degrees);
            int covered = 0;
            EXPECT_LE(renderAndCompare(d, t, 32, &covered), 3.0) << degrees << " degrees";
            EXPECT_GT(covered, 50) << degrees << " degrees";
        }
}

TEST(EdgeCases, LensOfRadiusZeroAndLargerThanTheView)
{
    context();
    const Data d = uniform({10, 10, 10}, 200.0f);
    Scene s = sceneFor(d, StandardView::Anterior);
    s.settings.composition = CompositionMode::ImportanceAware;
    s.settings.weights = {1, 0.5, 0.5, 0.5, 1, 1};
    s.lens.enabled = true;
    for (double radius : {0.0, 0.3, 5.0}) {
        s.lens.radius = radius;
        EXPECT_LE(renderAndCompare(d, s), 1.0) << "lens radius " << radius;
    }
}

TEST(EdgeCases, ZeroLengthRaysThroughASlabOfNoThickness)
{
    context();
    // 8 x 1 x 8 voxels, 1e-6 mm thick along y: seen from the front (along y) every ray has a length
    // of 1e-6 mm, less than one step; seen from the side the slab is edge-on, rays graze it.
    Data d = uniform({8, 1, 8}, 200.0f);
    d.ct.grid.voxelToWorld[1][1] = 1e-6;
    d.labels.grid = d.ct.grid;
    for (const StandardView view : {StandardView::Anterior, StandardView::Left, StandardView::Superior}) {
        const Scene s = sceneFor(d, view);
        int covered = 0;
        EXPECT_LE(renderAndCompare(d, s, 24, &covered), 1.0) << int(view);
        if (view == StandardView::Anterior) {
            EXPECT_EQ(covered, 0) << "a slab of no thickness absorbs nothing";
        }
    }
}
