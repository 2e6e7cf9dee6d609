#include <cmath>

#include <gtest/gtest.h>

#include "core/raycast/ImageMetrics.hpp"

using namespace ves;

TEST(ImageMetrics, LabOfKnownColours)
{
    const glm::dvec3 white = srgbToLab({1, 1, 1}), black = srgbToLab({0, 0, 0});
    EXPECT_NEAR(white.x, 100.0, 1e-3);
    EXPECT_NEAR(white.y, 0.0, 1e-3);
    EXPECT_NEAR(white.z, 0.0, 1e-3);
    EXPECT_NEAR(black.x, 0.0, 1e-9);
    EXPECT_NEAR(deltaE76(white, black), 100.0, 1e-3);
    // sRGB red: L 53.24, a 80.09, b 67.20 (published values).
    const glm::dvec3 red = srgbToLab({1, 0, 0});
    EXPECT_NEAR(red.x, 53.24, 0.02);
    EXPECT_NEAR(red.y, 80.09, 0.05);
    EXPECT_NEAR(red.z, 67.20, 0.05);
}

TEST(ImageMetrics, IdenticalImagesHaveNoErrorAndInfinitePsnr)
{
    const std::vector<std::uint8_t> a(4 * 6, 77);
    const ImageError e = compareImages(a, a, 3, 2);
    EXPECT_EQ(e.deltaEMean, 0.0);
    EXPECT_EQ(e.deltaEP99, 0.0);
    EXPECT_TRUE(std::isinf(e.psnrDb));
}

TEST(ImageMetrics, MeanPercentileAndPsnrOfKnownDifferences)
{
    // 100 pixels: 99 identical grey, one white against black.
    std::vector<std::uint8_t> a(400, 128), b(400, 128);
    for (int c = 0; c < 3; ++c) {
        a[c] = 255;
        b[c] = 0;
    }
    const ImageError e = compareImages(a, b, 10, 10);
    EXPECT_NEAR(e.deltaEMean, 1.0, 1e-3); // 100 / 100 pixels
    EXPECT_NEAR(e.deltaEP99, 0.0, 1e-9);  // the 99th percentile is still an identical pixel
    EXPECT_NEAR(e.psnrDb, 10.0 * std::log10(255.0 * 255.0 / (255.0 * 255.0 / 100.0)), 1e-9); // 20 dB
    // A uniform offset of 1 in every channel: MSE 1, PSNR 48.13 dB.
    std::vector<std::uint8_t> c(400, 100), d(400, 101);
    EXPECT_NEAR(compareImages(c, d, 10, 10).psnrDb, 20.0 * std::log10(255.0), 1e-9);
}

TEST(ImageMetrics, MismatchedSizesAreRejected)
{
    const std::vector<std::uint8_t> a(16, 0), b(12, 0);
    EXPECT_THROW(compareImages(a, b, 2, 2), std::invalid_argument);
    EXPECT_THROW(compareImages(a, a, 0, 4), std::invalid_argument);
    EXPECT_THROW(compareImages(a, a, -2, -2), std::invalid_argument);
}

TEST(ImageMetrics, SpatialErrorForgivesFineNoiseButNotAStructuredOffset)
{
    // A checkerboard of +-20 around grey against flat grey: large per-pixel error, nearly none
    // once blurred. A uniform offset of 20 keeps its error after the blur.
    const int w = 16, h = 16;
    std::vector<std::uint8_t> flat(w * h * 4, 128), noise(flat), offset(flat);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = static_cast<std::size_t>((y * w + x) * 4 + c);
                noise[i] = static_cast<std::uint8_t>((x + y) % 2 ? 148 : 108);
                offset[i] = 148;
            }
    const ImageError n = compareImages(noise, flat, w, h), o = compareImages(offset, flat, w, h);
    EXPECT_GT(n.deltaEMean, 5.0);
    EXPECT_LT(n.spatialDeltaEMean, 0.2 * n.deltaEMean);
    EXPECT_NEAR(o.spatialDeltaEMean, o.deltaEMean, 1e-9);
    EXPECT_EQ(compareImages(flat, flat, w, h).spatialDeltaEMean, 0.0);
}
