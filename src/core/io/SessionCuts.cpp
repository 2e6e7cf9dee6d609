#include "core/io/SessionCuts.hpp"

#include <cmath>
#include <set>

namespace ves {

using nlohmann::json;

namespace {

json vec(const glm::dvec3& v)
{
    return json::array({v.x, v.y, v.z});
}

class CutsReader {
public:
    CutsReader(const std::string& source, Diagnostics& diagnostics) : m_source(source), m_diagnostics(diagnostics) {}

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const
    {
        throw LoadError(m_source + ": \"" + path + "\" " + problem);
    }

    void checkKeys(const json& object, const std::string& path, const std::set<std::string>& known) const
    {
        if (!object.is_object())
            fail(path, "must be an object");
        for (const auto& [key, value] : object.items())
            if (!known.count(key))
                m_diagnostics.warn(m_source + ": unknown key \"" + path + "." + key + "\" ignored");
    }

    // Three finite numbers (world mm or a direction).
    glm::dvec3 vector3(const json& object, const std::string& key, const std::string& path,
                       const glm::dvec3& fallback) const
    {
        if (!object.contains(key))
            return fallback;
        const json& v = object[key];
        if (!v.is_array() || v.size() != 3)
            fail(path + "." + key, "must be an array of three numbers");
        glm::dvec3 out;
        for (int i = 0; i < 3; ++i) {
            const json& e = v[static_cast<std::size_t>(i)];
            if (!e.is_number() || !std::isfinite(e.get<double>()) || std::abs(e.get<double>()) > 1e6)
                fail(path + "." + key, "must be an array of three numbers within +-1e6");
            out[i] = e.get<double>();
        }
        return out;
    }

    std::string word(const json& object, const std::string& key, const std::string& path,
                     const std::string& fallback) const
    {
        if (!object.contains(key))
            return fallback;
        if (!object[key].is_string())
            fail(path + "." + key, "must be a string");
        return object[key].get<std::string>();
    }

    double number(const json& object, const std::string& key, const std::string& path, double fallback) const
    {
        if (!object.contains(key))
            return fallback;
        if (!object[key].is_number() || !std::isfinite(object[key].get<double>()))
            fail(path + "." + key, "must be a number");
        return object[key].get<double>();
    }

private:
    std::string m_source;
    Diagnostics& m_diagnostics;
};

} // namespace

json cutsJson(const Cuts& cuts)
{
    json planes = json::array();
    for (const CutPlane& p : cuts.planes)
        planes.push_back({{"point_mm", vec(p.pointMm)}, {"normal", vec(p.normal)}, {"removes", toString(p.removes)}});
    return {
        {"planes", planes},
        {"crop", {{"enabled", cuts.crop.enabled}, {"min_mm", vec(cuts.crop.minMm)}, {"max_mm", vec(cuts.crop.maxMm)}}},
        {"face", toString(cuts.face)},
        {"window", {{"width_hu", cuts.window.widthHu}, {"level_hu", cuts.window.levelHu}}}};
}

Cuts readCutsJson(const json& object, const Cuts& fallback, const std::string& sourceName, Diagnostics& diagnostics)
{
    const CutsReader r(sourceName, diagnostics);
    r.checkKeys(object, "cuts", {"planes", "crop", "face", "window"});
    Cuts cuts = fallback;
    if (object.contains("planes")) {
        const json& planes = object["planes"];
        if (!planes.is_array())
            r.fail("cuts.planes", "must be an array of planes");
        if (planes.size() > kMaxCutPlanes)
            r.fail("cuts.planes", "holds " + std::to_string(planes.size()) + " planes; at most " +
                                      std::to_string(kMaxCutPlanes) + " can be on at once");
        cuts.planes.clear();
        for (std::size_t i = 0; i < planes.size(); ++i) {
            const std::string path = "cuts.planes[" + std::to_string(i) + "]";
            r.checkKeys(planes[i], path, {"point_mm", "normal", "removes"});
            CutPlane p;
            p.pointMm = r.vector3(planes[i], "point_mm", path, p.pointMm);
            p.normal = r.vector3(planes[i], "normal", path, p.normal);
            const std::string side = r.word(planes[i], "removes", path, toString(p.removes));
            const std::optional<CutSide> removes = cutSideFromString(side);
            if (!removes)
                r.fail(path + ".removes", "is \"" + side + "\"; expected camera, positive or negative");
            p.removes = *removes;
            cuts.planes.push_back(p);
        }
    }
    if (object.contains("crop")) {
        const json& crop = object["crop"];
        r.checkKeys(crop, "cuts.crop", {"enabled", "min_mm", "max_mm"});
        if (crop.contains("enabled")) {
            if (!crop["enabled"].is_boolean())
                r.fail("cuts.crop.enabled", "must be true or false");
            cuts.crop.enabled = crop["enabled"].get<bool>();
        }
        cuts.crop.minMm = r.vector3(crop, "min_mm", "cuts.crop", cuts.crop.minMm);
        cuts.crop.maxMm = r.vector3(crop, "max_mm", "cuts.crop", cuts.crop.maxMm);
    }
    const std::string face = r.word(object, "face", "cuts", toString(cuts.face));
    const std::optional<CutFace> parsedFace = cutFaceFromString(face);
    if (!parsedFace)
        r.fail("cuts.face", "is \"" + face + "\"; expected ct or labels");
    cuts.face = *parsedFace;
    if (object.contains("window")) {
        const json& w = object["window"];
        r.checkKeys(w, "cuts.window", {"width_hu", "level_hu"});
        cuts.window.widthHu = r.number(w, "width_hu", "cuts.window", cuts.window.widthHu);
        cuts.window.levelHu = r.number(w, "level_hu", "cuts.window", cuts.window.levelHu);
    }
    if (const std::string why = invalidReason(cuts); !why.empty())
        r.fail("cuts", "cannot be used: " + why);
    return cuts;
}

} // namespace ves
