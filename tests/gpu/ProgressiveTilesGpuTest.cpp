// Progressive frames (R10): a frame built up tile by tile equals the frame rendered whole, colour
// and ID map, on both ray-march paths; pixels outside a tile keep what the target had.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "GpuTestSupport.hpp"
#include "core/phantom/Phantom.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

struct PhantomCase {
    PhantomData data = generatePhantom(8.0);
    Scene scene;
    PhantomCase()
    {
        scene = Scene::forData(&data.labels, data.anatomy);
        scene.camera = viewCamera(data.ct.grid, StandardView::Anterior);
        scene.camera.orbit({0, 0, 1}, 25.0);
        scene.selectedSegment = 3;
    }
};

void clearTarget(const OffscreenTarget& target, float grey)
{
    const float colour[4] = {grey, grey, grey, 1.0f};
    glClearNamedFramebufferfv(target.target().framebuffer, GL_COLOR, 0, colour);
}

} // namespace

TEST(ProgressiveTiles, TilesAddUpToTheWholeFrame)
{
    context();
    PhantomCase c;
    VolumeRenderer renderer;
    renderer.setData(c.data.ct, &c.data.labels);
    const int width = 70, height = 54; // not a multiple of the tile size: edge tiles are partial
    for (const RayMarchPath path : {RayMarchPath::Fragment, RayMarchPath::Compute}) {
        OffscreenTarget whole(width, height), tiled(width, height);
        RenderOptions options;
        options.idMap = true;
        options.path = path;
        renderer.render(c.scene, whole.target(), options);
        const std::vector<std::uint8_t> wholePixels = whole.readPixels();
        const IdMap wholeIds = renderer.readIdMap();

        clearTarget(tiled, 1.0f);
        const int tile = 24;
        int tiles = 0;
        for (int y = 0; y < height; y += tile)
            for (int x = 0; x < width; x += tile) {
                options.tilePx = {x, y, tile, tile};
                renderer.render(c.scene, tiled.target(), options);
                ++tiles;
                if (tiles == 1) {
                    // Only the first tile (bottom left) is written; the rest keeps its white.
                    // readPixels gives rows top down: pixel (x, y) is row height - 1 - y.
                    const std::vector<std::uint8_t> partial = tiled.readPixels();
                    const auto at = [&](int px, int py) {
                        return (static_cast<std::size_t>(height - 1 - py) * width + static_cast<std::size_t>(px)) * 4;
                    };
                    const std::size_t outside = at(60, 40);
                    EXPECT_EQ(partial[outside], 255) << toString(path);
                    const std::size_t inside = at(12, 20);
                    EXPECT_EQ(partial[inside], wholePixels[inside]) << toString(path);
                }
            }
        EXPECT_EQ(tiles, 9);
        EXPECT_EQ(tiled.readPixels(), wholePixels) << toString(path);
        const IdMap tiledIds = renderer.readIdMap();
        EXPECT_EQ(tiledIds.segment, wholeIds.segment) << toString(path);
        EXPECT_EQ(tiledIds.depthMm, wholeIds.depthMm) << toString(path);
        // The body is in the picture: the comparison is not of two empty frames.
        EXPECT_GT(
            std::count_if(wholeIds.segment.begin(), wholeIds.segment.end(), [](std::uint32_t s) { return s != 0; }),
            width * height / 10);
    }
}

TEST(ProgressiveTiles, EmptyOrOutsideTileWritesNothing)
{
    context();
    PhantomCase c;
    VolumeRenderer renderer;
    renderer.setData(c.data.ct, &c.data.labels);
    OffscreenTarget target(32, 32);
    clearTarget(target, 0.0f);
    const std::vector<std::uint8_t> black = target.readPixels();
    RenderOptions options;
    options.tilePx = {40, 40, 16, 16}; // beyond the target
    renderer.render(c.scene, target.target(), options);
    EXPECT_EQ(target.readPixels(), black);
    options.tilePx = {-20, -20, 16, 16}; // before it
    renderer.render(c.scene, target.target(), options);
    EXPECT_EQ(target.readPixels(), black);
    options.tilePx = {0, 0, 0, 0}; // the whole target
    renderer.render(c.scene, target.target(), options);
    EXPECT_NE(target.readPixels(), black);
}
