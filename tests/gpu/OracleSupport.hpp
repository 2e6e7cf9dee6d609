#pragma once
// Shared by the tests with an independent oracle: AnalyticImagesGpuTest.cpp,
// AnalyticCompositionGpuTest.cpp, StepInvarianceGpuTest.cpp and EmptySpaceSkippingGpuTest.cpp.
// Every expected pixel is computed in the tests, by explicit arithmetic from the formulas of
// docs/RENDERING.md (opacity per millimetre, front-to-back and importance-aware composition in
// their textbook form, Blinn-Phong and tone shading, the silhouetteness), never through the shared
// TF table, src/core/Composition.hpp or the CPU reference renderer, so an error in that shared
// code cannot pass there.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "core/model/Scene.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

namespace ves::test {

using Rgb = glm::dvec3;

// 8-bit output rounding (0.5/255) plus float arithmetic and fixed-point texture filtering.
inline constexpr double kPixelTolerance = 1.5 / 255.0;

// The pixel at (x, y), y counted from the bottom as in GL, of an RGBA8 image read top row first.
inline Rgb pixelAt(const std::vector<std::uint8_t>& rgba, int width, int height, int x, int y)
{
    const std::size_t i = (static_cast<std::size_t>(height - 1 - y) * width + x) * 4;
    return Rgb(rgba[i], rgba[i + 1], rgba[i + 2]) / 255.0;
}

inline void expectPixel(const Rgb& got, const Rgb& expected, double tolerance, const std::string& what)
{
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], expected[c], tolerance)
            << what << ", channel " << c << " (expected " << expected.r << " " << expected.g << " " << expected.b
            << ", got " << got.r << " " << got.g << " " << got.b << ")";
}

// GLSL's smoothstep, written out.
inline double smoothStep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// sil = |g|^p * smoothstep(s1, s2, 1 - |V.N|) (docs/RENDERING.md).
inline double silhouetteOf(double gradientMagnitude, double viewDotNormal, const RenderSettings& s)
{
    return std::pow(gradientMagnitude, s.silhouetteP) *
           smoothStep(s.silhouetteS1, s.silhouetteS2, 1.0 - std::abs(viewDotNormal));
}

// The image of `scene`, RGBA8, top row first.
inline std::vector<std::uint8_t> renderImage(VolumeRenderer& renderer, const Scene& scene, int width, int height)
{
    OffscreenTarget target(width, height);
    renderer.render(scene, target.target());
    return target.readPixels();
}

} // namespace ves::test
