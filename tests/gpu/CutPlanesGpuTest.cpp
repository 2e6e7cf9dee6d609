// Cut planes and the crop box on the GPU (shaders/lib/raymarch.glsl: clipRay, capCut): against the
// CPU twin (core/raycast/ReferenceRenderer) for cuts of every kind, and against independent
// oracles: the cap of a cut shows the slice image (core/slice renderSlice) at that plane under the
// same window, a cut through the phantom's centre removes exactly the half facing the camera (ID
// map), and the hard cases (planes outside the volume, on a voxel face, seen edge-on).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "ReferenceCompare.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ReferenceRenderer.hpp"
#include "core/slice/SliceImage.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

// The phantom with its renderer and a base scene (unjittered, as the reference and the analytic
// checks need the sample lattice the CPU models).
struct PhantomCase {
    PhantomData data;
    Scene scene;
    std::unique_ptr<VolumeRenderer> renderer;

    explicit PhantomCase(double voxelMm) : data(generatePhantom(voxelMm))
    {
        scene = Scene::forData(&data.labels, data.anatomy);
        scene.settings.jitter = false;
        scene.camera = viewCamera(data.ct.grid, StandardView::Anterior);
        context();
        renderer = std::make_unique<VolumeRenderer>();
        renderer->setData(data.ct, &data.labels);
    }

    std::vector<std::uint8_t> render(const Scene& s, int width, int height, IdMap* idMap = nullptr)
    {
        OffscreenTarget target(width, height);
        RenderOptions options;
        options.idMap = idMap != nullptr;
        renderer->render(s, target.target(), options);
        if (idMap)
            *idMap = renderer->readIdMap();
        return target.readPixels();
    }
};

// The world ray through the centre of pixel (x, y) (row 0 at the top) of a width x height frame
// of `camera`, for a scene of radius `radiusMm` (the renderer's): from the camera's position.
struct WorldRay {
    glm::dvec3 origin, direction; // direction unit length
};

WorldRay pixelRay(const Camera& camera, double radiusMm, int width, int height, int x, int y)
{
    const glm::dmat4 clipToWorld =
        glm::inverse(camera.projectionMatrix(static_cast<double>(width) / height, radiusMm) * camera.viewMatrix());
    const glm::dvec2 ndc(2.0 * (x + 0.5) / width - 1.0, 1.0 - 2.0 * (y + 0.5) / height);
    const auto unproject = [&](double z) {
        const glm::dvec4 q = clipToWorld * glm::dvec4(ndc, z, 1.0);
        return glm::dvec3(q) / q.w;
    };
    const glm::dvec3 nearPoint = unproject(-1.0);
    return {nearPoint, glm::normalize(unproject(1.0) - nearPoint)};
}

// Where the ray meets the plane dot(normal, x) = offset (rays parallel to it: none).
std::optional<glm::dvec3> hitPlane(const WorldRay& ray, const glm::dvec3& normal, double offset)
{
    const double d = glm::dot(normal, ray.direction);
    if (std::abs(d) < 1e-12)
        return std::nullopt;
    return ray.origin + ray.direction * ((offset - glm::dot(normal, ray.origin)) / d);
}

// Renders on the GPU and with the twin; the tolerances are those of the reference image tests
// (tests/gpu/ReferenceImagesGpuTest.cpp): 8-bit rounding, float positions and fixed-point filter
// weights; a model difference (a cap missing, shaded, at another position) shifts whole regions.
void expectMatchesReference(PhantomCase& c, const Scene& scene, const std::string& name, int width, int height)
{
    const std::vector<std::uint8_t> gpu = c.render(scene, width, height);
    const ShaderVariant variant = ShaderVariant::forScene(scene, true, false);
    const ReferenceImage ref = renderReference(c.data.ct, &c.data.labels, scene, width, height, variant);
    const test::ReferenceError e = test::compareWithReference(gpu, ref);
    std::cout << "[cut reference] " << name << " (" << variant.name() << "): mean " << e.mean << "/255, p99 "
              << e.percentile << "/255, max " << e.max << "/255\n";
    EXPECT_LE(e.mean, 0.45) << name;
    EXPECT_LE(e.percentile, 2.0) << name;
    EXPECT_LE(e.max, 16.0) << name;
}

