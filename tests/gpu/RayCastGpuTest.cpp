// The ray caster on a small synthetic scene, against values computed independently on the CPU.
#include <cmath>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "core/io/Dataset.hpp"
#include "core/model/TransferFunction.hpp"
#include "render/ShaderProgram.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

struct Synthetic {
    Volume ct;
    LabelMap labels;
};

// A 16 x 10 x 12 box of uniform 100 HU, 2 x 3 x 1.5 mm voxels; labels: segment 1 everywhere.
Synthetic uniformBox(std::int64_t label = 1)
{
    Synthetic s;
    s.ct.grid.dims = {16, 10, 12};
    s.ct.grid.voxelToWorld = glm::dmat4(1.0);
    s.ct.grid.voxelToWorld[0][0] = 2.0;
    s.ct.grid.voxelToWorld[1][1] = 3.0;
    s.ct.grid.voxelToWorld[2][2] = 1.5;
    s.ct.grid.voxelToWorld[3] = glm::dvec4(-15, -13.5, -8.25, 1);
    s.ct.values.assign(s.ct.grid.voxelCount(), 100.0f);
    s.labels =
        makeLabelMap(s.ct.grid, ScalarType::UInt8, std::vector<std::int64_t>(s.ct.grid.voxelCount(), label), "box");
    return s;
}

// The box seen from the left, unshaded, on black: pixel colours are the composited TF colours.
Scene unshadedSideView(const Synthetic& box)
{
    static const Anatomy anatomy;
    Scene scene = Scene::forData(&box.labels, anatomy);
    scene.settings.shading = ShadingMode::None;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    scene.camera = viewCamera(box.ct.grid, StandardView::Left);
    return scene;
}

std::array<double, 3> pixel(const std::vector<std::uint8_t>& rgba, int width, int x, int y)
{
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i] / 255.0, rgba[i + 1] / 255.0, rgba[i + 2] / 255.0};
}

} // namespace

TEST(RayCast, CentralRayMatchesCpuFrontToBackComposition)
{
    context();
    const Synthetic box = uniformBox();
    Anatomy anatomy;
    Scene scene = Scene::forData(&box.labels, anatomy);
    scene.segments[1].color = {0.9f, 0.5f, 0.2f};
    scene.segments[1].opacityPerMm = 0.05;
    scene.settings.shading = ShadingMode::None;
    scene.settings.jitter = false;
    scene.settings.ertThreshold = 1.0;
    scene.settings.samplesPerVoxel = 1.0;
    scene.settings.background = {0.1f, 0.2f, 0.3f};
    scene.camera = viewCamera(box.ct.grid, StandardView::Anterior);

    VolumeRenderer renderer;
    renderer.setData(box.ct, &box.labels);
    OffscreenTarget target(64, 64);
    renderer.render(scene, target.target());
    const auto rgba = target.readPixels();

    // CPU: the anterior central ray crosses the box along y: 10 voxels x 3 mm = 30 mm. Samples at
    // (k + 0.5) * step for step = min spacing 1.5 mm, while inside: k = 0..19.
    const double stepMm = 1.5, lengthMm = 30.0;
    const double a = correctedOpacity(0.05, stepMm);
    double transmittance = 1.0;
    for (double t = 0.5 * stepMm; t < lengthMm; t += stepMm)
        transmittance *= 1.0 - a;
    const std::array<double, 3> color{0.9, 0.5, 0.2}, bg{0.1, 0.2, 0.3};
    // Pixel (32, 32) has its centre half a pixel off the axis; the ray still crosses y fully.
    const auto centrePixel = pixel(rgba, 64, 32, 32);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(centrePixel[static_cast<std::size_t>(c)],
                    color[static_cast<std::size_t>(c)] * (1.0 - transmittance) +
                        bg[static_cast<std::size_t>(c)] * transmittance,
                    2.5 / 255.0)
            << "channel " << c << " (tolerance: 8-bit output rounding plus float texture error)";
    // A corner pixel misses the box: exactly the background.
    const auto corner = pixel(rgba, 64, 0, 0);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(corner[static_cast<std::size_t>(c)], bg[static_cast<std::size_t>(c)], 0.6 / 255.0);
}

