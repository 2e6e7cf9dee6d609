#pragma once
// A CT display window: how Hounsfield units map to grey. Shared by the slice images
// (core/slice/SliceImage) and the caps of cut planes (core/model/Cuts), so that a cut face and the
// slice at the same plane show the same grey for the same CT value.
#include <cstdint>
#include <optional>
#include <string>

namespace ves {

// A CT display window in Hounsfield units: grey 0 at level - width / 2, 255 at level + width / 2.
struct CtWindow {
    double widthHu = 400.0;
    double levelHu = 40.0;
};
inline constexpr CtWindow kSoftTissueWindow{400.0, 40.0};
inline constexpr CtWindow kLungWindow{1500.0, -600.0};
inline constexpr CtWindow kBoneWindow{1800.0, 400.0};
// "soft-tissue", "lung", "bone" or "W,L" (width > 0, both finite numbers); nullopt otherwise.
std::optional<CtWindow> ctWindowFromString(const std::string& text);
// The grey value of `hu` under `window`, 0..255 (rounded, clamped).
std::uint8_t windowedGrey(double hu, const CtWindow& window);

} // namespace ves