int grey(const std::vector<std::uint8_t>& rgba, int width, int x, int y, int channel = 0)
{
    return rgba[(static_cast<std::size_t>(y) * width + x) * 4 + channel];
}

bool isBackground(const std::vector<std::uint8_t>& rgba, int width, int x, int y, const glm::vec3& background)
{
    for (int c = 0; c < 3; ++c)
        if (std::abs(grey(rgba, width, x, y, c) - std::lround(background[c] * 255.0f)) > 1)
            return false;
    return true;
}

} // namespace

TEST(CutPlanes, CutsMatchTheCpuTwin)
{
    PhantomCase c(8.0);
    c.scene.camera = viewCamera(c.data.ct.grid, StandardView::Anterior);
    c.scene.camera.orbit({0, 0, 1}, 25.0);
    c.scene.camera.orbit(c.scene.camera.right(), 15.0);
    glm::dvec3 centre;
    double radius = 0.0;
    boundingSphere(c.data.ct.grid, centre, radius);

    Scene coronal = c.scene;
    coronal.cuts.planes = {CutPlane::alongWorldAxis(1, centre.y)};
    expectMatchesReference(c, coronal, "coronal-centre", 64, 64);

    Scene labels = coronal;
    labels.cuts.face = CutFace::Labels;
    expectMatchesReference(c, labels, "coronal-labels", 64, 64);

    Scene oblique = c.scene;
    oblique.cuts.planes = {
        {centre + glm::dvec3(10.0, 0.0, 20.0), glm::normalize(glm::dvec3(0.4, 1.0, 0.5)), CutSide::FacingCamera}};
    oblique.cuts.window = kBoneWindow;
    expectMatchesReference(c, oblique, "oblique-bone-window", 56, 72);

    Scene crop = c.scene;
    crop.cuts.crop = {true, centre - glm::dvec3(60.0, 40.0, 80.0), centre + glm::dvec3(50.0, 30.0, 60.0)};
    crop.cuts.planes = {CutPlane::alongWorldAxis(2, centre.z + 30.0, CutSide::Positive)};
    expectMatchesReference(c, crop, "crop-and-axial", 64, 64);

    // The lens and importance-aware composition on a cut body: inside the lens the organs behind
    // the cap show through the less important cap over context tissue.
    Scene lens = coronal;
    lens.settings.composition = CompositionMode::ImportanceAware;
    lens.settings.weights = {1.0, 0.0, 0.5, 0.0, 1.0, 0.0};
    lens.lens = {true, {0.5, 0.55}, 0.3, 0.05};
    expectMatchesReference(c, lens, "coronal-importance-lens", 64, 64);
}

