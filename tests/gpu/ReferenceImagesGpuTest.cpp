// Image tests: the GPU ray caster (VolumeRenderer + shaders/raycast.frag) against the double
// precision CPU reference of the same model (src/core/ReferenceRenderer.hpp), per pixel, on small
// synthetic volumes (nested labelled spheres with anisotropic voxels, a thin shell, a box) and the
// phantom, for each shading mode and both composition modes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "ReferenceCompare.hpp"
#include "core/io/Dataset.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ReferenceRenderer.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

// Tolerances, in units of 1/255 over all channels of all pixels (GPU RGBA8 against the exact
// reference clamped to [0, 1]):
//  - the 8-bit output alone rounds by up to 0.5/255 (mean about 0.3/255 on these images), which
//    is all that llvmpipe shows: mean <= 0.33/255, p99 0.5/255, max 0.51/255 on every case here;
//  - the GPU computes in float (positions, the tMm < lengthMm sample count, composition) and
//    hardware filters textures with fixed-point weights (8 fractional bits on common GPUs). The
//    reference with its filter weights rounded to 1/256 gives mean <= 0.34/255, p99 <= 0.9/255,
//    but up to 11/255 on single pixels where a sample sits on a steep edge (a -1000 to 1200 HU
//    step, a label boundary, the near-zero gradient of a flat region that switches lighting).
// So a mean bound (rounding plus margin) and a 99th-percentile bound that still catch model
// differences, which shift whole regions: a ray start at 0.4 instead of 0.5 steps gives p99 3.7
// to 50/255, a half-texel offset p99 6 to 160/255, front-to-back in place of importance-aware
// composition p99 6 to 150/255. And a maximum bound above the 11/255 that fixed-point filtering
// can give a single pixel, which catches an error confined to a few pixels (an edge, a lens rim,
// a corner of the box) that mean and percentile would average away.
constexpr double kMeanTolerance = 0.45;
constexpr double kPercentile = 0.99; // the percentile test::compareWithReference reports
constexpr double kPercentileTolerance = 2.0;
constexpr double kMaxTolerance = 16.0;

// Converts the reference (bottom row first) to RGBA8 top row first, as readPixels gives.
std::vector<std::uint8_t> toRgba(const ReferenceImage& ref)
{
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(ref.width) * ref.height * 4, 255);
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x)
            for (int c = 0; c < 3; ++c)
                rgba[(static_cast<std::size_t>(ref.height - 1 - y) * ref.width + x) * 4 + c] =
                    static_cast<std::uint8_t>(std::lround(std::clamp(ref.at(x, y)[c], 0.0, 1.0) * 255.0));
    return rgba;
}

// GPU | reference | |difference| x 16, side by side, into the working directory.
void writeDiffPng(const std::string& name, const std::vector<std::uint8_t>& gpu, const ReferenceImage& ref)
{
    const int w = ref.width, h = ref.height;
    const std::vector<std::uint8_t> refRgba = toRgba(ref);
    std::vector<std::uint8_t> out(static_cast<std::size_t>(3 * w) * h * 4, 255);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 4 + c;
                const auto o = [&](int panel) { return (static_cast<std::size_t>(y) * 3 * w + panel * w + x) * 4 + c; };
                out[o(0)] = gpu[i];
                out[o(1)] = refRgba[i];
                out[o(2)] = static_cast<std::uint8_t>(std::min(255, 16 * std::abs(int(gpu[i]) - int(refRgba[i]))));
            }
    const std::filesystem::path path = std::filesystem::current_path() / ("reference-diff-" + name + ".png");
    writePng(path, 3 * w, h, out);
    std::cout << "wrote " << path << " (GPU | reference | |diff| x 16)\n";
}

// A volume with its renderer (data uploaded once) and a base scene.
struct Case {
    Volume ct;
    std::optional<LabelMap> labels;
    Scene scene;
    std::unique_ptr<VolumeRenderer> renderer;

