// Every label count the loader accepts (up to 65535 distinct non-zero values)
// renders, on the GPU as in the CPU reference, with TF memory proportional to the labels present.
// Before, 16384 or more segments asked for a TF texture of one 1024-texel RGBA32F row per segment
// (GL_INVALID_VALUE beyond GL_MAX_TEXTURE_SIZE rows, 1 GiB for 65535 labels).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "ReferenceCompare.hpp"
#include "core/io/Dataset.hpp"
#include "core/raycast/ReferenceRenderer.hpp"
#include "core/raycast/TfTable.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/EglContext.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

struct Data {
    Volume ct;
    LabelMap labels;
};

VolumeGrid gridOf(const glm::ivec3& dims, double spacingMm)
{
    VolumeGrid grid;
    grid.dims = dims;
    for (int a = 0; a < 3; ++a) {
        grid.voxelToWorld[a][a] = spacingMm;
        grid.voxelToWorld[3][a] = -0.5 * (dims[a] - 1) * spacingMm;
    }
    return grid;
}

// The label values the issue names: both sides of 16384 (the llvmpipe texture size) and the
// largest value a 16-bit map holds.
constexpr std::int64_t kNamedValues[] = {1, 16383, 16384, 40000, 65535};

// 40 x 48 x 24 voxels of soft tissue: five 8 x 8 x 8 boxes side by side carrying the named values
// (box n at x 8n..8n+7, y 4..11, z 8..15) and, anterior to them (y >= 20), `filler` further distinct
// labels, one per voxel, from values that skip the named ones.
Data namedBoxesAndFiller(int filler)
{
    Data d;
    d.ct.grid = gridOf({40, 48, 24}, 1.0);
    d.ct.values.assign(d.ct.grid.voxelCount(), 60.0f);
    std::vector<std::int64_t> raw(d.ct.grid.voxelCount(), 0);
    std::int64_t next = 2;
    int placed = 0;
    for (int k = 0; k < 24; ++k)
        for (int j = 0; j < 48; ++j)
            for (int i = 0; i < 40; ++i) {
                const std::size_t v = d.ct.index(i, j, k);
                if (j >= 4 && j < 12 && k >= 8 && k < 16) {
                    raw[v] = kNamedValues[i / 8];
                } else if (j >= 20 && placed < filler) {
                    while (std::find(std::begin(kNamedValues), std::end(kNamedValues), next) != std::end(kNamedValues))
                        ++next;
                    raw[v] = next++;
                    ++placed;
                }
            }
    d.labels = makeLabelMap(d.ct.grid, ScalarType::UInt16, raw, "many labels");
    return d;
}

// `count` distinct labels 1..count, one per voxel (x fastest), on the smallest box of 64 x 32 x k
// voxels that holds them; the rest is background. Soft tissue everywhere.
Data oneLabelPerVoxel(int count)
{
    Data d;
    const int slices = (count + 64 * 32 - 1) / (64 * 32) + 1;
    d.ct.grid = gridOf({64, 32, slices}, 1.0);
    d.ct.values.assign(d.ct.grid.voxelCount(), 60.0f);
    std::vector<std::int64_t> raw(d.ct.grid.voxelCount(), 0);
    for (int v = 0; v < count; ++v)
        raw[static_cast<std::size_t>(v)] = v + 1;
    d.labels = makeLabelMap(d.ct.grid, ScalarType::UInt16, raw, "one label per voxel");
    return d;
}

Scene sceneOf(const Data& d)
{
    Scene s = Scene::forData(&d.labels, Anatomy{});
    s.settings.jitter = false;
    s.settings.background = {0.1f, 0.15f, 0.25f};
    s.camera = viewCamera(d.ct.grid, StandardView::Anterior);
    return s;
}

