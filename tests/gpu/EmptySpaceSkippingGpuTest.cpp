// Empty-space skipping changes no pixel: on the nested boxes (also with importance-aware
// composition and a hidden outer segment, whose blocks are then skipped) and on the phantom at
// coarse and jittered steps.
#include <vector>

#include <gtest/gtest.h>

#include "../unit/raycast/NestedBoxes.hpp"
#include "GpuTestSupport.hpp"
#include "OracleSupport.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using namespace ves::test;

TEST(EmptySpaceSkipping, ChangesNoPixelAndSkipsHiddenSegments)
{
    context();
    Nested n = nestedBoxes();
    n.scene.settings.jitter = false;
    VolumeRenderer renderer;
    renderer.setData(n.ct, &n.labels);
    OffscreenTarget target(48, 48);
    const auto renderBoth = [&](const char* what) {
        n.scene.settings.emptySpaceSkipping = true;
        renderer.render(n.scene, target.target(), {true});
        EXPECT_TRUE(renderer.lastVariant().has(kEmptySpaceSkipping));
        const auto skipped = target.readPixels();
        const IdMap skippedIds = renderer.readIdMap();
        n.scene.settings.emptySpaceSkipping = false;
        renderer.render(n.scene, target.target(), {true});
        EXPECT_EQ(target.readPixels(), skipped) << what;
        EXPECT_EQ(renderer.readIdMap().segment, skippedIds.segment) << what;
    };
    renderBoth("all visible");
    n.scene.settings.composition = CompositionMode::ImportanceAware;
    n.scene.settings.weights = {1, 0.3, 0.3, 0.3, 1, 0.2};
    renderBoth("importance-aware");
    n.scene.segments[static_cast<std::size_t>(n.scene.segmentOfLabel(3))].visibility = SegmentVisibility::Hidden;
    n.scene.camera = standardViewCamera(StandardView::Left, n.scene.camera.targetMm, 30.0);
    renderBoth("outer hidden, side view");
    EXPECT_GT(renderer.emptyBlockFraction(), 0.5); // only the core's blocks remain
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

TEST(EmptySpaceSkipping, LeapsOverWideEmptySpaceWithoutMissingSmallStructures)
{
    // Small blobs scattered through a mostly empty volume of odd size and anisotropic voxels: rays leap over many
    // empty blocks at once (the reach grows to several blocks), so a leap that goes a block too far, or a cube of
    // blocks counted wrongly, skips a blob's first samples or the whole blob, and the image differs.
    context();
    Volume ct;
    ct.grid.dims = {71, 58, 65};
    ct.grid.voxelToWorld = glm::dmat4(glm::dvec4(0.9, 0, 0, 0), glm::dvec4(0, 1.3, 0, 0), glm::dvec4(0, 0, 0.7, 0),
                                      glm::dvec4(-30, -35, -20, 1));
    ct.values.assign(ct.grid.voxelCount(), -1000.0f);
    std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
    std::uint32_t seed = 4242;
    const auto next = [&seed](int n) { return static_cast<int>(((seed = seed * 1664525u + 1013904223u) >> 8) % n); };
    for (int blob = 1; blob <= 30; ++blob) {
        const glm::ivec3 size(2 + next(2), 2 + next(2), 2 + next(2));
        const glm::ivec3 at(next(ct.grid.dims.x - size.x), next(ct.grid.dims.y - size.y),
                            next(ct.grid.dims.z - size.z));
        for (int k = at.z; k < at.z + size.z; ++k)
            for (int j = at.y; j < at.y + size.y; ++j)
                for (int i = at.x; i < at.x + size.x; ++i) {
                    raw[ct.index(i, j, k)] = blob;
                    ct.values[ct.index(i, j, k)] = 200.0f + 10.0f * blob;
                }
    }
    const LabelMap labels = makeLabelMap(ct.grid, ScalarType::UInt8, raw, "blobs");
    Scene scene = Scene::forData(&labels, Anatomy{});
    scene.segments[0].visibility = SegmentVisibility::Hidden;
    VolumeRenderer renderer;
    renderer.setData(ct, &labels);
    int views = 0;
    for (const StandardView view : {StandardView::Anterior, StandardView::Left, StandardView::Superior})
        for (const double degrees : {0.0, 23.0, 61.0}) {
            scene.camera = viewCamera(ct.grid, view);
            scene.camera.orbit(glm::normalize(glm::dvec3(1.0, 2.0, 3.0)), degrees);
            for (const double spv : {0.7, 1.3}) {
                scene.settings.samplesPerVoxel = spv;
                scene.settings.emptySpaceSkipping = true;
                const auto skipped = renderImage(renderer, scene, 96, 96);
                ASSERT_TRUE(renderer.lastVariant().has(kEmptySpaceSkipping));
                scene.settings.emptySpaceSkipping = false;
                EXPECT_EQ(renderImage(renderer, scene, 96, 96), skipped)
                    << toString(view) << " orbited " << degrees << " degrees, " << spv << " samples per voxel";
                ++views;
            }
        }
    EXPECT_EQ(views, 18);
    EXPECT_GT(renderer.emptyBlockFraction(), 0.85); // the blobs' blocks are few, most rays leap
}