    const LabelMap* labelMap() const { return labels ? &*labels : nullptr; }
    void upload()
    {
        context();
        renderer = std::make_unique<VolumeRenderer>();
        renderer->setData(ct, labelMap());
        ASSERT_EQ(renderer->downsampleFactor(), 1) << "the reference does not model downsampling";
    }
};

VolumeGrid centredGrid(const glm::ivec3& dims, const glm::dvec3& spacingMm)
{
    VolumeGrid grid;
    grid.dims = dims;
    for (int a = 0; a < 3; ++a) {
        grid.voxelToWorld[a][a] = spacingMm[a];
        grid.voxelToWorld[3][a] = -0.5 * (dims[a] - 1) * spacingMm[a];
    }
    return grid;
}

// Radius in mm of voxel (i, j, k) from the grid centre.
double radiusOf(const VolumeGrid& grid, int i, int j, int k)
{
    return glm::length(grid.worldOf(glm::dvec3(i, j, k)));
}

// A standard view turned by yaw (about world z) and pitch, `zoom` times closer than the view that
// fits the whole box.
Camera viewOf(const VolumeGrid& grid, StandardView view, double yawDegrees, double pitchDegrees, double zoom = 1.0)
{
    Camera camera = viewCamera(grid, view);
    camera.distanceMm /= zoom;
    camera.orbit({0, 0, 1}, yawDegrees);
    camera.orbit(camera.right(), pitchDegrees);
    return camera;
}

void prepare(Scene& scene)
{
    scene.settings.jitter = false; // the reference models the unjittered ray start only
    scene.settings.background = {0.1f, 0.15f, 0.25f};
}

// (a) Three nested spheres, labels 1..3 with different HU, 1 x 1 x 1.6 mm voxels.
Case nestedSpheres()
{
    Case c;
    c.ct.grid = centredGrid({28, 28, 18}, {1.0, 1.0, 1.6});
    c.ct.values.resize(c.ct.grid.voxelCount());
    std::vector<std::int64_t> raw(c.ct.grid.voxelCount());
    for (int k = 0; k < c.ct.grid.dims.z; ++k)
        for (int j = 0; j < c.ct.grid.dims.y; ++j)
            for (int i = 0; i < c.ct.grid.dims.x; ++i) {
                const double r = radiusOf(c.ct.grid, i, j, k);
                const std::size_t v = c.ct.index(i, j, k);
                raw[v] = r < 4.5 ? 3 : r < 8.5 ? 2 : r < 12.5 ? 1 : 0;
                c.ct.values[v] = r < 4.5 ? 1200.0f : r < 8.5 ? 300.0f : r < 12.5 ? 40.0f : -1000.0f;
            }
    c.labels = makeLabelMap(c.ct.grid, ScalarType::UInt8, raw, "spheres");
    c.scene = Scene::forData(&*c.labels, Anatomy{});
    prepare(c.scene);
    const glm::vec3 colors[] = {{0.9f, 0.65f, 0.55f}, {0.85f, 0.25f, 0.2f}, {0.95f, 0.93f, 0.8f}};
    const double opacities[] = {0.06, 0.2, 0.8}, importances[] = {0.2, 0.6, 1.0};
    for (std::size_t s = 1; s <= 3; ++s) {
        c.scene.segments[s].color = colors[s - 1];
        c.scene.segments[s].opacityPerMm = opacities[s - 1];
        c.scene.segments[s].importance = importances[s - 1];
    }
    c.scene.camera = viewOf(c.ct.grid, StandardView::Anterior, 30.0, 20.0, 1.6);
    return c;
}

