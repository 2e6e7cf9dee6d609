// The cuts as the ray caster uses them (core/raycast/CutClipping.hpp) and the caps of the CPU twin
// (core/raycast/ReferenceRenderer): texture-space half-spaces that agree with the world ones, and
// caps against an analytic image: on a CT that is linear in x the trilinear sample at the cut
// point is exact, so every cap pixel is the window of a known HU value.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "../ViewCamera.hpp"
#include "core/raycast/CutClipping.hpp"
#include "core/raycast/ReferenceRenderer.hpp"
#include "core/raycast/TfTable.hpp"

using namespace ves;

namespace {

// 40 x 30 x 40 voxels of 2 mm centred on the origin; HU = 5 x (world mm) except air above z = 20.
Volume rampVolume()
{
    Volume ct;
    ct.grid.dims = {40, 30, 40};
    for (int a = 0; a < 3; ++a) {
        ct.grid.voxelToWorld[a][a] = 2.0;
        ct.grid.voxelToWorld[3][a] = -0.5 * (ct.grid.dims[a] - 1) * 2.0;
    }
    ct.values.resize(ct.grid.voxelCount());
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 30; ++j)
            for (int i = 0; i < 40; ++i) {
                const glm::dvec3 w = ct.grid.worldOf(glm::dvec3(i, j, k));
                ct.values[ct.index(i, j, k)] = w.z > 20.0 ? -1000.0f : static_cast<float>(5.0 * w.x);
            }
    return ct;
}

glm::dmat4 textureToWorldOf(const VolumeGrid& grid)
{
    glm::dmat4 shift(1.0), scale(1.0);
    for (int a = 0; a < 3; ++a) {
        shift[3][a] = -0.5;
        scale[a][a] = grid.dims[a];
    }
    return grid.voxelToWorld * shift * scale;
}

// Where the ray through the centre of pixel (x, y) (row 0 at the bottom, as the reference stores
// it) meets the plane y = 0.
glm::dvec3 hitCoronalPlane(const Camera& camera, double radiusMm, int size, int x, int y)
{
    const glm::dmat4 clipToWorld = glm::inverse(camera.projectionMatrix(1.0, radiusMm) * camera.viewMatrix());
    const glm::dvec2 ndc(2.0 * (x + 0.5) / size - 1.0, 2.0 * (y + 0.5) / size - 1.0);
    const auto unproject = [&](double z) {
        const glm::dvec4 q = clipToWorld * glm::dvec4(ndc, z, 1.0);
        return glm::dvec3(q) / q.w;
    };
    const glm::dvec3 a = unproject(-1.0), b = unproject(1.0);
    return a + (b - a) * (-a.y / (b.y - a.y));
}

} // namespace

TEST(CutCaps, TextureSpaceHalfSpacesAgreeWithTheWorld)
{
    Scene scene;
    scene.cuts.planes = {{{3, -4, 7}, glm::normalize(glm::dvec3(1, 2, -0.5)), CutSide::Positive}};
    scene.cuts.crop = {true, {-20, -10, -5}, {15, 12, 30}};
    // A grid with anisotropic spacing, a flipped axis and an offset.
    VolumeGrid grid;
    grid.dims = {20, 30, 12};
    grid.voxelToWorld = glm::dmat4(glm::dvec4(-0.8, 0, 0, 0), glm::dvec4(0, 1.1, 0, 0), glm::dvec4(0, 0, 2.5, 0),
                                   glm::dvec4(12, -9, -3, 1));
    const glm::dmat4 textureToWorld = textureToWorldOf(grid);
    const CutFrame frame = cutFrame(scene, textureToWorld);
    const std::vector<RemovedHalfSpace> world = removedHalfSpaces(scene.cuts, scene.camera.positionMm());
    ASSERT_EQ(frame.planes.size(), 7u);
    for (const glm::dvec3 u :
         {glm::dvec3(0.1, 0.2, 0.3), glm::dvec3(0.9, 0.5, 0.1), glm::dvec3(0.5, 0.5, 0.5), glm::dvec3(0.0, 1.0, 0.7)}) {
        const glm::dvec3 x(textureToWorld * glm::dvec4(u, 1.0));
        for (std::size_t i = 0; i < world.size(); ++i) {
            // The same signed distance up to the scale of the texture-space normal.
            const double worldSide = glm::dot(world[i].normal, x) - world[i].offsetMm;
            const double textureSide = glm::dot(glm::dvec3(frame.planes[i]), u) - frame.planes[i].w;
            EXPECT_EQ(worldSide > 0.0, textureSide > 0.0);
            EXPECT_NEAR(worldSide, textureSide, 1e-9 + 1e-9 * std::abs(worldSide));
        }
    }
    // The cap in normalized intensity: the window's ends and the threshold.
    const double range = kTfMaxHu - kTfMinHu;
    EXPECT_NEAR(frame.cap.x, (40.0 - 200.0 - kTfMinHu) / range, 1e-12);
    EXPECT_NEAR(frame.cap.y, 400.0 / range, 1e-12);
    EXPECT_NEAR(frame.cap.z, (kCapMinHu - kTfMinHu) / range, 1e-12);
    EXPECT_EQ(frame.cap.w, 0.0);
}

