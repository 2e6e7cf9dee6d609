#pragma once
// The one declared range of every numeric setting a user can give: CLI options, session and
// render-settings files, and the settings panel's spin boxes all check against (or are bounded
// by) these, so a value one front end accepts is accepted by all, and a value outside is refused
// with the range in the message. Each bound is inclusive; a range keeps values
// where the renderer is defined (e.g. |g|^p needs p >= 0; ERT 0 would end every ray at once).
#include <optional>
#include <string>
#include <string_view>

namespace ves {

struct NumericRange {
    double lo = 0.0, hi = 0.0;
    std::string_view unit = {}; // appended to the range in messages ("mm", "px"), may be empty

    // False for NaN and infinities too (the bounds are finite).
    bool contains(double value) const { return value >= lo && value <= hi; }
    // "0.05..64", "0.5..8 mm": locale-independent, shortest round-trip-ish form of the bounds.
    std::string text() const;
};

// `text` as one number in the C locale with nothing after it; nullopt when it is not one.
std::optional<double> parseNumber(std::string_view text);

// "'-1' is outside 0..10" style message body for `value` (as typed or as stored).
std::string outsideRangeMessage(const std::string& valueText, const NumericRange& range);

namespace ranges {
// Data
inline constexpr NumericRange kPhantomVoxelMm{0.5, 8.0, "mm"};
inline constexpr NumericRange kImageSizePx{1.0, 16384.0, "px"};
// Ray marching
inline constexpr NumericRange kSamplesPerVoxel{0.05, 64.0};
inline constexpr NumericRange kErtThreshold{0.001, 1.0};
inline constexpr NumericRange kInteractionResolution{0.05, 1.0};
inline constexpr NumericRange kInteractionSamples{0.01, 1.0};
// Importance-aware composition and outlines
inline constexpr NumericRange kImportanceWeight{0.0, 1e4};
inline constexpr NumericRange kSegmentImportance{0.0, 1e6};
inline constexpr NumericRange kSilhouetteEdge{0.0, 100.0}; // s1, s2 (of 1 - |V.N|; above 1 never reached)
inline constexpr NumericRange kSilhouetteExponent{0.0, 10.0};
inline constexpr NumericRange kSilhouetteDarkening{0.0, 100.0};
inline constexpr NumericRange kGradientFullScaleHuPerMm{1e-3, 1e5, "HU/mm"};
// Shading
inline constexpr NumericRange kLightFactor{0.0, 10.0}; // ambient, diffuse, specular
inline constexpr NumericRange kShininess{0.0, 1000.0};
inline constexpr NumericRange kToneFactor{0.0, 1.0};
inline constexpr NumericRange kColorComponent{0.0, 1.0};
// Segments
inline constexpr NumericRange kOpacityPerMm{0.0, 1.0, "per mm"};
// Focus lens, in viewport units (centre) and relative to min(width, height) (radius, soft edge)
inline constexpr NumericRange kLensCentre{0.0, 1.0};
inline constexpr NumericRange kLensRadius{0.0, 10.0};
inline constexpr NumericRange kLensSoftWidth{0.0, 1.0};
// Camera: distances scale with the data (1e-4 mm voxels to 1e4 mm ones)
inline constexpr NumericRange kCameraDistanceMm{1e-9, 1e12, "mm"};
inline constexpr NumericRange kCameraTargetMm{-1e12, 1e12, "mm"};
inline constexpr NumericRange kFieldOfViewDegrees{1.0, 170.0, "degrees"};
// Labels and tools
inline constexpr NumericRange kFontPx{4.0, 200.0, "px"};
inline constexpr NumericRange kLabelCoherenceDegrees{1.0, 360.0, "degrees"};
inline constexpr NumericRange kFrameCount{1.0, 100000.0};
inline constexpr NumericRange kBenchFrames{1.0, 10000.0};
inline constexpr NumericRange kBenchRounds{1.0, 100.0};
inline constexpr NumericRange kBenchSeconds{0.5, 600.0, "s"};
} // namespace ranges

} // namespace ves