// (b) A sphere shell 1.5 voxels thick, unsegmented (global TF).
Case thinShell()
{
    Case c;
    c.ct.grid = centredGrid({26, 26, 26}, {1.0, 1.0, 1.0});
    c.ct.values.resize(c.ct.grid.voxelCount());
    for (int k = 0; k < 26; ++k)
        for (int j = 0; j < 26; ++j)
            for (int i = 0; i < 26; ++i)
                c.ct.values[c.ct.index(i, j, k)] =
                    std::abs(radiusOf(c.ct.grid, i, j, k) - 9.5) <= 0.75 ? 700.0f : -1000.0f;
    c.scene = Scene::forData(nullptr, Anatomy{});
    prepare(c.scene);
    c.scene.globalTf.color = {{-1024.0, {0.9f, 0.8f, 0.6f}}, {1000.0, {1.0f, 1.0f, 1.0f}}};
    c.scene.globalTf.opacity = {{-200.0, 0.0}, {500.0, 0.5}};
    c.scene.camera = viewOf(c.ct.grid, StandardView::Left, -20.0, 35.0, 1.5);
    return c;
}

// (c) A box of 150 HU inside air, one segment.
Case box()
{
    Case c;
    c.ct.grid = centredGrid({24, 24, 24}, {1.2, 1.2, 1.2});
    c.ct.values.resize(c.ct.grid.voxelCount());
    std::vector<std::int64_t> raw(c.ct.grid.voxelCount());
    for (int k = 0; k < 24; ++k)
        for (int j = 0; j < 24; ++j)
            for (int i = 0; i < 24; ++i) {
                const bool inside = i >= 6 && i < 18 && j >= 5 && j < 19 && k >= 7 && k < 17;
                raw[c.ct.index(i, j, k)] = inside ? 5 : 0;
                c.ct.values[c.ct.index(i, j, k)] = inside ? 150.0f : -1000.0f;
            }
    c.labels = makeLabelMap(c.ct.grid, ScalarType::UInt8, raw, "box");
    c.scene = Scene::forData(&*c.labels, Anatomy{});
    prepare(c.scene);
    c.scene.segments[1].color = {0.3f, 0.6f, 0.9f};
    c.scene.segments[1].opacityPerMm = 0.15;
    c.scene.camera = viewOf(c.ct.grid, StandardView::Anterior, 35.0, 25.0, 1.2);
    return c;
}

// Renders `scene` on the GPU and with the reference, checks the errors, reports them and writes a
// diff picture on failure.
void expectMatch(Case& c, const Scene& scene, const std::string& name, int width = 48, int height = 48)
{
    ASSERT_FALSE(scene.settings.jitter);
    OffscreenTarget target(width, height);
    c.renderer->render(scene, target.target());
    const std::vector<std::uint8_t> gpu = target.readPixels();
    // The reference uses the GPU's own variant, so both compile in the same effects.
    const ShaderVariant variant = ShaderVariant::forScene(scene, c.labels.has_value(), false);
    ASSERT_EQ(c.renderer->lastVariant().flags, variant.flags);
    const ReferenceImage ref = renderReference(c.ct, c.labelMap(), scene, width, height, variant);
    const test::ReferenceError e = test::compareWithReference(gpu, ref);
    std::cout << "[reference] " << name << " (" << variant.name() << "): mean " << e.mean << "/255, p"
              << kPercentile * 100 << " " << e.percentile << "/255, max " << e.max << "/255\n";
    EXPECT_LE(e.mean, kMeanTolerance) << name;
    EXPECT_LE(e.percentile, kPercentileTolerance) << name;
    EXPECT_LE(e.max, kMaxTolerance) << name;
    // VES_REFERENCE_PNG=1 writes the pictures of passing cases too (to look at what is compared).
    const char* always = std::getenv("VES_REFERENCE_PNG");
    if (e.mean > kMeanTolerance || e.percentile > kPercentileTolerance || e.max > kMaxTolerance ||
        (always && std::string(always) == "1"))
        writeDiffPng(name, gpu, ref);
}

Scene withShading(Scene scene, ShadingMode mode)
{
    scene.settings.shading = mode;
    return scene;
}

// Smooth boundaries are the default; the voxel model stays an option and is compared too.
Scene withVoxelBoundaries(Scene scene)
{
    scene.settings.smoothBoundaries = false;
    return scene;
}

} // namespace