TEST(CutCaps, InvalidCutsAreRefusedWithTheReason)
{
    Scene scene;
    scene.cuts.crop = {true, {0, 0, 0}, {-1, 1, 1}};
    try {
        (void)cutFrame(scene, glm::dmat4(1.0));
        FAIL() << "an inverted crop box was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("inverted along x"), std::string::npos) << e.what();
    }
}

TEST(CutCaps, TheTwinsCapIsTheWindowedCtAtTheCutPoint)
{
    const Volume ct = rampVolume();
    Scene scene = Scene::forData(nullptr, Anatomy{});
    scene.settings.jitter = false;
    scene.settings.shading = ShadingMode::None;
    scene.camera = viewCamera(ct.grid, StandardView::Anterior);
    scene.cuts.planes = {CutPlane::alongWorldAxis(1, 0.0)};
    const int size = 48;
    const double radiusMm = halfLongestDiagonalMm(glm::dmat3(textureToWorldOf(ct.grid)));
    for (const CtWindow window : {kSoftTissueWindow, CtWindow{150.0, -50.0}}) {
        scene.cuts.window = window;
        const ReferenceImage image = renderReference(ct, nullptr, scene, size, size);
        int caps = 0, open = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::dvec3 hit = hitCoronalPlane(scene.camera, radiusMm, size, x, y);
                // Inside the outermost voxel centres, where trilinear filtering of the ramp is exact.
                if (std::abs(hit.x) > 38.0 || std::abs(hit.z) > 38.0)
                    continue;
                if (hit.z > 21.0) {
                    // Air over air: no cap, and nothing behind the plane either.
                    EXPECT_NEAR(image.at(x, y).r, scene.settings.background.r, 1e-6) << x << "," << y;
                    ++open;
                } else if (hit.z < 19.0) {
                    const double expected =
                        std::clamp((5.0 * hit.x - (window.levelHu - 0.5 * window.widthHu)) / window.widthHu, 0.0, 1.0);
                    for (int c = 0; c < 3; ++c)
                        EXPECT_NEAR(image.at(x, y)[c], expected, 1e-3) << x << "," << y;
                    ++caps;
                }
            }
        EXPECT_GT(caps, 400);
        EXPECT_GT(open, 100);
    }
}

TEST(CutCaps, LabelFacesShowTheVisibleStructuresColour)
{
    const Volume ct = rampVolume();
    std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 30; ++j)
            for (int i = 20; i < 40; ++i)
                raw[ct.index(i, j, k)] = 7; // x > 0
    const LabelMap labels = makeLabelMap(ct.grid, ScalarType::UInt8, raw, "half");
    Scene scene = Scene::forData(&labels, Anatomy{});
    scene.settings.jitter = false;
    scene.settings.shading = ShadingMode::None;
    scene.settings.smoothBoundaries = false;
    scene.segments[1].color = {0.2f, 0.7f, 0.4f};
    scene.camera = viewCamera(ct.grid, StandardView::Anterior);
    scene.cuts.planes = {CutPlane::alongWorldAxis(1, 0.0)};
    scene.cuts.face = CutFace::Labels;
    const int size = 48;
    const double radiusMm = halfLongestDiagonalMm(glm::dmat3(textureToWorldOf(ct.grid)));
    const auto check = [&](bool hidden) {
        const ReferenceImage image = renderReference(ct, &labels, scene, size, size);
        int coloured = 0, greyPixels = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::dvec3 hit = hitCoronalPlane(scene.camera, radiusMm, size, x, y);
                if (std::abs(hit.z) > 15.0 || std::abs(hit.x) < 3.0 || std::abs(hit.x) > 36.0)
                    continue;
                const glm::dvec3 c = image.at(x, y);
                const double greyValue = std::clamp((5.0 * hit.x + 160.0) / 400.0, 0.0, 1.0);
                if (hit.x > 0.0 && !hidden) {
                    EXPECT_NEAR(c.r, 0.2, 1e-3);
                    EXPECT_NEAR(c.g, 0.7, 1e-3);
                    EXPECT_NEAR(c.b, 0.4, 1e-3);
                    ++coloured;
                } else {
                    // Unlabelled tissue, and hidden structures, show the CT's grey.
                    EXPECT_NEAR(c.r, greyValue, 1e-3);
                    EXPECT_NEAR(c.g, greyValue, 1e-3);
                    ++greyPixels;
                }
            }
        EXPECT_GT(greyPixels, 100);
        EXPECT_TRUE(hidden || coloured > 100);
    };
    check(false);
    scene.segments[1].visibility = SegmentVisibility::Hidden;
    check(true);
}
