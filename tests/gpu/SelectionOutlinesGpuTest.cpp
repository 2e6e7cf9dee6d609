// The selected structure keeps its own colour (mildly brightened) and is marked by an
// outline in the selection colour around its visible pixels, drawn from the frame's ID map.
#include <cmath>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "core/model/Scene.hpp"
#include "core/phantom/Phantom.hpp"
#include "render/SelectionOutline.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

namespace {

// Hue in degrees of an 8-bit RGB colour (0 for greys).
double hueOf(const std::uint8_t* p)
{
    const double r = p[0], g = p[1], b = p[2];
    const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
    if (mx - mn < 1e-9)
        return 0.0;
    double h = mx == r ? (g - b) / (mx - mn) : mx == g ? 2.0 + (b - r) / (mx - mn) : 4.0 + (r - g) / (mx - mn);
    h *= 60.0;
    return h < 0 ? h + 360.0 : h;
}

double hueDistance(double a, double b)
{
    const double d = std::abs(a - b);
    return std::min(d, 360.0 - d);
}

struct Frame {
    std::vector<std::uint8_t> rgba; // top row first
    IdMap ids;                      // top row first
};

} // namespace

// One suite: the organs' cases take the organ's name as parameter, the others none.
class SelectionOutlines : public ::testing::TestWithParam<const char*> {};

TEST_P(SelectionOutlines, OutlineInTheSelectionColourAndTheOrganKeepsItsHue)
{
    context();
    static const PhantomData phantom = generatePhantom(3.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    scene.camera = viewCamera(phantom.ct.grid, StandardView::Anterior);
    scene.settings.jitter = false;
    const std::size_t organ = segmentsMatching(phantom.anatomy, scene, GetParam()).at(0);
    VolumeRenderer renderer;
    renderer.setData(phantom.ct, &phantom.labels);
    SelectionOutline outline;
    const int w = 256, h = 256;
    OffscreenTarget target(w, h);
    const auto frame = [&](bool selected) {
        scene.selectedSegment = selected ? static_cast<int>(organ) : -1;
        renderer.render(scene, target.target(), {true});
        Frame f;
        f.ids = renderer.readIdMap();
        if (selected) {
            EXPECT_GT(outline.draw(f.ids, scene.selectedSegment, target.target(), 2.0f), 0);
        }
        f.rgba = target.readPixels();
        return f;
    };
    const Frame plain = frame(false), selected = frame(true);
    ASSERT_EQ(selected.ids.width, w);
    // Distance (pixels, between centres) from each pixel to the nearest pixel of the organ, by
    // brute force over a small window: 0 inside, > 5 when farther.
    const auto inOrgan = [&](int x, int yTop) {
        if (x < 0 || yTop < 0 || x >= w || yTop >= h)
            return false;
        const std::size_t i = static_cast<std::size_t>(yTop) * w + x;
        return selected.ids.segment[i] == organ && selected.ids.depthMm[i] >= 0.0f;
    };
    const auto distance = [&](int x, int y) {
        double best = 99.0;
        for (int dy = -5; dy <= 5; ++dy)
            for (int dx = -5; dx <= 5; ++dx)
                if (inOrgan(x + dx, y + dy))
                    best = std::min(best, std::hypot(dx, dy));
        return best;
    };
    const glm::ivec3 selection = glm::ivec3(glm::round(kSelectionColor * 255.0f));
    int band = 0, bandInColour = 0, interior = 0, darkLine = 0, darkLineDark = 0;
    double hueError = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d = distance(x, y);
            const std::uint8_t* p = &selected.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
            if (d >= 1.9 && d <= 2.9) { // inside the coloured band, clear of the dark lines
                ++band;
                bandInColour += std::abs(p[0] - selection.r) <= 2 && std::abs(p[1] - selection.g) <= 2 &&
                                std::abs(p[2] - selection.b) <= 2;
            } else if (d == 1.0) {
                ++darkLine;
                darkLineDark += p[0] + p[1] + p[2] < 3 * 60;
            } else if (d == 0.0 && distance(x - 3, y) == 0.0 && distance(x + 3, y) == 0.0 &&
                       distance(x, y - 3) == 0.0 && distance(x, y + 3) == 0.0) {
                // Well inside the organ: its own hue, not the selection colour's.
                const std::uint8_t* q = &plain.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
                if (std::max({q[0], q[1], q[2]}) - std::min({q[0], q[1], q[2]}) < 20)
                    continue; // too grey for a stable hue (a specular highlight)
                ++interior;
                hueError += hueDistance(hueOf(p), hueOf(q));
                // Brightened, never darkened.
                EXPECT_GE(p[0] + p[1] + p[2] + 3, q[0] + q[1] + q[2]) << x << "," << y;
            }
        }
    ASSERT_GT(band, 40) << GetParam() << ": the organ is not in view";
    EXPECT_GE(bandInColour, band * 95 / 100) << GetParam() << ": " << bandInColour << " of " << band;
    EXPECT_GE(darkLineDark, darkLine * 90 / 100) << GetParam();
    ASSERT_GT(interior, 30) << GetParam();
    EXPECT_LT(hueError / interior, 4.0) << GetParam() << ": mean hue change in degrees";
}

INSTANTIATE_TEST_SUITE_P(, SelectionOutlines, ::testing::Values("Urinary bladder", "Liver", "Stomach"),
                         [](const auto& param) {
                             std::string name = param.param;
                             for (char& c : name)
                                 if (c == ' ')
                                     c = '_';
                             return name;
                         });

TEST_F(SelectionOutlines, NothingIsDrawnForNoSelectionOrAStructureOutOfView)
{
    context();
    SelectionOutline outline;
    OffscreenTarget target(8, 8);
    IdMap map;
    map.width = map.height = 8;
    map.segment.assign(64, 3);
    map.depthMm.assign(64, -1.0f); // no sample reached: not the structure
    EXPECT_EQ(outline.draw(map, 3, target.target()), 0);
    EXPECT_EQ(outline.draw(map, 0, target.target()), 0);
    map.depthMm.assign(64, 1.0f);
    EXPECT_EQ(outline.draw(map, 5, target.target()), 0);
    EXPECT_EQ(outline.draw(map, 3, target.target()), 64);
}
