#include "core/model/CtWindow.hpp"

#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>

namespace ves {

std::optional<CtWindow> ctWindowFromString(const std::string& text)
{
    if (text == "soft-tissue")
        return kSoftTissueWindow;
    if (text == "lung")
        return kLungWindow;
    if (text == "bone")
        return kBoneWindow;
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    CtWindow window;
    char comma = 0;
    if (!(in >> window.widthHu >> comma >> window.levelHu) || comma != ',' || !(in >> std::ws).eof())
        return std::nullopt;
    if (!std::isfinite(window.widthHu) || !std::isfinite(window.levelHu) || window.widthHu <= 0.0)
        return std::nullopt;
    return window;
}

std::uint8_t windowedGrey(double hu, const CtWindow& window)
{
    const double t = (hu - (window.levelHu - 0.5 * window.widthHu)) / window.widthHu;
    return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0, 1.0) * 255.0));
}

} // namespace ves