// The key test: a coronal cut seen from the front shows, on its cap, the slice image at that plane
// under the same window. Oracle: core renderSlice at the cut position with labels off, an eighth
// of a voxel a pixel. For every pixel of the 3D view whose ray meets the plane over tissue (CT at
// the hit point >= kCapMinHu + 200, clear of the threshold), the hit point is mapped into the slice
// image. The cap samples the CT trilinearly at the hit point; in the plane that is bilinear within
// a voxel cell, and so is the blend of the 2 x 2 slice pixels around the hit point when they lie
// in one cell (7 in 8 intervals per axis). Tolerances, and why:
// - its grey lies within the range of the 3 x 3 slice pixels around it, widened by 2 grey levels
//   (8-bit output, 16-bit CT texture), except where the trilinear field's kink at a voxel centre
//   falls between two slice pixels: at most 0.1 % of the cap pixels (measured: up to 0.03 %);
// - on average it is within 0.6 grey levels of the bilinear blend of the 4 slice greys (measured
//   0.18 to 0.34: rounding of the greys, clamps of the window and the kinks on the phantom's noisy
//   texture), at most 2.5 % of the pixels more than 3 levels off (measured up to 1.2 %);
// - on average within 0.05 levels of the slice's own sampler at the hit point (sampleCtHu and
//   windowedGrey, which renderSlice applies per pixel; measured 0.007).
// Any error in the cap's position or formula (a half-voxel shift, shading, another window) moves
// whole regions by several levels. Checked at a plane through voxel centres, one on a voxel face,
// and under two windows.
TEST(CutPlanes, TheCapShowsTheSliceImageAtThePlane)
{
    PhantomCase c(3.0);
    const int width = 160, height = 200;
    struct Plane {
        double offsetVoxels; // from the centre slice, in voxels (0.5: on a voxel face)
        CtWindow window;
    };
    for (const Plane& plane :
         {Plane{0.0, kSoftTissueWindow}, Plane{0.5, kSoftTissueWindow}, Plane{-7.0, kBoneWindow}}) {
        const SliceGeometry centre = SliceGeometry::atCentre(c.data.ct.grid, SliceOrientation::Coronal);
        const double positionMm = centre.positionOfSliceMm(centre.sliceIndex()) + plane.offsetVoxels * centre.stepMm();
        // An eighth of a voxel a pixel, so that the 2 x 2 slice pixels around a hit point mostly lie
        // in one voxel cell, where the CT is bilinear in the plane and so is reproduced exactly.
        const SliceGeometry geometry(c.data.ct.grid, SliceOrientation::Coronal, positionMm, centre.stepMm() / 8.0);
        ASSERT_NEAR(geometry.positionMm(), positionMm, 1e-9);
        Scene scene = c.scene;
        scene.cuts.planes = {CutPlane::alongWorldAxis(1, positionMm)};
        scene.cuts.window = plane.window;
        Scene sliceScene = scene;
        SliceStyle style;
        style.window = plane.window;
        style.labels = SliceLabelMode::None;
        const SliceImage slice = renderSlice(geometry, c.data.ct, nullptr, sliceScene, style);
        const std::vector<std::uint8_t> image = c.render(scene, width, height);

        int capPixels = 0, outside = 0, farFromBlend = 0;
        double blendErrorSum = 0.0, directSum = 0.0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const WorldRay ray = pixelRay(scene.camera, c.renderer->radiusMm(), width, height, x, y);
                const std::optional<glm::dvec3> hit = hitPlane(ray, {0, 1, 0}, positionMm);
                ASSERT_TRUE(hit);
                const std::optional<double> hu = sampleCtHu(c.data.ct, *hit);
                if (!hu || *hu < kCapMinHu + 200.0)
                    continue;
                const glm::dvec2 p = geometry.worldToPixel(*hit);
                const int col = static_cast<int>(std::floor(p.x)), row = static_cast<int>(std::floor(p.y));
                if (col < 1 || row < 1 || col >= slice.width - 1 || row >= slice.height - 1)
                    continue;
                int low = 255, high = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int g = slice.rgba[(static_cast<std::size_t>(row + dy) * slice.width + col + dx) * 4];
                        low = std::min(low, g);
                        high = std::max(high, g);
                    }
                const int cap = grey(image, width, x, y);
                EXPECT_EQ(cap, grey(image, width, x, y, 1)) << "the CT cap is grey";
                EXPECT_EQ(cap, grey(image, width, x, y, 2)) << "the CT cap is grey";
                if (cap < low - 2 || cap > high + 2)
                    ++outside;
                // Bilinear between the 4 slice pixel centres around the hit point.
                const glm::dvec2 centres = p - 0.5;
                const int c0 = static_cast<int>(std::floor(centres.x)), r0 = static_cast<int>(std::floor(centres.y));
                const double fx = centres.x - c0, fy = centres.y - r0;
                const auto at = [&](int cc, int rr) {
                    return static_cast<double>(slice.rgba[(static_cast<std::size_t>(rr) * slice.width + cc) * 4]);
                };
                const double blend = (1 - fy) * ((1 - fx) * at(c0, r0) + fx * at(c0 + 1, r0)) +
                                     fy * ((1 - fx) * at(c0, r0 + 1) + fx * at(c0 + 1, r0 + 1));
                blendErrorSum += std::abs(cap - blend);
                directSum += std::abs(cap - windowedGrey(*hu, plane.window));
                farFromBlend += std::abs(cap - blend) > 3.0;
                ++capPixels;
            }
        std::cout << "[cap vs slice] coronal at " << positionMm << " mm: " << capPixels << " cap pixels, " << outside
                  << " outside the slice's 3x3 range, mean |cap - bilinear slice grey| "
                  << blendErrorSum / std::max(capPixels, 1) << ", " << farFromBlend
                  << " more than 3 levels off; mean |cap - windowedGrey(sampleCtHu(hit))| "
                  << directSum / std::max(capPixels, 1) << "\n";
        EXPECT_GT(capPixels, width * height / 4) << "the cut crosses the torso over much of the view";
        EXPECT_LE(outside, capPixels / 1000);
        EXPECT_LE(blendErrorSum / std::max(capPixels, 1), 0.6);
        EXPECT_LE(farFromBlend, capPixels / 40);
        EXPECT_LE(directSum / std::max(capPixels, 1), 0.05);
    }
}

