// The TF table (core/TfTable.hpp): one row per segment for ordinary label counts, exactly the
// texels sampled from each segment's TF; compact (shared rows, colours in the segment entries) and
// wrapped into layers for many labels, with the same classification (classifySample, the twin of
// classify() in shaders/lib/raymarch.glsl) and the same empty-space skipping.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "core/raycast/Composition.hpp"
#include "core/raycast/OccupancyGrid.hpp"
#include "core/raycast/TfTable.hpp"

using namespace ves;

namespace {

constexpr double kStepMm = 0.7;

// Five segments: unlabelled tissue, a visible, a ghosted, a hidden and a selected one, two of them
// with the same opacity (so the compact table shares their row).
Scene fiveSegments()
{
    Scene scene;
    scene.segmented = true;
    scene.segments.resize(5);
    const glm::vec3 colours[] = {
        {0.93f, 0.78f, 0.67f}, {0.9f, 0.1f, 0.2f}, {0.2f, 0.7f, 0.3f}, {0.3f, 0.3f, 0.9f}, {0.6f, 0.5f, 0.1f}};
    for (std::size_t s = 0; s < 5; ++s) {
        scene.segments[s].labelValue = static_cast<std::int64_t>(s * 1000);
        scene.segments[s].color = colours[s];
        scene.segments[s].opacityPerMm = s == 2 ? 0.2 : 0.5;
    }
    scene.segments[0].visibility = SegmentVisibility::Ghosted;
    scene.segments[2].visibility = SegmentVisibility::Ghosted;
    scene.segments[3].visibility = SegmentVisibility::Hidden;
    scene.selectedSegment = 4;
    return scene;
}

// Intensities at texel centres, between them and at the ends of the domain.
std::vector<double> probeIntensities()
{
    std::vector<double> out;
    for (int i = 0; i <= 400; ++i)
        out.push_back(i / 400.0);
    return out;
}

} // namespace

TEST(TfTable, OrdinaryScenesKeepOneRowPerSegmentSampledFromItsTf)
{
    const Scene scene = fiveSegments();
    const TfTable table = buildTfTable(scene, kStepMm);
    ASSERT_EQ(table.rows, 5);
    EXPECT_EQ(table.layers, 1);
    EXPECT_EQ(table.rowsPerLayer, 5);
    ASSERT_EQ(table.texels.size(), 5u * kTfWidth * 4);
    for (std::size_t s = 0; s < 5; ++s) {
        EXPECT_EQ(table.segments[s], glm::vec4(-1.0f, 0.0f, 0.0f, static_cast<float>(s))) << s;
        const TransferFunction tf = scene.segmentTf(s);
        for (int x = 0; x < kTfWidth; ++x) {
            // The texels as they always were: colour and step-corrected opacity at the texel's HU.
            const double hu = kTfMinHu + (kTfMaxHu - kTfMinHu) * x / (kTfWidth - 1);
            const float* t = &table.texels[(s * kTfWidth + static_cast<std::size_t>(x)) * 4];
            const glm::vec3 c = tf.colorAt(hu);
            ASSERT_EQ(glm::vec4(t[0], t[1], t[2], t[3]),
                      glm::vec4(c, static_cast<float>(correctedOpacity(tf.opacityAt(hu), kStepMm))))
                << "segment " << s << " texel " << x;
        }
    }
    // An unsegmented scene: one row of the global TF.
    const TfTable global = buildTfTable(Scene{}, kStepMm);
    EXPECT_EQ(global.rows, 1);
    EXPECT_EQ(global.segments.size(), 1u);
}

TEST(TfTable, CompactTableClassifiesAsOwnRows)
{
    const Scene scene = fiveSegments();
    const TfTable own = buildTfTable(scene, kStepMm);
    const TfTable compact = buildTfTable(scene, kStepMm, 0); // compact from the first segment on
    // Context (its colour varies with HU) keeps its colour in its row; the others carry theirs in
    // their entries, and visible segment 1 and selected segment 4 (both 0.5 per mm) share a row.
    EXPECT_EQ(compact.rows, 4);
    EXPECT_EQ(compact.rowOf(1), compact.rowOf(4));
    EXPECT_EQ(compact.segments[0].r, -1.0f);
    for (std::size_t s = 1; s < 5; ++s)
        EXPECT_EQ(glm::vec3(compact.segments[s]), glm::vec3(scene.segmentTf(s).color.front().rgb)) << s;
    for (int s = -1; s <= 6; ++s) // out-of-range segments clamp to the table, as in the shader
        for (const double v : probeIntensities()) {
            const glm::dvec4 a = classifySample(own, v, s), b = classifySample(compact, v, s);
            // Opacity exactly; colour to float rounding (the own row's colour is interpolated
            // between texels that hold the colour to an ulp, the entry holds it exactly).
            ASSERT_EQ(a.a, b.a) << "segment " << s << " intensity " << v;
            ASSERT_NEAR(glm::length(glm::dvec3(a) - glm::dvec3(b)), 0.0, 1e-6) << "segment " << s;
        }
}