TEST(RayCast, HiddenSegmentShowsBackgroundAndOpaqueStopsAtFirstSample)
{
    context();
    const Synthetic box = uniformBox();
    Scene scene = unshadedSideView(box);
    VolumeRenderer renderer;
    renderer.setData(box.ct, &box.labels);
    OffscreenTarget target(32, 32);

    scene.segments[1].visibility = SegmentVisibility::Hidden;
    renderer.render(scene, target.target());
    auto p = pixel(target.readPixels(), 32, 16, 16);
    EXPECT_EQ(p[0] + p[1] + p[2], 0.0);

    scene.segments[1].visibility = SegmentVisibility::Visible;
    scene.segments[1].opacityPerMm = 1.0; // exact 1: fully opaque at the first sample
    scene.segments[1].color = {0.25f, 0.5f, 1.0f};
    renderer.render(scene, target.target());
    p = pixel(target.readPixels(), 32, 16, 16);
    EXPECT_NEAR(p[0], 0.25, 1.0 / 255);
    EXPECT_NEAR(p[1], 0.5, 1.0 / 255);
    EXPECT_NEAR(p[2], 1.0, 1.0 / 255);
}

TEST(RayCast, CameraInsideTheVolumeStillRenders)
{
    context();
    const Synthetic box = uniformBox();
    Anatomy anatomy;
    Scene scene = Scene::forData(&box.labels, anatomy);
    scene.settings.shading = ShadingMode::None;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    scene.segments[1].opacityPerMm = 0.05;
    scene.segments[1].color = {1.0f, 1.0f, 1.0f};
    scene.camera = viewCamera(box.ct.grid, StandardView::Anterior);
    scene.camera.distanceMm = 5.0; // inside the 30 mm deep box
    VolumeRenderer renderer;
    renderer.setData(box.ct, &box.labels);
    OffscreenTarget target(32, 32);
    renderer.render(scene, target.target());
    const auto p = pixel(target.readPixels(), 32, 16, 16);
    // The camera is 10 mm inside the front face, 20 mm from the back face; the ray starts on the
    // near plane, between 0 and 1 mm in front of the camera, so it crosses 19 to 20 mm of material.
    // Steps of 1.5 mm (the smallest spacing): both lengths round to 13 whole steps (the ray ends are
    // quantized, docs/RENDERING.md), 19.5 mm. Tolerance: 8-bit rounding and float texture error.
    const double expected = 1.0 - std::pow(1.0 - 0.05, 13 * 1.5);
    EXPECT_NEAR(p[0], expected, 2.5 / 255.0);
}

TEST(RayCast, GpuOutOfBudgetVolumesAreDownsampled)
{
    context();
    const Synthetic box = uniformBox();
    VolumeRenderer::Limits limits;
    // 16x10x12 voxels take 51968 bytes (see below); halved, 8x5x6 take 240 x 10 + one brick of
    // words, 512 x 8: 6496.
    limits.gpuBudgetBytes = 8000;
    VolumeRenderer halved;
    halved.setData(box.ct, &box.labels, limits);
    EXPECT_EQ(halved.downsampleFactor(), 2);
    // Below one brick of words nothing fits: downsampled as far as it goes, to one voxel.
    limits.gpuBudgetBytes = 1000;
    VolumeRenderer smallest;
    smallest.setData(box.ct, &box.labels, limits);
    EXPECT_EQ(smallest.downsampleFactor(), 16);
}