// A coronal cut through the centre seen from the front removes exactly the front half: every
// sample the ID map records (its depth along the pixel's ray) lies behind the plane, and where the
// ray meets the plane over a labelled structure the ID map names that structure (the cap's).
TEST(CutPlanes, ACutThroughTheCentreRemovesExactlyTheFrontHalf)
{
    PhantomCase c(4.0);
    const int width = 96, height = 128;
    const SliceGeometry centre = SliceGeometry::atCentre(c.data.ct.grid, SliceOrientation::Coronal);
    const double planeMm = centre.positionMm();
    Scene scene = c.scene;
    scene.cuts.planes = {CutPlane::alongWorldAxis(1, planeMm)}; // the camera is anterior (+y): y > plane goes
    IdMap uncut, cut;
    c.render(c.scene, width, height, &uncut);
    c.render(scene, width, height, &cut);
    const glm::dmat4 textureToWorld = c.renderer->textureToWorld();
    const glm::dmat4 worldToTexture = glm::inverse(textureToWorld);
    int checked = 0, capsNamed = 0, capsLabelled = 0, frontRemoved = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            if (cut.segment[i] == 0)
                continue;
            // The sample's world point: the depth runs from the ray's entry into the volume's box.
            const WorldRay ray = pixelRay(scene.camera, c.renderer->radiusMm(), width, height, x, y);
            const glm::dvec3 o(worldToTexture * glm::dvec4(ray.origin, 1.0));
            const glm::dvec3 d(worldToTexture * glm::dvec4(ray.direction, 0.0));
            double t0 = 0.0, t1 = 1e300;
            for (int a = 0; a < 3; ++a) {
                const double ta = (0.0 - o[a]) / d[a], tb = (1.0 - o[a]) / d[a];
                t0 = std::max(t0, std::min(ta, tb));
                t1 = std::min(t1, std::max(ta, tb));
            }
            ASSERT_LE(t0, t1);
            const glm::dvec3 entry = ray.origin + ray.direction * t0;
            const glm::dvec3 sample = entry + ray.direction * static_cast<double>(cut.depthMm[i]);
            EXPECT_LE(sample.y, planeMm + 0.1) << "pixel " << x << "," << y << " shows a sample in front of the cut";
            ++checked;
            if (uncut.segment[i] != 0 && uncut.depthMm[i] + 1.0 < cut.depthMm[i])
                ++frontRemoved;
            const glm::dvec3 hit = *hitPlane(ray, {0, 1, 0}, planeMm);
            if (std::abs(sample.y - planeMm) < 0.1) {
                const std::uint16_t under = sampleSegment(c.data.labels, hit);
                if (under != 0) {
                    ++capsLabelled;
                    capsNamed += cut.segment[i] == under;
                }
            }
        }
    std::cout << "[front half] " << checked << " pixels, " << frontRemoved << " lost a front sample, " << capsNamed
              << " of " << capsLabelled << " labelled caps name the structure at the cut point\n";
    EXPECT_GT(checked, width * height / 4);
    EXPECT_GT(frontRemoved, checked / 4) << "the front half showed in many pixels before the cut";
    EXPECT_GT(capsLabelled, 100);
    // Smooth boundaries pick the structure of the largest trilinear weight, the oracle the nearest
    // voxel: they differ only on boundary voxels.
    EXPECT_GE(capsNamed, capsLabelled * 9 / 10);
}