TEST(TfTable, RowsWrapIntoLayersWithTheSameClassification)
{
    Scene scene = fiveSegments();
    for (std::size_t s = 1; s < 5; ++s) // five distinct rows in the compact table too
        scene.segments[s].opacityPerMm = 0.1 * static_cast<double>(s);
    const TfTable oneLayer = buildTfTable(scene, kStepMm, 0);
    const TfTable layered = buildTfTable(scene, kStepMm, 0, 2);
    ASSERT_EQ(oneLayer.rows, 5);
    EXPECT_EQ(oneLayer.layers, 1);
    EXPECT_EQ(layered.layers, 3);
    EXPECT_EQ(layered.rowsPerLayer, 2);
    EXPECT_EQ(layered.texels.size(), 6u * kTfWidth * 4); // one zero row pads the last layer
    for (std::size_t s = 0; s < 5; ++s)
        for (const double v : probeIntensities())
            ASSERT_EQ(classifySample(oneLayer, v, static_cast<int>(s)), classifySample(layered, v, static_cast<int>(s)))
                << "segment " << s << " intensity " << v;
}

TEST(TfTable, SixtyFiveThousandSegmentsShareTheirRows)
{
    Scene scene;
    scene.segmented = true;
    scene.segments.resize(65536);
    for (std::size_t s = 0; s < scene.segments.size(); ++s) {
        scene.segments[s].labelValue = static_cast<std::int64_t>(s);
        scene.segments[s].color = distinctColor(s);
    }
    const auto start = std::chrono::steady_clock::now();
    const TfTable table = buildTfTable(scene, kStepMm);
    std::cout << "[tf table] 65536 segments built in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    // Context and one row for every visible segment at the default opacity: 16 bytes per segment.
    EXPECT_EQ(table.rows, 2);
    EXPECT_EQ(table.bytes(), 65536u * 16u + 2u * kTfWidth * 16u);
    for (const std::size_t s : {std::size_t(1), std::size_t(16383), std::size_t(16384), std::size_t(65535)}) {
        EXPECT_EQ(glm::vec3(table.segments[s]), scene.segments[s].color) << s;
        EXPECT_EQ(table.rowOf(s), 1u) << s;
    }
}

TEST(TfTable, EmptySpaceSkippingFollowsSharedRows)
{
    // Four blocks along x of segments 1..4 (bright), the rest unlabelled; segment 3 hidden.
    constexpr int b = OccupancyGrid::kBlockVoxels;
    const glm::ivec3 dims(4 * b, b, b);
    std::vector<std::uint16_t> intensity(static_cast<std::size_t>(4 * b * b * b), 40000), segments(intensity.size(), 0);
    for (int z = 0; z < b; ++z)
        for (int y = 0; y < b; ++y)
            for (int x = 1; x < 4 * b - 1; ++x) // the volume's faces keep unlabelled borders
                segments[x + 4 * b * (y + b * z)] = static_cast<std::uint16_t>(1 + x / b);
    OccupancyGrid grid;
    grid.build(intensity, &segments, dims);
    Scene scene = fiveSegments();
    scene.segments[0].visibility = SegmentVisibility::Hidden;
    const TfTable own = buildTfTable(scene, kStepMm), compact = buildTfTable(scene, kStepMm, 0);
    const auto visibleOwn = grid.visibleBlocks(own.texels, own.rows, kTfWidth, own.segmentRows());
    EXPECT_EQ(visibleOwn, grid.visibleBlocks(own.texels, own.rows, kTfWidth)); // identity rows
    EXPECT_EQ(visibleOwn, grid.visibleBlocks(compact.texels, compact.rows, kTfWidth, compact.segmentRows()));
    // Segment 3 (block 2) is hidden, but block 2 sees segments 2 and 4 in its borders.
    EXPECT_EQ(visibleOwn, (std::vector<std::uint8_t>{255, 255, 255, 255}));
    scene.segments[2].visibility = SegmentVisibility::Hidden;
    scene.segments[4].visibility = SegmentVisibility::Hidden;
    const TfTable fewer = buildTfTable(scene, kStepMm, 0);
    EXPECT_EQ(grid.visibleBlocks(fewer.texels, fewer.rows, kTfWidth, fewer.segmentRows()),
              (std::vector<std::uint8_t>{255, 255, 0, 0}));
    ImportanceMeasureBound measure;
    measure.segmentWeight = 1.0;
    measure.segmentImportance = {0.0, 2.0, 3.0, 4.0, 5.0};
    EXPECT_EQ(grid.importanceBounds(own.texels, own.rows, kTfWidth, measure, own.segmentRows()),
              grid.importanceBounds(compact.texels, compact.rows, kTfWidth, measure, compact.segmentRows()));
}

TEST(TfTable, SilhouetteViewFactorIsTheLargestOverEveryView)
{
    // A sweep over V.N against the factor, for the thesis's edges, a step (s2 <= s1), edges beyond 1 and a narrow ramp.
    for (const auto& [s1, s2] : std::vector<std::pair<double, double>>{
             {0.4, 3.0}, {0.0, 1.0}, {0.5, 0.5}, {0.7, 0.2}, {1.2, 2.0}, {0.2, 0.6}, {0.0, 0.0}}) {
        RenderSettings settings;
        settings.silhouetteS1 = s1;
        settings.silhouetteS2 = s2;
        double largest = 0.0;
        for (int i = -1000; i <= 1000; ++i)
            largest = std::max(largest, silhouetteness(1.0, i / 1000.0, s1, s2, 0.5));
        EXPECT_DOUBLE_EQ(silhouetteViewFactor(settings), largest) << s1 << ", " << s2;
    }
    RenderSettings thesis;
    EXPECT_NEAR(silhouetteViewFactor(thesis), 0.1352, 1e-4); // defaults s1 = 0.4, s2 = 3: t = 0.6 / 2.6, t^2 (3 - 2t)
}