// The budget counts what a labelled volume takes on the GPU: the CT (2 bytes per voxel), its
// gradient (6), the label texture (2) and the smooth-boundary words (8 per voxel of the grid padded
// to whole 8^3 bricks); an unlabelled CT 8.
TEST(RayCast, TheGpuBudgetCountsTheSmoothBoundaryWords)
{
    context();
    const Synthetic box = uniformBox();
    VolumeRenderer::Limits limits;
    limits.gpuBudgetBytes = 20000; // 16x10x12 voxels: 1920 x 10 + 16x16x16 x 8 = 51968 bytes with labels, 15360 without
    VolumeRenderer labelled;
    labelled.setData(box.ct, &box.labels, limits);
    EXPECT_GE(labelled.downsampleFactor(), 2);
    VolumeRenderer unlabelled;
    unlabelled.setData(box.ct, nullptr, limits);
    EXPECT_EQ(unlabelled.downsampleFactor(), 1);
    // The padding counts: unpadded, the words would take 1920 x 8 and the box 34560 bytes.
    limits.gpuBudgetBytes = 40000;
    VolumeRenderer padded;
    padded.setData(box.ct, &box.labels, limits);
    EXPECT_EQ(padded.downsampleFactor(), 2);
}

// gpuMemory() against the sizes worked out by hand for a 16x10x12 box (1920 voxels, 2x2x2 blocks of
// 8 voxels; the smooth-boundary words padded to 2x2x2 bricks of 8^3 voxels) rendered into 32x32 pixels.
TEST(RayCast, GpuMemoryCountsEachTextureOfTheFrame)
{
    context();
    const Synthetic box = uniformBox();
    Anatomy anatomy;
    Scene scene = Scene::forData(&box.labels, anatomy);
    scene.camera = viewCamera(box.ct.grid, StandardView::Anterior);
    OffscreenTarget target(32, 32);
    VolumeRenderer renderer;
    renderer.setData(box.ct, &box.labels);
    scene.settings.smoothBoundaries = false;
    renderer.render(scene, target.target());
    VolumeRenderer::GpuMemory m = renderer.gpuMemory();
    EXPECT_EQ(m.voxels, 1920u);
    EXPECT_EQ(m.ctBytes, 2u * 1920);
    EXPECT_EQ(m.gradientBytes, 6u * 1920);
    EXPECT_EQ(m.labelBytes, 2u * 1920);
    EXPECT_EQ(m.smoothBoundaryBytes, 0u);       // built on the first smooth frame only
    EXPECT_GE(m.blockBytes, 2u * 2 * 2);        // the visibility byte per block, and importance bounds when used
    EXPECT_EQ(m.pixelBytes, 2u * 16 * 32 * 32); // entry and exit; no ID map was asked for
    EXPECT_EQ(m.tfBytes, renderer.tfTextureBytes());
    scene.settings.smoothBoundaries = true;
    renderer.render(scene, target.target());
    m = renderer.gpuMemory();
    EXPECT_EQ(m.smoothBoundaryBytes, 8u * 16 * 16 * 16);
    EXPECT_EQ(m.totalBytes(), m.ctBytes + m.gradientBytes + m.labelBytes + m.smoothBoundaryBytes + m.blockBytes +
                                  m.pixelBytes + m.tfBytes);
    VolumeRenderer unlabelled;
    unlabelled.setData(box.ct, nullptr);
    EXPECT_EQ(unlabelled.gpuMemory().labelBytes, 0u);
    EXPECT_EQ(unlabelled.gpuMemory().smoothBoundaryBytes, 0u);
}