// GPU frame against the CPU reference of the same variant, ReferenceImagesGpuTest.cpp's tolerances
// unless `meanTolerance` says otherwise.
void expectMatchesReference(VolumeRenderer& renderer, const Data& d, const Scene& scene, const char* name,
                            int size = 48, double meanTolerance = 0.45)
{
    OffscreenTarget target(size, size);
    renderer.render(scene, target.target());
    const ShaderVariant variant = ShaderVariant::forScene(scene, true, false);
    const test::ReferenceError e =
        test::compareWithReference(target.readPixels(), renderReference(d.ct, &d.labels, scene, size, size, variant));
    std::cout << "[many labels] " << name << " (" << variant.name() << "): mean " << e.mean << "/255, p99 "
              << e.percentile << "/255\n";
    EXPECT_LE(e.mean, meanTolerance) << name;
    EXPECT_LE(e.percentile, 2.0) << name;
}

} // namespace

// The named values, each as a box of its own colour, next to 20000 further labels: every box shows
// in its colour alone (the others hidden), the whole scene matches the reference, and the TF table
// grows with the labels present, not with the largest value.
TEST(ManyLabels, NamedValuesAmongTwentyThousandLabelsShowTheirColours)
{
    context();
    const Data d = namedBoxesAndFiller(20000);
    ASSERT_EQ(d.labels.segmentCount(), 20000u + 5u + 1u);
    Scene scene = sceneOf(d);
    scene.settings.shading = ShadingMode::None;
    const glm::vec3 colours[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}};
    for (int n = 0; n < 5; ++n) {
        const int s = d.labels.segmentOfValue(kNamedValues[n]);
        ASSERT_GT(s, 0);
        scene.segments[static_cast<std::size_t>(s)].color = colours[n];
        scene.segments[static_cast<std::size_t>(s)].opacityPerMm = 1.0;
    }
    VolumeRenderer renderer;
    renderer.setData(d.ct, &d.labels);
    for (const bool smooth : {true, false}) {
        scene.settings.smoothBoundaries = smooth;
        expectMatchesReference(renderer, d, scene, smooth ? "named values + 20000, smooth" : "named values + 20000");
    }
    // Rows: context, the default segment TF and the opaque one of the named boxes.
    EXPECT_EQ(renderer.tfTable().rows, 3);
    EXPECT_EQ(renderer.tfTextureBytes(), d.labels.segmentCount() * 16u + 3u * kTfWidth * 16u);
    scene.settings.smoothBoundaries = true;
    for (int n = 0; n < 5; ++n) {
        Scene alone = scene;
        const int shown = d.labels.segmentOfValue(kNamedValues[n]);
        for (std::size_t s = 0; s < alone.segments.size(); ++s)
            if (static_cast<int>(s) != shown)
                alone.segments[s].visibility = SegmentVisibility::Hidden;
        OffscreenTarget target(48, 48);
        renderer.render(alone, target.target());
        const std::vector<std::uint8_t> rgba = target.readPixels();
        int inColour = 0;
        for (std::size_t i = 0; i < rgba.size(); i += 4) {
            const glm::vec3 pixel(rgba[i] / 255.0f, rgba[i + 1] / 255.0f, rgba[i + 2] / 255.0f);
            inColour += glm::length(pixel - colours[n]) < 0.02f;
        }
        // An 8 mm box in a 48 px view of the volume (about 0.75 px per mm): some 30 px in pure colour.
        EXPECT_GE(inColour, 12) << "label value " << kNamedValues[n];
    }
}

// `count` distinct labels seen face on from the front: the voxels of a 32 x 4 x 16 box take
// 1 + (x + 32 z) mod count, the same along y (the view's direction). Soft tissue everywhere.
Data columnsOfLabels(int count)
{
    Data d;
    d.ct.grid = gridOf({32, 4, 16}, 1.0);
    d.ct.values.assign(d.ct.grid.voxelCount(), 60.0f);
    std::vector<std::int64_t> raw(d.ct.grid.voxelCount(), 0);
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 32; ++i)
                raw[d.ct.index(i, j, k)] = 1 + (i + 32 * k) % count;
    d.labels = makeLabelMap(d.ct.grid, ScalarType::UInt16, raw, "columns of labels");
    return d;
}

