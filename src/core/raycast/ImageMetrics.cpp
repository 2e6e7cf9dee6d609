#include "core/raycast/ImageMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ves {

namespace {

double linearFromSrgb(double c)
{
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double labF(double t)
{
    constexpr double delta = 6.0 / 29.0;
    return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
}

// 5 x 5 binomial blur (1 4 6 4 1 per axis) of the RGB channels, clamped at the borders.
std::vector<glm::dvec3> blurred(const std::vector<std::uint8_t>& rgba, int width, int height)
{
    static constexpr double kWeights[5] = {1 / 16.0, 4 / 16.0, 6 / 16.0, 4 / 16.0, 1 / 16.0};
    const auto at = [&](int x, int y) {
        const std::size_t i = (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4;
        return glm::dvec3(rgba[i], rgba[i + 1], rgba[i + 2]) / 255.0;
    };
    std::vector<glm::dvec3> rows(static_cast<std::size_t>(width) * height), out(rows.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec3 sum(0.0);
            for (int k = -2; k <= 2; ++k)
                sum += kWeights[k + 2] * at(std::clamp(x + k, 0, width - 1), y);
            rows[static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)] = sum;
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec3 sum(0.0);
            for (int k = -2; k <= 2; ++k)
                sum += kWeights[k + 2] * rows[static_cast<std::size_t>(std::clamp(y + k, 0, height - 1)) * width +
                                              static_cast<std::size_t>(x)];
            out[static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)] = sum;
        }
    return out;
}

} // namespace

glm::dvec3 srgbToLab(const glm::dvec3& srgb)
{
    const glm::dvec3 rgb(linearFromSrgb(srgb.r), linearFromSrgb(srgb.g), linearFromSrgb(srgb.b));
    // Linear sRGB to XYZ (D65), then relative to the D65 white point.
    const double x = (0.4124564 * rgb.r + 0.3575761 * rgb.g + 0.1804375 * rgb.b) / 0.95047;
    const double y = (0.2126729 * rgb.r + 0.7151522 * rgb.g + 0.0721750 * rgb.b) / 1.00000;
    const double z = (0.0193339 * rgb.r + 0.1191920 * rgb.g + 0.9503041 * rgb.b) / 1.08883;
    const double fx = labF(x), fy = labF(y), fz = labF(z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

double deltaE76(const glm::dvec3& labA, const glm::dvec3& labB)
{
    return glm::length(labA - labB);
}

ImageError compareImages(const std::vector<std::uint8_t>& rgba, const std::vector<std::uint8_t>& referenceRgba,
                         int width, int height)
{
    const std::size_t pixels = width > 0 && height > 0 ? static_cast<std::size_t>(width) * height : 0;
    if (pixels == 0 || rgba.size() != pixels * 4 || referenceRgba.size() != pixels * 4)
        throw std::invalid_argument("compareImages: both images must be " + std::to_string(width) + " x " +
                                    std::to_string(height) + " RGBA");
    std::vector<double> deltaE(pixels);
    double squared = 0.0;
    for (std::size_t i = 0; i < pixels; ++i) {
        const glm::dvec3 a(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]);
        const glm::dvec3 b(referenceRgba[4 * i], referenceRgba[4 * i + 1], referenceRgba[4 * i + 2]);
        deltaE[i] = deltaE76(srgbToLab(a / 255.0), srgbToLab(b / 255.0));
        const glm::dvec3 d = a - b;
        squared += glm::dot(d, d);
    }
    ImageError e;
    double sum = 0.0;
    for (double v : deltaE)
        sum += v;
    e.deltaEMean = sum / static_cast<double>(pixels);
    const std::size_t p99 = std::min(pixels - 1, static_cast<std::size_t>(std::ceil(0.99 * pixels)) - 1);
    std::nth_element(deltaE.begin(), deltaE.begin() + static_cast<std::ptrdiff_t>(p99), deltaE.end());
    e.deltaEP99 = deltaE[p99];
    const std::vector<glm::dvec3> a = blurred(rgba, width, height), b = blurred(referenceRgba, width, height);
    double spatialSum = 0.0;
    for (std::size_t i = 0; i < pixels; ++i)
        spatialSum += deltaE76(srgbToLab(a[i]), srgbToLab(b[i]));
    e.spatialDeltaEMean = spatialSum / static_cast<double>(pixels);
    const double mse = squared / (3.0 * static_cast<double>(pixels));
    e.psnrDb = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    return e;
}

} // namespace ves
