#pragma once
// How far an image is from a reference (for the accuracy-versus-time benchmarks): CIE76 colour difference
// (Euclidean distance in CIELAB, D65 white, from 8-bit sRGB) per pixel, its mean and 99th
// percentile, and the PSNR of the RGB channels. A delta-E of about 2.3 is a just noticeable
// difference.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

// sRGB 0..1 (gamma encoded) to CIELAB (L 0..100).
glm::dvec3 srgbToLab(const glm::dvec3& srgb);
double deltaE76(const glm::dvec3& labA, const glm::dvec3& labB);

struct ImageError {
    double deltaEMean = 0.0;
    double deltaEP99 = 0.0;
    double psnrDb = 0.0; // +infinity for identical images
    // Mean delta-E after blurring both images with a 5 x 5 binomial filter (about a Gaussian of
    // one pixel), in the spirit of S-CIELAB: what an eye sees at a normal viewing distance, where
    // fine noise averages out and structured errors such as wood-grain rings remain.
    double spatialDeltaEMean = 0.0;
};

// RGBA8 images of the same size (alpha ignored); throws std::invalid_argument otherwise.
ImageError compareImages(const std::vector<std::uint8_t>& rgba, const std::vector<std::uint8_t>& referenceRgba,
                         int width, int height);

} // namespace ves