// The compact smooth-boundary words hold dense labels up to 511 in 9 bits: 511 labels take them,
// 512 the wide words, and one renderer switching between the two maps builds a program for each
// (the wide words are a define); every frame matches the reference, whose labels above 255 would
// show another label's colour if the shader read fewer bits.
TEST(ManyLabels, UpTo511LabelsTakeTheCompactWordsAndMoreTheWide)
{
    context();
    const Data compact = columnsOfLabels(511), wide = columnsOfLabels(512);
    ASSERT_EQ(compact.labels.segmentCount(), 512u);
    ASSERT_EQ(wide.labels.segmentCount(), 513u);
    VolumeRenderer renderer;
    for (const Data* d : {&compact, &wide, &compact}) {
        Scene scene = sceneOf(*d);
        scene.settings.smoothBoundaries = true;
        renderer.setData(d->ct, &d->labels);
        expectMatchesReference(renderer, *d, scene,
                               d == &wide ? "512 labels, wide words" : "511 labels, compact words");
        EXPECT_EQ(renderer.smoothWords(), d == &wide ? SmoothWordFormat::Wide : SmoothWordFormat::Compact);
        EXPECT_TRUE(renderer.lastVariant().has(kSmoothBoundaries));
    }
}

// 65535 distinct labels (the most a map may hold) with their default distinct colours, one per
// voxel, against the reference. Times the first frame (upload and TFs included) for the record.
TEST(ManyLabels, SixtyFiveThousandFiveHundredThirtyFiveLabelsRender)
{
    context();
    const Data d = oneLabelPerVoxel(65535);
    ASSERT_EQ(d.labels.segmentCount(), 65536u);
    Scene scene = sceneOf(d);
    const auto start = std::chrono::steady_clock::now();
    VolumeRenderer renderer;
    renderer.setData(d.ct, &d.labels);
    OffscreenTarget target(48, 48);
    renderer.render(scene, target.target());
    (void)target.readPixels();
    std::cout << "[many labels] 65535 labels on 64x32x33: setData + first 48x48 frame "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    expectMatchesReference(renderer, d, scene, "65535 labels");
    // Memory proportional to the labels present: one 16-byte entry per segment and a row per
    // distinct opacity curve (context and the default segment TF), not a 16 KiB row per segment.
    const TfTable& table = renderer.tfTable();
    EXPECT_EQ(table.segments.size(), 65536u);
    EXPECT_EQ(table.rows, 2);
    EXPECT_EQ(renderer.tfTextureBytes(), 65536u * 16u + 2u * kTfWidth * 16u);
    // Importance-aware composition reads a per-segment importance (beyond 1D texture sizes too),
    // and its block bounds follow the segments' rows.
    scene.settings.composition = CompositionMode::ImportanceAware;
    scene.segments[40000].importance = 20.0;
    // One label per voxel makes every sample a junction of 8 labels, where the membership gradient
    // sums corner differences of both signs that nearly cancel: float rounding turns the normals of
    // a few more samples than on real boundaries, and importance-aware composition weighs them.
    // The p99 bound stays; the mean may be 0.6/255 (0.47 measured).
    expectMatchesReference(renderer, d, scene, "65535 labels, importance-aware", 48, 0.6);
}

// More distinct rows than one layer holds (kTfMaxRowsPerLayer): 3000 labels of 3000 opacities.
// The rows wrap into two layers of the array texture, and the GPU and the reference agree on them.
TEST(ManyLabels, DistinctOpacitiesWrapIntoLayers)
{
    context();
    const Data d = namedBoxesAndFiller(3000);
    Scene scene = sceneOf(d);
    for (std::size_t s = 1; s < scene.segments.size(); ++s)
        scene.segments[s].opacityPerMm =
            0.02 + 0.3 * static_cast<double>(s) / static_cast<double>(scene.segments.size());
    VolumeRenderer renderer;
    renderer.setData(d.ct, &d.labels);
    expectMatchesReference(renderer, d, scene, "3000 opacities");
    const TfTable& table = renderer.tfTable();
    ASSERT_GT(table.rows, kTfMaxRowsPerLayer);
    EXPECT_EQ(table.layers, 2);
    EXPECT_EQ(renderer.tfTextureBytes(),
              table.segments.size() * 16u +
                  static_cast<std::size_t>(table.layers * table.rowsPerLayer) * kTfWidth * 16u);
    // Rows per layer are balanced: the padding is less than one row per layer.
    EXPECT_LT(table.layers * table.rowsPerLayer - table.rows, table.layers);
}
