// MetaImage header check (.mha with the data inline, .mhd with a separate data file): the text
// header within sane line and key lengths, grid, type, LPS matrix, byte order, data file, header
// skip and compressed data.
#include "core/io/HeaderChecks.hpp"
#include "core/util/Strings.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxMetaKeyChars = 64;
constexpr std::size_t kMaxLineChars = 255; // real header lines are far shorter

} // namespace

ValidatedHeader validateMetaImage(const fs::path& path, const LoadLimits& limits)
{
    requireReadableFile(path);
    std::ifstream in(path, std::ios::binary);
    HeaderFields fields;
    std::string line;
    std::uint64_t headerBytes = 0;
    int lineNo = 0;
    while (std::getline(in, line)) {
        headerBytes += line.size() + 1;
        ++lineNo;
        if (lineNo > 200)
            fail(path, "no ElementDataFile line in the first 200 lines; not a MetaImage header");
        // MetaIO copies string values (Comment, Name, ElementDataFile, ...) into 255-byte
        // buffers with strcpy; real header lines are far shorter.
        if (line.size() >= kMaxLineChars)
            fail(path, "header line " + std::to_string(lineNo) + " is longer than " +
                           std::to_string(kMaxLineChars - 1) + " characters; the header is corrupt");
        // MetaIO reads header lines as C strings: after a NUL it sees another key than we do
        // (found by fuzz.volume: "ElementDataFile\0... = x" named a data file to VTK only).
        if (line.find('\0') != std::string::npos)
            fail(path, "header line " + std::to_string(lineNo) + " contains a NUL byte; the header is corrupt");
        const auto eq = line.find('=');
        if (eq == std::string::npos) {
            if (trimmedString(line).empty())
                continue;
            fail(path, "line " + std::to_string(lineNo) + " is not 'Key = Value'");
        }
        const std::string key = trimmedString(line.substr(0, eq));
        // MetaIO copies field names into 255-byte buffers with strcpy (found by fuzz.volume: a
        // 355-byte key overflowed one); real keys are a few dozen characters.
        if (key.size() > kMaxMetaKeyChars)
            fail(path, "the key on header line " + std::to_string(lineNo) + " is longer than " +
                           std::to_string(kMaxMetaKeyChars) + " characters; the header is corrupt");
        fields[key] = trimmedString(line.substr(eq + 1));
        if (key == "ElementDataFile")
            break;
    }
    if (!fields.count("ElementDataFile"))
        fail(path, "no ElementDataFile in the header; the file is not a MetaImage or is truncated");
    bool ok = false;
    const auto ndims = parseNumbers<long long>(fields["NDims"], ok);
    if (!ok || ndims.size() != 1 || ndims[0] != 3)
        fail(path, "NDims is '" + fields["NDims"] + "'; only 3D volumes (NDims = 3) are supported");
    const auto dimSize = parseNumbers<long long>(fields["DimSize"], ok);
    if (!ok || dimSize.size() != 3)
        fail(path, "DimSize '" + fields["DimSize"] + "' must be three integers");
    for (long long d : dimSize)
        if (d <= 0 || d > (1 << 30))
            fail(path, "DimSize '" + fields["DimSize"] + "' must be three positive integers");
    ValidatedHeader out;
    out.grid.dims =
        glm::ivec3(static_cast<int>(dimSize[0]), static_cast<int>(dimSize[1]), static_cast<int>(dimSize[2]));
    const std::uint64_t count = checkedVoxelCount(out.grid.dims, limits, path.string());
    out.type = scalarFromName(fields["ElementType"], ok);
    if (!ok)
        fail(path, "ElementType '" + fields["ElementType"] + "' is not a supported scalar type");
    out.bytesPerVoxel = bytesOf(out.type);
    if (fields.count("ElementNumberOfChannels") && trimmedString(fields["ElementNumberOfChannels"]) != "1")
        fail(path,
             "ElementNumberOfChannels is " + fields["ElementNumberOfChannels"] + "; only scalar volumes are supported");
    glm::dvec3 spacing(1.0), origin(0.0);
    for (const char* key : {"ElementSpacing", "ElementSize"}) {
        if (fields.count(key)) {
            const auto s = parseNumbers<double>(fields[key], ok);
            if (!ok || s.size() != 3 || !(s[0] > 0 && s[1] > 0 && s[2] > 0))
                fail(path, std::string(key) + " '" + fields[key] + "' must be three positive numbers");
            spacing = {s[0], s[1], s[2]};
            break;
        }
    }
    for (const char* key : {"Offset", "Position", "Origin"}) {
        if (fields.count(key)) {
            const auto o = parseNumbers<double>(fields[key], ok);
            if (!ok || o.size() != 3)
                fail(path, std::string(key) + " '" + fields[key] + "' must be three numbers");
            origin = {o[0], o[1], o[2]};
            break;
        }
    }
    std::array<glm::dvec3, 3> axes{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
    for (const char* key : {"TransformMatrix", "Rotation", "Orientation"}) {
        if (fields.count(key)) {
            const auto m = parseNumbers<double>(fields[key], ok);
            if (!ok || m.size() != 9)
                fail(path, std::string(key) + " must be nine numbers");
            for (int a = 0; a < 3; ++a)
                axes[static_cast<std::size_t>(a)] =
                    glm::dvec3(m[static_cast<std::size_t>(3 * a)], m[static_cast<std::size_t>(3 * a + 1)],
                               m[static_cast<std::size_t>(3 * a + 2)]);
            break;
        }
    }
    for (int a = 0; a < 3; ++a)
        axes[static_cast<std::size_t>(a)] *= spacing[a];
    // MetaImage positions are in ITK's LPS patient space.
    out.grid.voxelToWorld = lpsToRas(gridMatrix(origin, axes));
    checkMatrix(path, out.grid.voxelToWorld);

    const std::string dataFile = fields["ElementDataFile"];
    checkDataFileName(path, dataFile);
    const bool compressed = toLowerAscii(fields["CompressedData"]) == "true";
    const std::uint64_t dataBytes = count * static_cast<std::uint64_t>(out.bytesPerVoxel);
    std::uint64_t compressedSize = std::numeric_limits<std::uint64_t>::max(); // MetaIO reads this many
    if (compressed && fields.count("CompressedDataSize")) {
        const auto csize = parseNumbers<long long>(fields["CompressedDataSize"], ok);
        if (!ok || csize.size() != 1 || csize[0] <= 0 ||
            static_cast<std::uint64_t>(csize[0]) > (std::uint64_t(1) << 40))
            fail(path, "CompressedDataSize '" + fields["CompressedDataSize"] + "' is invalid");
        compressedSize = static_cast<std::uint64_t>(csize[0]);
    }
    VoxelLayout& layout = out.layout.emplace();
    layout.file = path;
    layout.compressed = compressed;
    layout.compressedBytes = compressedSize;
    for (const char* key : {"BinaryDataByteOrderMSB", "ElementByteOrderMSB"})
        if (fields.count(key))
            layout.bigEndian = toLowerAscii(fields[key]) == "true";
    // Inline data for these spellings only, as MetaIO reads it; any other names a data file.
    if (dataFile == "LOCAL" || dataFile == "Local" || dataFile == "local") {
        layout.fileOffset = std::min(fileSize(path), headerBytes);
    } else {
        layout.file = path.parent_path() / dataFile;
        std::error_code ec;
        if (!fs::is_regular_file(layout.file, ec))
            fail(path, "its data file '" + layout.file.string() + "' is missing");
    }
    const std::uint64_t available = fileSize(layout.file) - std::min(fileSize(layout.file), layout.fileOffset);
    if (fields.count("HeaderSize")) {
        const auto skip = parseNumbers<long long>(fields["HeaderSize"], ok);
        if (!ok || skip.size() != 1 || skip[0] < -1 || skip[0] > (1ll << 40) || (skip[0] == -1 && compressed))
            fail(path, "HeaderSize '" + fields["HeaderSize"] + "' is invalid (a count of bytes, or -1 with raw data)");
        layout.streamSkip =
            skip[0] == -1 ? available - std::min(available, dataBytes) : static_cast<std::uint64_t>(skip[0]);
    }
    if (!compressed && available < layout.streamSkip + dataBytes)
        fail(path,
             "the voxel data is truncated: " + std::to_string(available - std::min(available, layout.streamSkip)) +
                 " of " + std::to_string(dataBytes) + " bytes present");
    if (compressed && available == 0)
        fail(path, "the compressed voxel data is empty");
    return out;
}

} // namespace ves::detail
