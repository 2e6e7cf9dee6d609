// NRRD header check (.nrrd attached, .nhdr detached): the field lines, grid, type, encoding, byte
// order and skip, space directions and origin, where the voxels are and the data size.
#include "core/io/HeaderChecks.hpp"
#include "core/util/Strings.hpp"

#include <algorithm>
#include <fstream>

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

// Lowercase letters in words separated by single spaces, as every NRRD field name is.
bool isNrrdFieldName(const std::string& name)
{
    if (name.empty() || name.front() == ' ' || name.back() == ' ' || name.find("  ") != std::string::npos)
        return false;
    return std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == ' '; });
}

} // namespace

ValidatedHeader validateNrrd(const fs::path& path, const LoadLimits& limits)
{
    requireReadableFile(path);
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0)
        fail(path, "no 'NRRD000x' magic on the first line; not a NRRD file");
    // VTK 9.1's NRRD reader loops forever on a header line cut short by a NUL byte.
    const auto checkNoNul = [&](int lineNo) {
        if (line.find('\0') != std::string::npos)
            fail(path, "header line " + std::to_string(lineNo) + " contains a NUL byte; the header is corrupt");
    };
    checkNoNul(1);
    HeaderFields fields;
    std::uint64_t headerBytes = line.size() + 1;
    int lineNo = 1;
    bool sawDimension = false;
    while (std::getline(in, line)) {
        headerBytes += line.size() + 1;
        ++lineNo;
        if (trimmedString(line).empty())
            break;
        // 3D Slicer writes about ten key/value lines per segment: 117 segments take 1200 lines.
        if (lineNo > 100000 || line.size() > 8192)
            fail(path, "header is longer than 100000 lines or has an over-long line");
        checkNoNul(lineNo);
        if (line[0] == '#')
            continue;
        const auto sep = line.find(": ");
        const auto keyValue = line.find(":=");
        if (keyValue != std::string::npos && (sep == std::string::npos || keyValue < sep))
            continue; // key/value comment pair
        if (sep == std::string::npos)
            fail(path, "header line " + std::to_string(lineNo) + " is not 'field: value'");
        const std::string rawKey = line.substr(0, sep);
        const std::string key = toLowerAscii(trimmedString(rawKey));
        // VTK 9.1 matches field names exactly as written: a "Dimension" or "   sizes" we accepted
        // would be missing for it, and its reader then reads through a null stream (SEGV).
        if (key != trimmedString(rawKey))
            fail(path, "field name '" + trimmedString(rawKey) + "' (line " + std::to_string(lineNo) +
                           ") is not lowercase; NRRD field names are lowercase");
        if (!isNrrdFieldName(rawKey))
            fail(path, "'" + rawKey.substr(0, 40) + "' (line " + std::to_string(lineNo) +
                           ") is not a NRRD field name (lowercase words separated by single spaces)");
        if (key == "dimension")
            sawDimension = true;
        if (key == "sizes" && !sawDimension)
            fail(path, "'sizes' comes before 'dimension' (line " + std::to_string(lineNo) + ")");
        // A field given twice (the spec forbids it) could mean one thing to us and another to VTK,
        // e.g. a harmless "data file" after a file pattern VTK expands into millions of names.
        const std::string alias = key == "datafile" ? "data file" : key == "data file" ? "datafile" : key;
        if (fields.count(key) || fields.count(alias))
            fail(path, "field '" + key + "' is given twice (line " + std::to_string(lineNo) + ")");
        fields[key] = trimmedString(line.substr(sep + 2));
    }
    bool ok = false;
    const auto dimension = parseNumbers<long long>(fields["dimension"], ok);
    if (!ok || dimension.size() != 1 || dimension[0] != 3)
        fail(path, "dimension is '" + fields["dimension"] + "'; only 3D scalar volumes (dimension: 3) are supported");
    const auto sizes = parseNumbers<long long>(fields["sizes"], ok);
    if (!ok || sizes.size() != 3)
        fail(path, "sizes '" + fields["sizes"] + "' must be three integers");
    for (long long s : sizes)
        if (s <= 0 || s > (1 << 30))
            fail(path, "sizes '" + fields["sizes"] + "' must be three positive integers");
    ValidatedHeader out;
    out.grid.dims = glm::ivec3(static_cast<int>(sizes[0]), static_cast<int>(sizes[1]), static_cast<int>(sizes[2]));
    const std::uint64_t count = checkedVoxelCount(out.grid.dims, limits, path.string());
    out.type = scalarFromName(fields["type"], ok);
    if (!ok)
        fail(path, "type '" + fields["type"] + "' is not a supported scalar type");
    out.bytesPerVoxel = bytesOf(out.type);
    const std::string encoding = toLowerAscii(fields.count("encoding") ? fields["encoding"] : "");
    if (encoding != "raw" && encoding != "gzip" && encoding != "gz")
        fail(path, "encoding '" + encoding + "' is not supported (use raw or gzip)");
    const std::string endian = toLowerAscii(fields.count("endian") ? fields["endian"] : "little");
    if (out.bytesPerVoxel > 1 && endian != "little" && endian != "big")
        fail(path, "endian '" + fields["endian"] + "' is neither little nor big");
    if (fields.count("line skip") && trimmedString(fields["line skip"]) != "0")
        fail(path, "'line skip' is not supported; resave the file without it");
    long long byteSkip = 0;
    if (fields.count("byte skip")) {
        const auto skip = parseNumbers<long long>(fields["byte skip"], ok);
        if (!ok || skip.size() != 1 || skip[0] < -1 || skip[0] > (1ll << 40) || (skip[0] == -1 && encoding != "raw"))
            fail(path, "'byte skip: " + fields["byte skip"] + "' is invalid (a count of bytes, or -1 with raw data)");
        byteSkip = skip[0];
    }

    glm::dvec3 origin(0.0);
    std::array<glm::dvec3, 3> axes{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
    const auto parseVector = [&](const std::string& text) {
        std::string t = text;
        std::replace(t.begin(), t.end(), '(', ' ');
        std::replace(t.begin(), t.end(), ')', ' ');
        std::replace(t.begin(), t.end(), ',', ' ');
        const auto v = parseNumbers<double>(t, ok);
        if (!ok || v.size() % 3 != 0)
            fail(path, "vector '" + text + "' is not a list of (x,y,z) triples");
        return v;
    };
    if (fields.count("space directions")) {
        const auto v = parseVector(fields["space directions"]);
        if (v.size() != 9)
            fail(path, "'space directions' must give three vectors");
        for (int a = 0; a < 3; ++a)
            axes[static_cast<std::size_t>(a)] = {v[static_cast<std::size_t>(3 * a)],
                                                 v[static_cast<std::size_t>(3 * a + 1)],
                                                 v[static_cast<std::size_t>(3 * a + 2)]};
    } else if (fields.count("spacings")) {
        const auto s = parseNumbers<double>(fields["spacings"], ok);
        if (!ok || s.size() != 3 || !(s[0] > 0 && s[1] > 0 && s[2] > 0))
            fail(path, "spacings '" + fields["spacings"] + "' must be three positive numbers");
        for (int a = 0; a < 3; ++a)
            axes[static_cast<std::size_t>(a)] *= s[static_cast<std::size_t>(a)];
    }
    if (fields.count("space origin")) {
        const auto v = parseVector(fields["space origin"]);
        if (v.size() != 3)
            fail(path, "'space origin' must be one vector");
        origin = {v[0], v[1], v[2]};
    }
    glm::dmat4 m = gridMatrix(origin, axes);
    const std::string space = toLowerAscii(fields["space"]);
    if (space.empty() || space == "left-posterior-superior" || space == "lps")
        m = lpsToRas(m);
    else if (space != "right-anterior-superior" && space != "ras")
        fail(path, "space '" + space + "' is not supported (use RAS or LPS)");
    out.grid.voxelToWorld = m;
    checkMatrix(path, m);

    VoxelLayout& layout = out.layout.emplace();
    layout.file = path;
    layout.fileOffset = std::min(fileSize(path), headerBytes);
    std::string dataFile = fields.count("data file") ? fields["data file"] : fields["datafile"];
    if (!dataFile.empty()) {
        checkDataFileName(path, dataFile);
        layout.file = path.parent_path() / dataFile;
        std::error_code ec;
        if (!fs::is_regular_file(layout.file, ec))
            fail(path, "its data file '" + layout.file.string() + "' is missing");
        layout.fileOffset = 0;
    }
    layout.compressed = encoding != "raw";
    layout.bigEndian = endian == "big";
    const std::uint64_t dataBytes = count * static_cast<std::uint64_t>(out.bytesPerVoxel);
    const std::uint64_t available = fileSize(layout.file) - std::min(fileSize(layout.file), layout.fileOffset);
    if (byteSkip == -1) // the data is the file's last bytes
        layout.streamSkip = available - std::min(available, dataBytes);
    else
        layout.streamSkip = static_cast<std::uint64_t>(byteSkip);
    if (encoding == "raw" && available < layout.streamSkip + dataBytes)
        fail(path,
             "the voxel data is truncated: " + std::to_string(available - std::min(available, layout.streamSkip)) +
                 " of " + std::to_string(dataBytes) + " bytes present");
    if (encoding != "raw" && available == 0)
        fail(path, "the compressed voxel data is empty");
    return out;
}

} // namespace ves::detail
