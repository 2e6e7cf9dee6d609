#include "core/model/TransferFunction.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/Error.hpp"
#include "core/util/TextFile.hpp"

namespace ves {

namespace {

template <typename Point, typename Value, typename Get>
Value interpolate(const std::vector<Point>& points, double hu, Value outside, const Get& get)
{
    if (points.empty())
        return outside;
    if (hu <= points.front().hu)
        return get(points.front());
    if (hu >= points.back().hu)
        return get(points.back());
    const auto upper =
        std::upper_bound(points.begin(), points.end(), hu, [](double h, const Point& p) { return h < p.hu; });
    const Point& b = *upper;
    const Point& a = *(upper - 1);
    const double t = (b.hu - a.hu) > 0.0 ? (hu - a.hu) / (b.hu - a.hu) : 1.0;
    return get(a) * static_cast<float>(1.0 - t) + get(b) * static_cast<float>(t);
}

} // namespace

glm::vec3 TransferFunction::colorAt(double hu) const
{
    return interpolate(color, hu, glm::vec3(1.0f), [](const ColorPoint& p) { return p.rgb; });
}

double TransferFunction::opacityAt(double hu) const
{
    if (opacity.empty())
        return 0.0;
    if (hu <= opacity.front().hu)
        return opacity.front().opacityPerMm;
    if (hu >= opacity.back().hu)
        return opacity.back().opacityPerMm;
    const auto upper =
        std::upper_bound(opacity.begin(), opacity.end(), hu, [](double h, const OpacityPoint& p) { return h < p.hu; });
    const OpacityPoint& b = *upper;
    const OpacityPoint& a = *(upper - 1);
    const double t = (b.hu - a.hu) > 0.0 ? (hu - a.hu) / (b.hu - a.hu) : 1.0;
    return a.opacityPerMm * (1.0 - t) + b.opacityPerMm * t;
}

TransferFunction parseTransferFunctionJson(std::string_view text, const std::string& sourceName)
{
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) { // parse_error, and out_of_range for numbers like 1e999
        throw LoadError(sourceName + ": malformed JSON (" + e.what() + ")");
    }
    const auto fail = [&](const std::string& problem) { throw LoadError(sourceName + ": " + problem); };
    if (!json.is_object())
        fail("a transfer function is a JSON object with \"color\" and \"opacity\" arrays");
    for (const auto& [key, value] : json.items())
        if (key != "color" && key != "opacity")
            fail("unknown key \"" + key + "\"; expected \"color\" and \"opacity\"");
    TransferFunction tf;
    const auto numberAt = [&](const nlohmann::json& point, std::size_t i, const char* what, std::size_t n) {
        if (!point.is_array() || point.size() != n)
            fail(std::string(what) + " point " + point.dump() + " must be an array of " + std::to_string(n) +
                 " numbers");
        if (!point[i].is_number())
            fail(std::string(what) + " point " + point.dump() + " holds a non-number");
        const double v = point[i].get<double>();
        if (!std::isfinite(v))
            fail(std::string(what) + " point " + point.dump() + " holds a non-finite number");
        return v;
    };
    if (!json.contains("color") || !json["color"].is_array() || json["color"].empty())
        fail("\"color\" must be a non-empty array of [hu, r, g, b] points");
    if (!json.contains("opacity") || !json["opacity"].is_array() || json["opacity"].empty())
        fail("\"opacity\" must be a non-empty array of [hu, a] points");
    if (json["color"].size() > 65536 || json["opacity"].size() > 65536)
        fail("more than 65536 points");
    for (const auto& p : json["color"]) {
        TransferFunction::ColorPoint c{
            numberAt(p, 0, "color", 4),
            glm::vec3(numberAt(p, 1, "color", 4), numberAt(p, 2, "color", 4), numberAt(p, 3, "color", 4))};
        if (glm::any(glm::lessThan(c.rgb, glm::vec3(0.0f))) || glm::any(glm::greaterThan(c.rgb, glm::vec3(1.0f))))
            fail("color point " + p.dump() + ": r, g, b must be in 0..1");
        if (!tf.color.empty() && c.hu < tf.color.back().hu)
            fail("color points must be sorted by HU (" + p.dump() + " comes after " +
                 std::to_string(tf.color.back().hu) + ")");
        tf.color.push_back(c);
    }
    for (const auto& p : json["opacity"]) {
        TransferFunction::OpacityPoint o{numberAt(p, 0, "opacity", 2), numberAt(p, 1, "opacity", 2)};
        if (o.opacityPerMm < 0.0 || o.opacityPerMm > 1.0)
            fail("opacity point " + p.dump() + ": opacity must be in 0..1");
        if (!tf.opacity.empty() && o.hu < tf.opacity.back().hu)
            fail("opacity points must be sorted by HU (" + p.dump() + ")");
        tf.opacity.push_back(o);
    }
    return tf;
}

TransferFunction readTransferFunctionFile(const std::filesystem::path& path)
{
    return parseTransferFunctionJson(readTextFile(path, "transfer function file", kMaxTransferFunctionFileBytes),
                                     path.string());
}

std::string writeTransferFunctionJson(const TransferFunction& tf)
{
    nlohmann::json json;
    json["color"] = nlohmann::json::array();
    for (const auto& c : tf.color)
        json["color"].push_back({c.hu, c.rgb.r, c.rgb.g, c.rgb.b});
    json["opacity"] = nlohmann::json::array();
    for (const auto& o : tf.opacity)
        json["opacity"].push_back({o.hu, o.opacityPerMm});
    return json.dump(2);
}

TransferFunction segmentTransferFunction(const glm::vec3& color, double opacityPerMm)
{
    TransferFunction tf;
    tf.color = {{-1024.0, color}, {3071.0, color}};
    tf.opacity = {{-950.0, 0.0}, {-750.0, opacityPerMm}};
    return tf;
}

TransferFunction defaultCtTransferFunction()
{
    TransferFunction tf;
    tf.color = {{-1024.0, {0.0f, 0.0f, 0.0f}},
                {-200.0, {0.80f, 0.55f, 0.45f}},
                {40.0, {0.85f, 0.35f, 0.30f}},
                {200.0, {0.95f, 0.85f, 0.70f}},
                {1000.0, {1.0f, 0.98f, 0.92f}}};
    tf.opacity = {{-1024.0, 0.0}, {-300.0, 0.0}, {-100.0, 0.002}, {100.0, 0.01}, {200.0, 0.2}, {600.0, 0.8}};
    return tf;
}

double correctedOpacity(double opacityPerMm, double stepMm)
{
    if (opacityPerMm <= 0.0)
        return 0.0;
    if (opacityPerMm >= 1.0)
        return 1.0;
    // 1 - (1 - a)^d evaluated as -expm1(d * log1p(-a)): no cancellation for tiny a or d.
    return -std::expm1(stepMm * std::log1p(-opacityPerMm));
}

} // namespace ves
