#include "core/io/SlicerSegmentation.hpp"

#include <charconv>
#include <fstream>
#include <locale>
#include <map>
#include <sstream>

#include "core/Error.hpp"
#include "core/util/Strings.hpp"

namespace ves {

namespace fs = std::filesystem;

namespace {

// As many header lines as the NRRD check accepts (NrrdHeader.cpp): 3D Slicer writes about ten per
// segment. A header beyond these is not one Slicer wrote.
constexpr std::size_t kMaxHeaderLines = 100000;
constexpr std::uintmax_t kMaxHeaderBytes = std::uintmax_t(64) << 20;

struct NrrdHeaderText {
    std::map<std::string, std::string> fields; // "dimension" -> "3"
    std::vector<std::pair<std::string, std::string>> keyValues;
};

NrrdHeaderText readHeaderText(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw LoadError(path.string() + ": cannot open the file; check that it exists and is readable");
    NrrdHeaderText header;
    std::string line;
    if (!std::getline(in, line) || line.rfind("NRRD", 0) != 0)
        throw LoadError(path.string() + ": no 'NRRD000x' magic on the first line; not a NRRD file");
    std::uintmax_t bytes = line.size() + 1;
    for (std::size_t lineNo = 2; std::getline(in, line); ++lineNo) {
        bytes += line.size() + 1;
        if (lineNo > kMaxHeaderLines || bytes > kMaxHeaderBytes)
            throw LoadError(path.string() + ": the NRRD header is longer than " + std::to_string(kMaxHeaderLines) +
                            " lines or 64 MiB; the file is damaged");
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            break; // the data follows
        if (line[0] == '#')
            continue;
        const auto keyValue = line.find(":=");
        const auto field = line.find(": ");
        if (keyValue != std::string::npos && (field == std::string::npos || keyValue < field))
            header.keyValues.emplace_back(line.substr(0, keyValue), line.substr(keyValue + 2));
        else if (field != std::string::npos)
            header.fields[toLowerAscii(trimmedString(line.substr(0, field)))] = trimmedString(line.substr(field + 2));
    }
    return header;
}

bool parseInt(std::string_view text, long long& value)
{
    text = trimView(text);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

// "Segment12_Name" -> 12 and "Name"; false for other keys.
bool splitSegmentKey(const std::string& key, int& number, std::string& property)
{
    if (key.rfind("Segment", 0) != 0)
        return false;
    const auto underscore = key.find('_', 7);
    long long n = 0;
    if (underscore == std::string::npos || !parseInt(std::string_view(key).substr(7, underscore - 7), n) || n < 0 ||
        n > 1000000)
        return false;
    number = static_cast<int>(n);
    property = key.substr(underscore + 1);
    return true;
}

} // namespace

std::vector<std::pair<std::string, std::string>> readNrrdKeyValues(const fs::path& path)
{
    return readHeaderText(path).keyValues;
}

std::optional<SlicerSegmentation> readSlicerSegmentation(const fs::path& path)
{
    const NrrdHeaderText header = readHeaderText(path);
    std::map<int, SlicerSegment> byNumber;
    std::map<int, bool> hasName;
    const std::string file = path.filename().string();
    for (const auto& [key, rawValue] : header.keyValues) {
        int number = 0;
        std::string property;
        if (!splitSegmentKey(key, number, property))
            continue;
        SlicerSegment& segment = byNumber[number];
        segment.number = number;
        const std::string value = trimmedString(rawValue);
        const std::string where = file + ": " + key + " '" + value.substr(0, 40) + "'";
        if (property == "Name") {
            segment.name = value;
            hasName[number] = !value.empty();
        } else if (property == "ID") {
            segment.id = value;
        } else if (property == "Color") {
            std::istringstream in(value);
            in.imbue(std::locale::classic());
            glm::vec3 c(0.0f);
            std::string rest;
            if (!(in >> c.r >> c.g >> c.b) || (in >> rest) || c.r < 0.0f || c.g < 0.0f || c.b < 0.0f || c.r > 1.0f ||
                c.g > 1.0f || c.b > 1.0f)
                throw LoadError(where + " is not a colour (three numbers 0..1); the segment table is damaged");
            segment.color = c;
        } else if (property == "LabelValue") {
            long long v = 0;
            if (!parseInt(value, v) || v <= 0)
                throw LoadError(where + " is not a label value (an integer > 0); the segment table is damaged");
            segment.labelValue = v;
        } else if (property == "Layer") {
            long long v = 0;
            if (!parseInt(value, v) || v < 0 || v > 65535)
                throw LoadError(where + " is not a layer number (an integer >= 0); the segment table is damaged");
            segment.layer = static_cast<int>(v);
        }
    }
    if (byNumber.empty())
        return std::nullopt;

    // Several layers: a 4D NRRD whose first (list) axis is the layer.
    const auto dimension = header.fields.find("dimension");
    int layers = 1;
    for (const auto& [n, s] : byNumber)
        layers = std::max(layers, s.layer + 1);
    if (const auto sizes = header.fields.find("sizes");
        dimension != header.fields.end() && dimension->second == "4" && sizes != header.fields.end()) {
        long long listSize = 0;
        if (parseInt(std::string_view(sizes->second).substr(0, sizes->second.find(' ')), listSize))
            layers = std::max<long long>(layers, std::min<long long>(listSize, 1000000));
    }
    if ((dimension != header.fields.end() && dimension->second != "3") || layers > 1)
        throw LoadError(file + ": a 3D Slicer segmentation with " + std::to_string(layers) +
                        " layers (overlapping segments are kept in separate layers of a 4D NRRD); only one-layer "
                        "segmentations open. In 3D Slicer export it as a label map (Segmentations module, "
                        "Export to files, or Export visible segments to binary labelmap) and open that");

    SlicerSegmentation out;
    std::map<std::int64_t, std::string> nameOfValue;
    for (auto& [n, s] : byNumber) {
        if (!hasName[n])
            throw LoadError(file + ": Segment" + std::to_string(n) + " has no name (Segment" + std::to_string(n) +
                            "_Name); the segment table is damaged");
        if (const auto [it, inserted] = nameOfValue.emplace(s.labelValue, s.name); !inserted)
            throw LoadError(file + ": segments '" + it->second + "' and '" + s.name + "' both have label value " +
                            std::to_string(s.labelValue) + " in one layer; the segment table is damaged");
        out.segments.push_back(std::move(s));
    }
    return out;
}

Anatomy buildSlicerSegmentationAnatomy(const SlicerSegmentation& segmentation, const std::string& title)
{
    Anatomy anatomy;
    anatomy.root.name[""] = title;
    anatomy.root.info[""] = "Segments of a 3D Slicer segmentation, with their names and colours.";
    for (const SlicerSegment& s : segmentation.segments) {
        AnatomyLabel label;
        label.id = s.labelValue;
        label.caption[""] = s.name;
        label.color = s.color;
        anatomy.root.labels.push_back(std::move(label));
    }
    return anatomy;
}

} // namespace ves
