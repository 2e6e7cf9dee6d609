#pragma once
// Synthetic ID images for label layout tests and benchmarks: organ-like ellipses painted in
// order (later ones on top), thin lines, unlabelled tissue, and the label requests for them.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/labels/IdImage.hpp"
#include "core/labels/LabelLayout.hpp"

namespace ves::test {

struct Ellipse {
    glm::dvec2 centrePx{0.0}; // relative to the image centre, px
    glm::dvec2 radiiPx{1.0};
    double angleRad = 0.0;
    std::uint32_t segment = 0;
};

struct Scene {
    int width = 0, height = 0;
    std::vector<Ellipse> ellipses;
};

inline IdImage emptyImage(int width, int height)
{
    IdImage image;
    image.width = width;
    image.height = height;
    image.segmentIds.assign(static_cast<std::size_t>(width) * height, 0);
    image.foreground.assign(image.segmentIds.size(), 0);
    return image;
}

inline void paint(IdImage& image, int x, int y, std::uint32_t segment)
{
    if (x < 0 || y < 0 || x >= image.width || y >= image.height)
        return;
    const std::size_t i = static_cast<std::size_t>(y) * image.width + x;
    image.segmentIds[i] = segment;
    image.foreground[i] = 1;
}

// Renders the scene rotated by `rotationRad` about the image centre.
inline IdImage render(const Scene& scene, double rotationRad = 0.0)
{
    IdImage image = emptyImage(scene.width, scene.height);
    const glm::dvec2 mid(0.5 * scene.width, 0.5 * scene.height);
    const double c = std::cos(rotationRad), s = std::sin(rotationRad);
    for (const Ellipse& e : scene.ellipses) {
        const glm::dvec2 centre =
            mid + glm::dvec2(c * e.centrePx.x - s * e.centrePx.y, s * e.centrePx.x + c * e.centrePx.y);
        const double a = e.angleRad + rotationRad, ca = std::cos(a), sa = std::sin(a);
        const double r = std::max(e.radiiPx.x, e.radiiPx.y);
        const int x0 = std::max(0, static_cast<int>(centre.x - r) - 1);
        const int x1 = std::min(scene.width - 1, static_cast<int>(centre.x + r) + 1);
        const int y0 = std::max(0, static_cast<int>(centre.y - r) - 1);
        const int y1 = std::min(scene.height - 1, static_cast<int>(centre.y + r) + 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const glm::dvec2 d = glm::dvec2(x + 0.5, y + 0.5) - centre;
                const double u = (ca * d.x + sa * d.y) / e.radiiPx.x, v = (-sa * d.x + ca * d.y) / e.radiiPx.y;
                if (u * u + v * v <= 1.0)
                    paint(image, x, y, e.segment);
            }
    }
    return image;
}

// `count` organ-like blobs of segments 1..count clustered around the image centre, plus an
// unlabelled body ellipse (segment 1000) underneath when `withBody`.
inline Scene organScene(int width, int height, int count, std::uint32_t seed, bool withBody = true)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Scene scene{width, height, {}};
    const double extent = 0.3 * std::min(width, height);
    if (withBody)
        scene.ellipses.push_back({{0.0, 0.0}, {extent * 1.1, extent * 1.25}, 0.0, 1000});
    for (int i = 0; i < count; ++i) {
        const double r = extent * std::sqrt(unit(rng)), phi = unit(rng) * 6.283185307179586;
        const double size = extent * (0.04 + 0.18 * unit(rng));
        scene.ellipses.push_back({{r * std::cos(phi), r * std::sin(phi)},
                                  {size * (0.5 + unit(rng)), size * (0.5 + unit(rng))},
                                  unit(rng) * 3.14159,
                                  static_cast<std::uint32_t>(i + 1)});
    }
    return scene;
}

// Requests for segments 1..count, text 30..110 x 11..15 px, random priorities; `selected` (0 =
// none) is marked selected.
inline std::vector<LabelRequest> requestsFor(int count, std::uint32_t seed, std::uint32_t selected = 0)
{
    std::mt19937 rng(seed * 7919u + 13u);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<LabelRequest> requests;
    for (int i = 1; i <= count; ++i) {
        LabelRequest r;
        r.segment = static_cast<std::uint32_t>(i);
        r.caption = "segment " + std::to_string(i);
        r.textSizePx = {static_cast<float>(30.0 + 80.0 * unit(rng)), static_cast<float>(11.0 + 4.0 * unit(rng))};
        r.priority = std::floor(unit(rng) * 5.0);
        r.selected = r.segment == selected;
        requests.push_back(r);
    }
    return requests;
}

} // namespace ves::test
