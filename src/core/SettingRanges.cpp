#include "core/SettingRanges.hpp"

#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>

namespace ves {

namespace {

std::string numberText(double value)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    if (value == std::floor(value) && std::abs(value) < 1e7)
        out << std::fixed << std::setprecision(0) << value; // 1000000, not 1e+06
    else
        out << std::setprecision(6) << value;
    return out.str();
}

} // namespace

std::optional<double> parseNumber(std::string_view text)
{
    std::istringstream in{std::string(text)};
    in.imbue(std::locale::classic());
    double v = 0.0;
    if (!(in >> v) || !in.eof())
        return std::nullopt;
    return v;
}

std::string NumericRange::text() const
{
    std::string s = numberText(lo) + ".." + numberText(hi);
    if (!unit.empty())
        s += " " + std::string(unit);
    return s;
}

std::string outsideRangeMessage(const std::string& valueText, const NumericRange& range)
{
    return "is " + valueText + ", outside " + range.text();
}

} // namespace ves