TEST(ReferenceImages, NestedSpheresWithLabels)
{
    Case c = nestedSpheres();
    c.upload();
    expectMatch(c, withShading(c.scene, ShadingMode::None), "spheres-none");
    expectMatch(c, withShading(c.scene, ShadingMode::BlinnPhong), "spheres-phong");
    expectMatch(c, withShading(c.scene, ShadingMode::Tone), "spheres-tone");
    // Empty-space skipping must change no pixel: the reference does not model it at all.
    Scene noSkipping = withShading(c.scene, ShadingMode::BlinnPhong);
    noSkipping.settings.emptySpaceSkipping = false;
    expectMatch(c, noSkipping, "spheres-phong-no-skipping");
    expectMatch(c, withVoxelBoundaries(withShading(c.scene, ShadingMode::BlinnPhong)), "spheres-phong-voxel");
    expectMatch(c, withVoxelBoundaries(withShading(c.scene, ShadingMode::None)), "spheres-none-voxel");

    // Importance-aware with the lens: segment and gradient measures.
    Scene importance = withShading(c.scene, ShadingMode::BlinnPhong);
    importance.settings.composition = CompositionMode::ImportanceAware;
    importance.settings.weights = {1.0, 0.0, 0.5, 0.0, 1.0, 0.0};
    importance.lens = {true, {0.55, 0.5}, 0.15, 0.05};             // its edge crosses the middle sphere
    expectMatch(c, importance, "spheres-importance-lens", 56, 40); // not square: aspect, lens units
    expectMatch(c, withVoxelBoundaries(importance), "spheres-importance-lens-voxel", 56, 40);

    // Every measure, the background sample, silhouette darkening, tone shading.
    Scene all = withShading(c.scene, ShadingMode::Tone);
    all.settings.composition = CompositionMode::ImportanceAware;
    all.settings.weights = {1.5, 0.5, 0.5, 0.5, 1.0, 0.8};
    all.settings.silhouetteDarkening = 1.0;
    all.lens = {true, {0.6, 0.4}, 0.3, 0.1};
    expectMatch(c, all, "spheres-importance-all");
}

TEST(ReferenceImages, ThinShell)
{
    Case c = thinShell();
    c.upload();
    expectMatch(c, withShading(c.scene, ShadingMode::None), "shell-none");
    expectMatch(c, withShading(c.scene, ShadingMode::BlinnPhong), "shell-phong");
    expectMatch(c, withShading(c.scene, ShadingMode::Tone), "shell-tone");

    // Intensity and silhouette measures and a more important background (which shows through the
    // shell inside the lens), two samples per voxel.
    Scene importance = withShading(c.scene, ShadingMode::BlinnPhong);
    importance.settings.composition = CompositionMode::ImportanceAware;
    importance.settings.weights = {1.0, 0.3, 0.0, 0.5, 0.0, 1.0};
    importance.settings.samplesPerVoxel = 2.0;
    importance.lens = {true, {0.5, 0.45}, 0.25, 0.04};
    expectMatch(c, importance, "shell-importance-lens", 40, 56);
}

TEST(ReferenceImages, Box)
{
    Case c = box();
    c.upload();
    expectMatch(c, withShading(c.scene, ShadingMode::None), "box-none");
    expectMatch(c, withShading(c.scene, ShadingMode::BlinnPhong), "box-phong");
    expectMatch(c, withShading(c.scene, ShadingMode::Tone), "box-tone");
    expectMatch(c, withVoxelBoundaries(withShading(c.scene, ShadingMode::BlinnPhong)), "box-phong-voxel");
    // Closer: most samples of the smooth boundary take the one-fetch interior path, the rest the
    // 8 corners and the 24 extra fetches of the normal; the reference takes neither shortcut.
    Scene close = withShading(c.scene, ShadingMode::Tone);
    close.camera.distanceMm *= 0.6;
    expectMatch(c, close, "box-tone-close", 64, 64);

    // Camera inside the volume: rays start on the near plane.
    Scene inside = withShading(c.scene, ShadingMode::BlinnPhong);
    inside.camera.distanceMm = 4.0;
    expectMatch(c, inside, "box-inside");
}

