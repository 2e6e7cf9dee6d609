#include "tools/RenderOutputs.hpp"

#include <cstdio>
#include <fstream>
#include <locale>
#include <stdexcept>

#include "core/labels/PinLabels.hpp"

namespace ves {

namespace {

std::string jsonString(const std::string& text)
{
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\')
            out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
            out += buffer;
            continue;
        }
        out += c;
    }
    return out + "\"";
}

} // namespace

// The placement in image pixels (row 0 = top), for other tools to check.
void writeLayout(const std::string& path, const LabelLayout& layout, const Scene& scene, int width, int height)
{
    std::ofstream out(path);
    if (!out)
        throw std::runtime_error(path + ": cannot write the label layout");
    out.imbue(std::locale::classic());
    out << "{\n  \"width\": " << width << ", \"height\": " << height << ",\n  \"hull\": [";
    for (std::size_t i = 0; i < layout.hullPx.size(); ++i)
        out << (i ? ", " : "") << "[" << layout.hullPx[i].x << ", " << layout.hullPx[i].y << "]";
    out << "],\n  \"labels\": [";
    for (std::size_t i = 0; i < layout.labels.size(); ++i) {
        const PlacedLabel& l = layout.labels[i];
        // A pin's label (core/labels/PinLabels.hpp) names its pin, from 1, and no label value.
        const bool pin = isPinLabelId(l.segment);
        out << (i ? "," : "") << "\n    {\"segment\": " << l.segment;
        if (pin)
            out << ", \"pin\": " << (l.segment - kPinLabelIdBase + 1) << ", \"label\": 0";
        else
            out << ", \"label\": " << scene.segments[l.segment].labelValue;
        out << ", \"caption\": " << jsonString(l.caption) << ", \"anchor\": [" << l.anchorPx.x << ", " << l.anchorPx.y
            << "], \"box\": [" << l.boxPx.min.x << ", " << l.boxPx.min.y << ", " << l.boxPx.max.x << ", "
            << l.boxPx.max.y << "], \"leader\": [[" << l.anchorPx.x << ", " << l.anchorPx.y << "], [" << l.leaderEndPx.x
            << ", " << l.leaderEndPx.y << "]], \"side\": \"" << toString(l.side)
            << "\", \"selected\": " << (l.selected ? "true" : "false") << "}";
    }
    out << "\n  ],\n  \"dropped\": [";
    for (std::size_t i = 0; i < layout.dropped.size(); ++i)
        out << (i ? ", " : "") << "{\"segment\": " << layout.dropped[i].segment << ", \"reason\": \""
            << toString(layout.dropped[i].reason) << "\"}";
    out << "]\n}\n";
}

void writeIdMap(const std::string& path, const IdMap& map, const Scene& scene)
{
    std::ofstream out(path);
    if (!out)
        throw std::runtime_error(path + ": cannot write the ID map");
    out.imbue(std::locale::classic());
    // Rows top first, like the PNG; label values of the data set (0 = background).
    out << "{\"width\": " << map.width << ", \"height\": " << map.height << ", \"label\": [";
    for (int y = 0, n = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x, ++n) {
            const std::uint32_t seg = map.segment[static_cast<std::size_t>(y) * map.width + x];
            out << (n ? "," : "") << (seg < scene.segments.size() ? scene.segments[seg].labelValue : 0);
        }
    out << "], \"depth_mm\": [";
    for (int y = 0, n = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x, ++n)
            out << (n ? "," : "") << map.depthMm[static_cast<std::size_t>(y) * map.width + x];
    out << "]}\n";
}

} // namespace ves
