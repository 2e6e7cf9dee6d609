// MetaImage header check (.mha with the data inline, .mhd with a separate data file): the text
// header with MetaIO's buffer limits, grid, type, LPS matrix, data file and compressed data.
#include "core/io/HeaderChecks.hpp"
#include "core/util/Strings.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include <zlib.h>

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxMetaKeyChars = 64;
constexpr std::size_t kMaxMetaPathChars = 255; // MetaIO's char[255] name and value buffers

// Inflates `size` bytes of `file` from `offset` (zlib or gzip, as MetaIO accepts) into a scratch
// buffer and fails unless the stream is whole and holds exactly `expectedBytes`. VTK 9.1's MetaIO
// loops forever on a stream that asks for a preset dictionary (found by fuzz.volume), and reads
// corrupt or short streams without a word; this pass costs one extra decompression.
void checkCompressedData(const fs::path& header, const fs::path& file, std::uint64_t offset, std::uint64_t size,
                         std::uint64_t expectedBytes)
{
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    z_stream z{};
    if (inflateInit2(&z, 15 + 32) != Z_OK) // 15 + 32: zlib or gzip header, detected
        fail(header, "cannot initialize zlib to check the compressed voxel data");
    std::vector<unsigned char> input(1 << 16), output(1 << 16);
    std::uint64_t produced = 0, remaining = size;
    int status = Z_OK;
    while (status != Z_STREAM_END) {
        if (z.avail_in == 0 && remaining > 0) {
            in.read(reinterpret_cast<char*>(input.data()),
                    static_cast<std::streamsize>(std::min<std::uint64_t>(remaining, input.size())));
            const auto got = static_cast<std::uint64_t>(in.gcount());
            if (got == 0)
                break;
            remaining -= got;
            z.next_in = input.data();
            z.avail_in = static_cast<uInt>(got);
        }
        z.next_out = output.data();
        z.avail_out = static_cast<uInt>(output.size());
        status = inflate(&z, Z_NO_FLUSH);
        produced += output.size() - z.avail_out;
        if (status == Z_NEED_DICT || status == Z_DATA_ERROR || status == Z_MEM_ERROR || produced > expectedBytes ||
            (status == Z_BUF_ERROR && z.avail_in == 0 && remaining == 0))
            break;
    }
    inflateEnd(&z);
    if (status == Z_NEED_DICT)
        fail(header, "the compressed voxel data asks for a preset zlib dictionary, which MetaImage never uses; "
                     "the data is corrupt");
    if (status == Z_DATA_ERROR || status == Z_MEM_ERROR)
        fail(header, "the compressed voxel data is corrupt (zlib: " + std::string(z.msg ? z.msg : "data error") + ")");
    const std::string expected = std::to_string(expectedBytes) + " bytes DimSize and ElementType call for";
    if (produced > expectedBytes)
        fail(header, "the compressed voxel data holds more than the " + expected);
    if (status != Z_STREAM_END)
        fail(header, "the compressed voxel data is truncated: it ends after " + std::to_string(produced) + " of the " +
                         expected);
    if (produced < expectedBytes)
        fail(header, "the compressed voxel data holds " + std::to_string(produced) + " of the " + expected);
}

} // namespace

ValidatedHeader validateMetaImage(const fs::path& path, const LoadLimits& limits)
{
    requireReadableFile(path);
    // MetaIO keeps file names in 255-byte buffers.
    if (path.string().size() >= kMaxMetaPathChars)
        fail(path, "the path is " + std::to_string(path.string().size()) +
                       " characters long; VTK's MetaImage reader handles at most " +
                       std::to_string(kMaxMetaPathChars - 1) + " (move the file to a shorter path)");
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
        if (line.size() >= kMaxMetaPathChars)
            fail(path, "header line " + std::to_string(lineNo) + " is longer than " +
                           std::to_string(kMaxMetaPathChars - 1) + " characters; the header is corrupt");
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
    if ((path.parent_path() / dataFile).string().size() >= kMaxMetaPathChars)
        fail(path, "the data file name '" + dataFile.substr(0, 40) +
                       "...' makes a path longer than VTK's MetaImage "
                       "reader handles (" +
                       std::to_string(kMaxMetaPathChars - 1) + " characters)");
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
    std::uint64_t available = 0, dataOffset = 0;
    fs::path dataPath = path;
    // MetaIO reads inline data for exactly these spellings; any other (found by fuzz.volume:
    // "lOCAL") names a data file, and VTK 9.1's MetaIO leaks a stream when it cannot open it.
    if (dataFile == "LOCAL" || dataFile == "Local" || dataFile == "local") {
        dataOffset = std::min(fileSize(path), headerBytes);
        available = fileSize(path) - dataOffset;
    } else {
        dataPath = path.parent_path() / dataFile;
        std::error_code ec;
        if (!fs::is_regular_file(dataPath, ec))
            fail(path, "its data file '" + dataPath.string() + "' is missing");
        available = fileSize(dataPath);
    }
    if (!compressed && available < dataBytes)
        fail(path, "the voxel data is truncated: " + std::to_string(available) + " of " + std::to_string(dataBytes) +
                       " bytes present");
    if (compressed && available == 0)
        fail(path, "the compressed voxel data is empty");
    if (compressed)
        checkCompressedData(path, dataPath, dataOffset, std::min(available, compressedSize), dataBytes);
    return out;
}

} // namespace ves::detail