TEST(ReferenceImages, Phantom8mm)
{
    PhantomData phantom = generatePhantom(8.0);
    Case c;
    c.ct = std::move(phantom.ct);
    c.labels = std::move(phantom.labels);
    c.scene = Scene::forData(&*c.labels, phantom.anatomy);
    prepare(c.scene);
    c.scene.settings.shading = ShadingMode::BlinnPhong;
    c.scene.camera = viewOf(c.ct.grid, StandardView::Anterior, 20.0, 10.0);
    c.upload();
    expectMatch(c, c.scene, "phantom-phong", 64, 64);
    expectMatch(c, withVoxelBoundaries(c.scene), "phantom-phong-voxel", 64, 64);
    Scene importance = c.scene;
    importance.settings.composition = CompositionMode::ImportanceAware;
    importance.settings.weights = {1.0, 0.0, 0.5, 0.0, 1.0, 0.0};
    importance.lens = {true, {0.5, 0.6}, 0.3, 0.05};
    expectMatch(c, importance, "phantom-importance-lens", 64, 64);
}

namespace {

// The settings that make ShaderVariant::forScene pick `v` (its ID-map flag aside).
Scene sceneForVariant(Scene scene, const ShaderVariant& v)
{
    RenderSettings& s = scene.settings;
    s.shading = v.has(kShadingBlinnPhong) ? ShadingMode::BlinnPhong
                : v.has(kShadingTone)     ? ShadingMode::Tone
                                          : ShadingMode::None;
    s.emptySpaceSkipping = v.has(kEmptySpaceSkipping);
    s.smoothBoundaries = v.has(kSmoothBoundaries);
    s.silhouetteDarkening = v.has(kSilhouetteDarkening) ? 1.5 : 0.0;
    s.composition = v.has(kImportance) ? CompositionMode::ImportanceAware : CompositionMode::FrontToBack;
    const auto weight = [&v](VariantFlag f, double w) { return v.has(f) ? w : 0.0; };
    s.weights = {1.0,
                 weight(kMeasureIntensity, 0.8),
                 weight(kMeasureGradient, 0.5),
                 weight(kMeasureSilhouette, 0.7),
                 weight(kMeasureSegment, 1.0),
                 weight(kMeasureBackground, 0.3)};
    scene.lens = {v.has(kLens), {0.45, 0.55}, 0.3, 0.05};
    return scene;
}

} // namespace

// Beyond compiling every variant (Variants.EveryValidVariantCompilesAndRenders), an even sample of
// them renders like the reference: each effect's code is seen in pixels in combination with others.
TEST(ReferenceImages, AnEvenSampleOfAllValidVariantsMatches)
{
    Case segmented = nestedSpheres(), plain = thinShell();
    segmented.upload();
    plain.upload();
    std::vector<ShaderVariant> variants;
    for (const ShaderVariant& v : allValidVariants())
        if (!v.has(kIdOutput)) // the reference renders colour only
            variants.push_back(v);
    ASSERT_GT(variants.size(), 50u);
    // 24 variants spread by a prime step (an even stride would follow the bit pattern and, e.g.,
    // never sample a shading mode), and every effect among them.
    std::uint32_t seen = 0;
    int rendered = 0;
    for (std::size_t k = 0; k < 24; ++k) {
        const std::size_t i = (k * 7919 + 11) % variants.size();
        const ShaderVariant& v = variants[i];
        seen |= v.flags;
        Case& c = v.has(kSegmented) ? segmented : plain;
        const Scene scene = sceneForVariant(c.scene, v);
        ASSERT_EQ(ShaderVariant::forScene(scene, v.has(kSegmented), false).flags, v.flags) << v.name();
        expectMatch(c, scene, "variant-" + std::to_string(i), 32, 32);
        ++rendered;
    }
    EXPECT_EQ(rendered, 24);
    for (std::uint32_t bit = 0; bit < kVariantFlagCount; ++bit) {
        if ((1u << bit) != kIdOutput) {
            EXPECT_TRUE(seen & (1u << bit)) << "no sampled variant has " << ShaderVariant{1u << bit}.name();
        }
    }
}
