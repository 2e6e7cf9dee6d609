#pragma once
// Reading values out of JSON objects with messages that name the file and the key
// ("SOURCE: \"camera.distance_mm\" is -5, outside ..."), shared by the session, lesson and other
// JSON readers of core: unknown keys are warned about once per object, a bad value throws
// LoadError. Header-only over nlohmann::json (which the libraries link privately).
#include <array>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/Error.hpp"
#include "core/SettingRanges.hpp"

namespace ves::json_reader {

using nlohmann::json;

// "PREFIXa, b, c" for up to `shown` items (five by default), "PREFIXa, b, c, d, e and N more" beyond.
inline std::string summarize(const std::vector<std::string>& items, const std::string& prefix, std::size_t shown = 5)
{
    std::string out = prefix;
    for (std::size_t i = 0; i < items.size() && i < shown; ++i)
        out += (i ? ", " : "") + items[i];
    if (items.size() > shown)
        out += " and " + std::to_string(items.size() - shown) + " more";
    return out;
}

// Reads values out of one JSON object, reporting "SOURCE: key PATH: problem".
class Reader {
public:
    Reader(const std::string& source, Diagnostics& diagnostics) : m_source(source), m_diagnostics(diagnostics) {}

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const
    {
        throw LoadError(m_source + ": \"" + path + "\" " + problem);
    }

    // One warning per object, however many unknown keys a hostile file holds.
    void checkKeys(const json& object, const std::string& path, const std::set<std::string>& known) const
    {
        if (!object.is_object())
            fail(path, "must be an object");
        std::vector<std::string> unknown;
        for (const auto& [key, value] : object.items())
            if (!known.count(key))
                unknown.push_back("\"" + (path.empty() ? key : path + "." + key) + "\"");
        if (!unknown.empty())
            m_diagnostics.warn(m_source + ": unknown " + summarize(unknown, unknown.size() == 1 ? "key " : "keys ") +
                               " ignored");
    }

    double number(const json& object, const std::string& key, const std::string& path, const NumericRange& range,
                  double fallback) const
    {
        if (!object.contains(key))
            return fallback;
        const json& v = object[key];
        if (!v.is_number())
            fail(path + key, "must be a number, got " + std::string(v.type_name()));
        const double d = v.get<double>();
        if (!range.contains(d))
            fail(path + key, outsideRangeMessage(v.dump(), range));
        return d;
    }

    bool boolean(const json& object, const std::string& key, const std::string& path, bool fallback) const
    {
        if (!object.contains(key))
            return fallback;
        if (!object[key].is_boolean())
            fail(path + key, "must be true or false");
        return object[key].get<bool>();
    }

    std::string string(const json& object, const std::string& key, const std::string& path,
                       const std::string& fallback) const
    {
        if (!object.contains(key))
            return fallback;
        if (!object[key].is_string())
            fail(path + key, "must be a string");
        return object[key].get<std::string>();
    }

    // Three numbers, each in its own range.
    glm::dvec3 vector3(const json& object, const std::string& key, const std::string& path, const glm::dvec3& fallback,
                       const std::array<NumericRange, 3>& ranges) const
    {
        if (!object.contains(key))
            return fallback;
        const json& v = object[key];
        if (!v.is_array() || v.size() != 3)
            fail(path + key, "must be an array of three numbers");
        glm::dvec3 out;
        for (int i = 0; i < 3; ++i) {
            if (!v[static_cast<std::size_t>(i)].is_number())
                fail(path + key, "must be an array of three numbers");
            out[i] = v[static_cast<std::size_t>(i)].get<double>();
            if (!ranges[static_cast<std::size_t>(i)].contains(out[i]))
                fail(path + key, "holds " + v.dump() + "; element " + std::to_string(i + 1) + " " +
                                     outsideRangeMessage(v[static_cast<std::size_t>(i)].dump(),
                                                         ranges[static_cast<std::size_t>(i)]));
        }
        return out;
    }

    Diagnostics& diagnostics() const { return m_diagnostics; }
    const std::string& source() const { return m_source; }

private:
    std::string m_source;
    Diagnostics& m_diagnostics;
};

} // namespace ves::json_reader