// Planes outside the volume remove nothing (the image is the uncut one, byte for byte) or
// everything (background); a camera exactly on the plane sees the kept half unchanged and the
// other half empty, without caps (its rays never cross the plane).
TEST(CutPlanes, HardCasesOutsideTheVolumeAndEdgeOn)
{
    PhantomCase c(6.0);
    const int width = 64, height = 80;
    glm::dvec3 centre;
    double radius = 0.0;
    boundingSphere(c.data.ct.grid, centre, radius);
    const std::vector<std::uint8_t> uncut = c.render(c.scene, width, height);

    Scene beyond = c.scene; // behind the volume, removing its far side: nothing of the volume
    beyond.cuts.planes = {CutPlane::alongWorldAxis(1, centre.y - radius - 10.0, CutSide::Negative)};
    EXPECT_EQ(c.render(beyond, width, height), uncut);
    Scene before = c.scene; // between the camera and the volume, facing the camera: nothing either
    before.cuts.planes = {CutPlane::alongWorldAxis(1, centre.y + radius + 10.0)};
    EXPECT_EQ(c.render(before, width, height), uncut);
    Scene crop = c.scene; // a crop box around the whole volume
    crop.cuts.crop = {true, centre - radius - 1.0, centre + radius + 1.0};
    EXPECT_EQ(c.render(crop, width, height), uncut);

    Scene everything = c.scene; // the camera's side is the whole volume
    everything.cuts.planes = {CutPlane::alongWorldAxis(1, centre.y - radius - 10.0)};
    const std::vector<std::uint8_t> empty = c.render(everything, width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            ASSERT_TRUE(isBackground(empty, width, x, y, c.scene.settings.background)) << x << "," << y;

    // Edge-on: the axial plane through the camera (which looks along -y at the centre); the camera
    // on the plane removes the + side (superior), the upper half of the image.
    Scene edgeOn = c.scene;
    edgeOn.cuts.planes = {CutPlane::alongWorldAxis(2, c.scene.camera.positionMm().z)};
    const std::vector<std::uint8_t> half = c.render(edgeOn, width, height);
    int bodyBelow = 0;
    for (int y = 0; y < height; ++y) {
        if (std::abs(y + 0.5 - height / 2.0) < 1.5)
            continue; // the rays nearly in the plane
        for (int x = 0; x < width; ++x) {
            const std::size_t p = (static_cast<std::size_t>(y) * width + x) * 4;
            if (y < height / 2) {
                EXPECT_TRUE(isBackground(half, width, x, y, c.scene.settings.background)) << x << "," << y;
            } else {
                for (int ch = 0; ch < 4; ++ch)
                    EXPECT_EQ(half[p + ch], uncut[p + ch]) << x << "," << y;
                bodyBelow += !isBackground(uncut, width, x, y, c.scene.settings.background);
            }
        }
    }
    EXPECT_GT(bodyBelow, width * height / 8);
}
