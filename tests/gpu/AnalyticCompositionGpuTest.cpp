// Analytic composition: a stack of thin slabs that puts exactly one sample of known
// colour, opacity, intensity, gradient and importance on the central ray per slab, the expected
// pixel and ID computed here from the textbook formulas of docs/RENDERING.md (see OracleSupport.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "OracleSupport.hpp"
#include "core/raycast/TfTable.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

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