TEST(RayCast, UnsegmentedCtUsesTheGlobalTransferFunction)
{
    context();
    Synthetic box = uniformBox();
    Anatomy anatomy;
    Scene scene = Scene::forData(nullptr, anatomy);
    scene.globalTf.color = {{-1024.0, {0.0f, 1.0f, 0.0f}}, {3071.0, {0.0f, 1.0f, 0.0f}}};
    scene.globalTf.opacity = {{-1024.0, 1.0}, {3071.0, 1.0}};
    scene.settings.shading = ShadingMode::None;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    scene.camera = viewCamera(box.ct.grid, StandardView::Superior);
    VolumeRenderer renderer;
    renderer.setData(box.ct, nullptr);
    OffscreenTarget target(32, 32);
    renderer.render(scene, target.target());
    const auto p = pixel(target.readPixels(), 32, 16, 16);
    EXPECT_NEAR(p[0], 0.0, 1.0 / 255);
    EXPECT_NEAR(p[1], 1.0, 1.0 / 255);
}

TEST(RayCast, ForeignStateWithADeletedCurrentProgramIsRestoredWithoutGlErrors)
{
    context();
    // As a host (Qt, another renderer) may leave it: its program deleted while still current.
    {
        gl::Program foreign = buildComputeProgram("tests/composition_harness.comp", {});
        glUseProgram(foreign.id());
    }
    const Synthetic box = uniformBox();
    Anatomy anatomy;
    Scene scene = Scene::forData(&box.labels, anatomy);
    scene.camera = viewCamera(box.ct.grid, StandardView::Anterior);
    VolumeRenderer renderer;
    renderer.setData(box.ct, &box.labels);
    OffscreenTarget target(16, 16);
    EXPECT_NO_THROW(renderer.render(scene, target.target()));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glUseProgram(0);
}

TEST(RayCast, AShaderCompileFailureNamesTheVariantFileAndLine)
{
    context();
    // A define that turns an identifier of the smooth-boundary code into a reserved word breaks
    // the compile at a known place: the message must say which variant, file and line.
    try {
        buildProgram("fullscreen.vert", "raycast.frag", {"SEGMENTED", "SMOOTH_BOUNDARIES", "leftOfVolume packed"});
        FAIL() << "the broken variant compiled";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("shader compile failed in lib/raymarch.glsl:"), std::string::npos) << what;
        EXPECT_NE(what.find("SMOOTH_BOUNDARIES"), std::string::npos) << what;
        EXPECT_NE(what.find("leftOfVolume packed"), std::string::npos) << what;
    }
}

// GL_OUT_OF_MEMORY from the driver itself, not injected: llvmpipe refuses textures above 2^32
// bytes without allocating them, and a 16384^2 frame needs two RGBA32F ray textures of 4 GiB.
// The error names the step; the renderer stays usable and the next frame at a sane size is right.
TEST(RayCast, OutOfGpuMemoryIsReportedAndTheNextFrameRenders)
{
    context();
    const Synthetic box = uniformBox();
    Scene scene = unshadedSideView(box);
    scene.segments[1].opacityPerMm = 1.0;
    scene.segments[1].color = {0.25f, 0.5f, 1.0f};
    VolumeRenderer renderer;
    renderer.setData(box.ct, &box.labels);
    OffscreenTarget target(32, 32);
    RenderTarget huge = target.target();
    huge.width = huge.height = 16384;
    RenderOptions noIdMap;
    noIdMap.idMap = false;
    try {
        renderer.render(scene, huge, noIdMap);
        // llvmpipe (CI) must refuse it; a GPU with more than 8 GiB free may hold it.
        if (context().rendererName().find("llvmpipe") != std::string::npos)
            FAIL() << "llvmpipe fitted a 16384^2 frame; it used to refuse textures above 4 GiB";
        GTEST_SKIP() << context().rendererName() << " holds a 16384^2 frame; GL_OUT_OF_MEMORY cannot be provoked so";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("GL_OUT_OF_MEMORY"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("entry/exit"), std::string::npos) << e.what();
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    renderer.render(scene, target.target());
    const auto p = pixel(target.readPixels(), 32, 16, 16);
    EXPECT_NEAR(p[0], 0.25, 1.0 / 255);
    EXPECT_NEAR(p[1], 0.5, 1.0 / 255);
    EXPECT_NEAR(p[2], 1.0, 1.0 / 255);
}
