#include "core/io/HeaderValidation.hpp"
#include "core/util/Strings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <zlib.h>

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& problem)
{
    throw LoadError(path.string() + ": " + problem);
}

// Numbers parsed in the C locale whatever the process locale is.
template <typename T> std::vector<T> parseNumbers(const std::string& text, bool& ok)
{
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    std::vector<T> values;
    T v{};
    while (in >> v)
        values.push_back(v);
    ok = in.eof();
    return values;
}

std::uint64_t fileSize(const fs::path& path)
{
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec)
        fail(path, "cannot read the file size (" + ec.message() + ")");
    return size;
}

void requireReadableFile(const fs::path& path)
{
    std::error_code ec;
    if (!fs::exists(path, ec))
        fail(path, "file not found; check the path");
    if (!fs::is_regular_file(path, ec))
        fail(path, "not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, "file exists but cannot be opened for reading (permissions?)");
}

// Reads up to `count` bytes from the start of a plain or gzip file.
std::string readPrefix(const fs::path& path, std::size_t count)
{
    gzFile f = gzopen(path.string().c_str(), "rb");
    if (!f)
        fail(path, "cannot open the file for reading");
    std::string data(count, '\0');
    const int n = gzread(f, data.data(), static_cast<unsigned>(count));
    int err = 0;
    const char* message = gzerror(f, &err);
    const std::string zmessage = (n < 0 && message) ? message : "";
    gzclose(f);
    if (n < 0)
        fail(path, "corrupt compressed data (" + zmessage + ")");
    data.resize(static_cast<std::size_t>(n));
    return data;
}

ScalarType scalarFromName(const std::string& raw, bool& ok)
{
    static const std::map<std::string, ScalarType> names = {
        {"met_char", ScalarType::Int8},
        {"met_uchar", ScalarType::UInt8},
        {"met_short", ScalarType::Int16},
        {"met_ushort", ScalarType::UInt16},
        {"met_int", ScalarType::Int32},
        {"met_uint", ScalarType::UInt32},
        {"met_long", ScalarType::Int32},
        {"met_ulong", ScalarType::UInt32},
        {"met_long_long", ScalarType::Int64},
        {"met_ulong_long", ScalarType::UInt64},
        {"met_float", ScalarType::Float32},
        {"met_double", ScalarType::Float64},
        // NRRD type names and synonyms
        {"signed char", ScalarType::Int8},
        {"int8", ScalarType::Int8},
        {"int8_t", ScalarType::Int8},
        {"uchar", ScalarType::UInt8},
        {"unsigned char", ScalarType::UInt8},
        {"uint8", ScalarType::UInt8},
        {"uint8_t", ScalarType::UInt8},
        {"short", ScalarType::Int16},
        {"short int", ScalarType::Int16},
        {"signed short", ScalarType::Int16},
        {"signed short int", ScalarType::Int16},
        {"int16", ScalarType::Int16},
        {"int16_t", ScalarType::Int16},
        {"ushort", ScalarType::UInt16},
        {"unsigned short", ScalarType::UInt16},
        {"unsigned short int", ScalarType::UInt16},
        {"uint16", ScalarType::UInt16},
        {"uint16_t", ScalarType::UInt16},
        {"int", ScalarType::Int32},
        {"signed int", ScalarType::Int32},
        {"int32", ScalarType::Int32},
        {"int32_t", ScalarType::Int32},
        {"uint", ScalarType::UInt32},
        {"unsigned int", ScalarType::UInt32},
        {"uint32", ScalarType::UInt32},
        {"uint32_t", ScalarType::UInt32},
        {"float", ScalarType::Float32},
        {"double", ScalarType::Float64},
        // VTK XML type names
        {"float32", ScalarType::Float32},
        {"float64", ScalarType::Float64},
        {"int64", ScalarType::Int64},
        {"uint64", ScalarType::UInt64},
    };
    const auto it = names.find(toLowerAscii(trimmedString(raw)));
    ok = it != names.end();
    return ok ? it->second : ScalarType::Float32;
}

// Parses "key<sep>value" lines of a text header up to the first line for which `isEnd` is true
// or the end of `text`. Returns the byte offset after the header.
using HeaderFields = std::map<std::string, std::string>;

glm::dmat4 gridMatrix(const glm::dvec3& origin, const std::array<glm::dvec3, 3>& axes)
{
    glm::dmat4 m(1.0);
    for (int a = 0; a < 3; ++a)
        m[a] = glm::dvec4(axes[static_cast<std::size_t>(a)], 0.0);
    m[3] = glm::dvec4(origin, 1.0);
    return m;
}

void checkMatrix(const fs::path& path, const glm::dmat4& m)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                fail(path, "the voxel-to-world matrix contains NaN or infinity");
    // Scale-free: the volume spanned by the unit axis directions (1 for orthogonal axes, 0 for
    // coplanar ones), so that 1e-4 mm voxels pass and parallel axes fail at any spacing.
    glm::dmat3 directions(0.0);
    for (int a = 0; a < 3; ++a) {
        const double lengthMm = glm::length(glm::dvec3(m[a]));
        if (!(lengthMm >= std::numeric_limits<double>::min()) || !std::isfinite(lengthMm))
            fail(path, "the voxel axes are degenerate (zero spacing or parallel directions)");
        directions[a] = glm::dvec3(m[a]) / lengthMm;
    }
    if (!(std::abs(glm::determinant(directions)) > 1e-9))
        fail(path, "the voxel axes are degenerate (zero spacing or parallel directions)");
}

void checkDataFileName(const fs::path& path, const std::string& name)
{
    if (name.find('%') != std::string::npos || toLowerAscii(name).rfind("list", 0) == 0 ||
        name.find(' ') != std::string::npos)
        fail(path,
             "data file '" + name +
                 "' is a file pattern or list; only a single data file is supported (merge the slices into one file)");
}

} // namespace

int bytesOf(ScalarType type)
{
    switch (type) {
    case ScalarType::Int8:
    case ScalarType::UInt8:
        return 1;
    case ScalarType::Int16:
    case ScalarType::UInt16:
        return 2;
    case ScalarType::Int32:
    case ScalarType::UInt32:
    case ScalarType::Float32:
        return 4;
    case ScalarType::Int64:
    case ScalarType::UInt64:
    case ScalarType::Float64:
        return 8;
    }
    return 0;
}

std::uint64_t checkedVoxelCount(const glm::ivec3& dims, const LoadLimits& limits, const std::string& where)
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
        throw LoadError(where + ": image dimensions " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                        std::to_string(dims.z) + " are not all positive; the header is corrupt");
    std::uint64_t count = 0;
    if (__builtin_mul_overflow(static_cast<std::uint64_t>(dims.x), static_cast<std::uint64_t>(dims.y), &count) ||
        __builtin_mul_overflow(count, static_cast<std::uint64_t>(dims.z), &count) || count > limits.maxVoxels)
        throw LoadError(where + ": " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                        std::to_string(dims.z) + " voxels exceed the limit of " + std::to_string(limits.maxVoxels) +
                        " voxels; crop or downsample the volume first");
    return count;
}

glm::dmat4 lpsToRas(const glm::dmat4& voxelToLps)
{
    glm::dmat4 flip(1.0);
    flip[0][0] = -1.0;
    flip[1][1] = -1.0;
    return flip * voxelToLps;
}

// ---------------------------------------------------------------------------------------------
// NIfTI-1

namespace {

struct Nifti1Header {
    std::int32_t sizeofHdr;
    char dataType[10];
    char dbName[18];
    std::int32_t extents;
    std::int16_t sessionError;
    char regular;
    char dimInfo;
    std::int16_t dim[8];
    float intentP1, intentP2, intentP3;
    std::int16_t intentCode, datatype, bitpix, sliceStart;
    float pixdim[8];
    float voxOffset, sclSlope, sclInter;
    std::int16_t sliceEnd;
    char sliceCode, xyztUnits;
    float calMax, calMin, sliceDuration, toffset;
    std::int32_t glmax, glmin;
    char descrip[80];
    char auxFile[24];
    std::int16_t qformCode, sformCode;
    float quaternB, quaternC, quaternD, qoffsetX, qoffsetY, qoffsetZ;
    float srowX[4], srowY[4], srowZ[4];
    char intentName[16];
    char magic[4];
};
static_assert(sizeof(Nifti1Header) == 348);

bool niftiType(int code, ScalarType& type, int& bits)
{
    switch (code) {
    case 2:
        type = ScalarType::UInt8;
        bits = 8;
        return true;
    case 4:
        type = ScalarType::Int16;
        bits = 16;
        return true;
    case 8:
        type = ScalarType::Int32;
        bits = 32;
        return true;
    case 16:
        type = ScalarType::Float32;
        bits = 32;
        return true;
    case 64:
        type = ScalarType::Float64;
        bits = 64;
        return true;
    case 256:
        type = ScalarType::Int8;
        bits = 8;
        return true;
    case 512:
        type = ScalarType::UInt16;
        bits = 16;
        return true;
    case 768:
        type = ScalarType::UInt32;
        bits = 32;
        return true;
    case 1024:
        type = ScalarType::Int64;
        bits = 64;
        return true;
    case 1280:
        type = ScalarType::UInt64;
        bits = 64;
        return true;
    default:
        return false;
    }
}

template <typename T> void swapBytes(T& value)
{
    char* p = reinterpret_cast<char*>(&value);
    std::reverse(p, p + sizeof(T));
}

void swapHeader(Nifti1Header& h)
{
    swapBytes(h.sizeofHdr);
    for (auto& d : h.dim)
        swapBytes(d);
    swapBytes(h.datatype);
    swapBytes(h.bitpix);
    for (auto& p : h.pixdim)
        swapBytes(p);
    swapBytes(h.voxOffset);
    swapBytes(h.sclSlope);
    swapBytes(h.sclInter);
    swapBytes(h.qformCode);
    swapBytes(h.sformCode);
    for (float* f : {&h.quaternB, &h.quaternC, &h.quaternD, &h.qoffsetX, &h.qoffsetY, &h.qoffsetZ})
        swapBytes(*f);
    for (int i = 0; i < 4; ++i) {
        swapBytes(h.srowX[i]);
        swapBytes(h.srowY[i]);
        swapBytes(h.srowZ[i]);
    }
}

// The qform rotation from its quaternion (NIfTI-1 standard, nifti1_io quatern_to_mat44).
glm::dmat4 qformMatrix(const Nifti1Header& h, const glm::dvec3& spacing)
{
    double b = h.quaternB, c = h.quaternC, d = h.quaternD;
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {
        a = 1.0 / std::sqrt(b * b + c * c + d * d);
        b *= a;
        c *= a;
        d *= a;
        a = 0.0;
    } else {
        a = std::sqrt(a);
    }
    const double qfac = h.pixdim[0] < 0.0f ? -1.0 : 1.0;
    const glm::dmat3 r(glm::dvec3(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)),
                       glm::dvec3(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)),
                       glm::dvec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b));
    return gridMatrix({h.qoffsetX, h.qoffsetY, h.qoffsetZ},
                      {r[0] * spacing.x, r[1] * spacing.y, r[2] * (spacing.z * qfac)});
}

} // namespace

ValidatedHeader validateNifti(const fs::path& path, const LoadLimits& limits)
{
    requireReadableFile(path);
    const std::string head = readPrefix(path, sizeof(Nifti1Header) + 4);
    if (head.size() >= 4) {
        std::int32_t size = 0;
        std::memcpy(&size, head.data(), 4);
        if (size == 540 || size == 0x1c020000)
            fail(path, "NIfTI-2 files are not supported yet; convert to NIfTI-1 (e.g. with nibabel or c3d)");
    }
    if (head.size() < sizeof(Nifti1Header))
        fail(path, "file is too short for a NIfTI-1 header (" + std::to_string(head.size()) + " of 348 bytes)");
    Nifti1Header h{};
    std::memcpy(&h, head.data(), sizeof h);
    if (h.sizeofHdr != 348) {
        swapHeader(h);
        if (h.sizeofHdr != 348)
            fail(path, "not a NIfTI-1 file (sizeof_hdr is not 348)");
    }
    if (std::memcmp(h.magic, "n+1", 4) != 0 && std::memcmp(h.magic, "ni1", 4) != 0)
        fail(path, "bad NIfTI magic (expected \"n+1\"); the file is not NIfTI-1 or is corrupt");
    if (std::memcmp(h.magic, "ni1", 4) == 0)
        fail(path, "two-file NIfTI (.hdr/.img) is not supported; convert it to a single .nii file");
    if (h.dim[0] < 1 || h.dim[0] > 7)
        fail(path, "dim[0] = " + std::to_string(h.dim[0]) + " is outside 1..7; the header is corrupt");
    glm::ivec3 dims(1);
    for (int a = 0; a < 3; ++a)
        dims[a] = a < h.dim[0] ? h.dim[a + 1] : 1;
    checkedVoxelCount(dims, limits, path.string());
    for (int a = 4; a <= h.dim[0]; ++a)
        if (h.dim[a] != 1)
            fail(path, "the image has " + std::to_string(h.dim[0]) + " dimensions (dim[" + std::to_string(a) +
                           "] = " + std::to_string(h.dim[a]) + "); only 3D scalar volumes are supported");
    ValidatedHeader out;
    int bits = 0;
    if (!niftiType(h.datatype, out.type, bits))
        fail(path, "NIfTI datatype " + std::to_string(h.datatype) +
                       " is not supported (supported: 8/16/32/64-bit integers, float32, float64)");
    if (h.bitpix != bits)
        fail(path, "bitpix " + std::to_string(h.bitpix) + " disagrees with datatype " + std::to_string(h.datatype) +
                       " (" + std::to_string(bits) + " bits); the header is corrupt");
    out.bytesPerVoxel = bits / 8;
    // The upper bound keeps the conversion to an integer defined and voxOffset + dataBytes exact.
    if (!std::isfinite(h.voxOffset) || h.voxOffset < 352.0f || h.voxOffset >= 0x1p62f)
        fail(path, "vox_offset " + std::to_string(h.voxOffset) + " is invalid (must be at least 352 and below 2^62)");
    const auto voxOffset = static_cast<std::uint64_t>(h.voxOffset);
    const std::uint64_t dataBytes = dims.x * std::uint64_t(dims.y) * std::uint64_t(dims.z) * out.bytesPerVoxel;
    const bool gz = endsWith(toLowerAscii(path.string()), ".gz");
    if (!gz && fileSize(path) < voxOffset + dataBytes)
        fail(path, "the file is truncated: the header promises " + std::to_string(dataBytes) +
                       " bytes of voxel data after offset " + std::to_string(voxOffset) + " but the file has " +
                       std::to_string(fileSize(path)) + " bytes");
    if (h.sclSlope != 0.0f && std::isfinite(h.sclSlope) && std::isfinite(h.sclInter)) {
        out.slope = h.sclSlope;
        out.intercept = h.sclInter;
    }

    glm::dvec3 spacing(1.0);
    for (int a = 0; a < 3; ++a)
        spacing[a] = (std::isfinite(h.pixdim[a + 1]) && h.pixdim[a + 1] > 0.0f) ? h.pixdim[a + 1] : 1.0;
    if (h.sformCode > 0) {
        out.grid.voxelToWorld = glm::transpose(glm::dmat4(glm::dvec4(h.srowX[0], h.srowX[1], h.srowX[2], h.srowX[3]),
                                                          glm::dvec4(h.srowY[0], h.srowY[1], h.srowY[2], h.srowY[3]),
                                                          glm::dvec4(h.srowZ[0], h.srowZ[1], h.srowZ[2], h.srowZ[3]),
                                                          glm::dvec4(0, 0, 0, 1)));
    } else if (h.qformCode > 0) {
        out.grid.voxelToWorld = qformMatrix(h, spacing);
    } else {
        out.grid.voxelToWorld = gridMatrix(
            {0, 0, 0}, {glm::dvec3(spacing.x, 0, 0), glm::dvec3(0, spacing.y, 0), glm::dvec3(0, 0, spacing.z)});
    }
    checkMatrix(path, out.grid.voxelToWorld);
    out.grid.dims = dims;

    // Extensions: a 4-byte extender, then (esize, ecode, data) blocks up to vox_offset.
    if (head.size() >= 352 && head[348] != 0 && voxOffset > 352) {
        const std::string all =
            readPrefix(path, static_cast<std::size_t>(std::min<std::uint64_t>(voxOffset, 64u << 20)));
        std::size_t pos = 352;
        while (pos + 8 <= all.size()) {
            std::int32_t esize = 0, ecode = 0;
            std::memcpy(&esize, all.data() + pos, 4);
            std::memcpy(&ecode, all.data() + pos + 4, 4);
            if (esize < 16 || esize % 16 != 0 || pos + static_cast<std::size_t>(esize) > all.size())
                break; // a malformed extension is ignored: the voxel data does not depend on it
            std::string content = all.substr(pos + 8, static_cast<std::size_t>(esize) - 8);
            content.erase(std::find(content.begin(), content.end(), '\0'), content.end());
            out.extensions.push_back({ecode, std::move(content)});
            pos += static_cast<std::size_t>(esize);
        }
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// MetaImage (.mha with the data inline, .mhd with a separate data file)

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

// ---------------------------------------------------------------------------------------------
// NRRD (.nrrd attached, .nhdr detached)

// Lowercase letters in words separated by single spaces, as every NRRD field name is.
bool isNrrdFieldName(const std::string& name)
{
    if (name.empty() || name.front() == ' ' || name.back() == ' ' || name.find("  ") != std::string::npos)
        return false;
    return std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == ' '; });
}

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
        if (lineNo > 500 || line.size() > 8192)
            fail(path, "header is longer than 500 lines or has an over-long line");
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
    if (sizes[0] <= 9)
        fail(path, "the first axis has only " + std::to_string(sizes[0]) +
                       " samples, which VTK's NRRD reader would take as vector components; resave with more than 9 "
                       "samples along x");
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
    if (out.bytesPerVoxel > 1 && fields.count("endian") && toLowerAscii(fields["endian"]) != "little")
        fail(path, "big-endian data is not supported; resave as little endian");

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

    std::uint64_t available = fileSize(path) - std::min(fileSize(path), headerBytes);
    std::string dataFile = fields.count("data file") ? fields["data file"] : fields["datafile"];
    if (!dataFile.empty()) {
        checkDataFileName(path, dataFile);
        const fs::path data = path.parent_path() / dataFile;
        std::error_code ec;
        if (!fs::is_regular_file(data, ec))
            fail(path, "its data file '" + data.string() + "' is missing");
        available = fileSize(data);
    }
    if (encoding == "raw" && available < count * static_cast<std::uint64_t>(out.bytesPerVoxel))
        fail(path, "the voxel data is truncated: " + std::to_string(available) + " of " +
                       std::to_string(count * static_cast<std::uint64_t>(out.bytesPerVoxel)) + " bytes present");
    if (encoding != "raw" && available == 0)
        fail(path, "the compressed voxel data is empty");
    return out;
}

// ---------------------------------------------------------------------------------------------
// VTK XML image data (.vti)

// Reads `count` bytes of appended data from `at`: raw, or base64 skipping white space. Returns
// fewer when the file ends first.
std::string readAppendedBytes(const std::string& text, const fs::path& path, std::uint64_t at, std::size_t count,
                              bool base64)
{
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(at));
    std::string out;
    if (!base64) {
        out.resize(count);
        in.read(out.data(), static_cast<std::streamsize>(count));
        out.resize(static_cast<std::size_t>(in.gcount()));
        return out;
    }
    (void)text;
    static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::uint32_t bits = 0;
    int nbits = 0;
    char c = 0;
    while (out.size() < count && in.get(c)) {
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
            continue;
        const auto v = alphabet.find(c);
        if (v == std::string::npos)
            break; // '=' padding or the end of the section
        bits = (bits << 6) | static_cast<std::uint32_t>(v);
        nbits += 6;
        if (nbits >= 8) {
            nbits -= 8;
            out += static_cast<char>((bits >> nbits) & 0xff);
        }
    }
    return out;
}

// The block header VTK's zlib compressor writes before an array: block count, block size, last
// block size, then each block's compressed size (integers of `wordBytes`). VTK allocates what it
// claims before reading (found by fuzz.volume: a forged header made it allocate 1.2 GB for a
// file of 700 bytes), so every size must fit the voxels and the file.
void checkCompressedBlocks(const fs::path& path, const std::string& text, std::uint64_t at, std::uint64_t wordBytes,
                           bool base64, std::uint64_t expectedBytes)
{
    const auto word = [&](const std::string& bytes, std::size_t i) {
        std::uint64_t v = 0;
        std::memcpy(&v, bytes.data() + i * wordBytes, static_cast<std::size_t>(wordBytes));
        return v;
    };
    const std::string head = readAppendedBytes(text, path, at, static_cast<std::size_t>(3 * wordBytes), base64);
    if (head.size() < 3 * wordBytes)
        fail(path, "the compressed voxel data is truncated (no complete block header)");
    const std::uint64_t blocks = word(head, 0), blockSize = word(head, 1), lastSize = word(head, 2);
    const std::uint64_t fileBytes = fileSize(path);
    if (blocks == 0 || blocks > expectedBytes + 1 || blockSize == 0 || blockSize > expectedBytes + (1u << 16) ||
        lastSize > blockSize)
        fail(path, "the compressed voxel data has an invalid block header (" + std::to_string(blocks) + " blocks of " +
                       std::to_string(blockSize) + " bytes for " + std::to_string(expectedBytes) + " bytes of voxels)");
    if (blocks * wordBytes > fileBytes)
        fail(path, "the compressed voxel data is truncated (the block header lists more blocks than fit the file)");
    const std::string all =
        readAppendedBytes(text, path, at, static_cast<std::size_t>((3 + blocks) * wordBytes), base64);
    if (all.size() < (3 + blocks) * wordBytes)
        fail(path, "the compressed voxel data is truncated (the block header is cut off)");
    for (std::uint64_t b = 0; b < blocks; ++b)
        if (word(all, static_cast<std::size_t>(3 + b)) > fileBytes)
            fail(path, "block " + std::to_string(b) + " of the compressed voxel data claims " +
                           std::to_string(word(all, static_cast<std::size_t>(3 + b))) +
                           " bytes, more than the file holds; the file is corrupt");
}

ValidatedHeader validateVti(const fs::path& path, const LoadLimits& limits)
{
    requireReadableFile(path);
    std::ifstream in(path, std::ios::binary);
    std::string text(static_cast<std::size_t>(std::min<std::uint64_t>(fileSize(path), 1u << 20)), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    const auto appended = text.find("<AppendedData");
    const std::string header = text.substr(0, appended);
    if (header.find("<VTKFile") == std::string::npos || header.find("ImageData") == std::string::npos)
        fail(path, "not a VTK XML image file (no <VTKFile type=\"ImageData\">)");
    // Element depth: VTK's parser recurses per level, so bound it ourselves.
    int depth = 0, maxDepth = 0;
    for (std::size_t i = 0; i + 1 < header.size(); ++i) {
        if (header[i] != '<')
            continue;
        const char next = header[i + 1];
        if (next == '/')
            --depth;
        else if (next != '?' && next != '!') {
            const auto close = header.find('>', i);
            if (close != std::string::npos && header[close - 1] != '/')
                maxDepth = std::max(maxDepth, ++depth);
        }
    }
    if (maxDepth > 32)
        fail(path, "XML elements are nested " + std::to_string(maxDepth) + " levels deep; a VTK image needs 5");
    const auto attribute = [&](const std::string& tag, const std::string& name) -> std::string {
        const auto t = header.find("<" + tag);
        if (t == std::string::npos)
            return {};
        const auto end = header.find('>', t);
        const std::string element = header.substr(t, end - t);
        const auto a = element.find(" " + name + "=\"");
        if (a == std::string::npos)
            return {};
        const auto start = a + name.size() + 3;
        return element.substr(start, element.find('"', start) - start);
    };
    bool ok = false;
    const auto extent = parseNumbers<long long>(attribute("ImageData", "WholeExtent"), ok);
    if (!ok || extent.size() != 6)
        fail(path, "<ImageData> has no valid WholeExtent");
    glm::ivec3 dims;
    for (int a = 0; a < 3; ++a) {
        const long long d = extent[static_cast<std::size_t>(2 * a + 1)] - extent[static_cast<std::size_t>(2 * a)] + 1;
        dims[a] = (d > 0 && d < (1 << 30)) ? static_cast<int>(d) : 0;
    }
    ValidatedHeader out;
    out.grid.dims = dims;
    checkedVoxelCount(dims, limits, path.string());
    const auto spacingV = parseNumbers<double>(attribute("ImageData", "Spacing"), ok);
    const auto originV = parseNumbers<double>(attribute("ImageData", "Origin"), ok);
    const auto directionV = parseNumbers<double>(attribute("ImageData", "Direction"), ok);
    glm::dvec3 spacing(1.0), origin(0.0);
    if (spacingV.size() == 3)
        spacing = {spacingV[0], spacingV[1], spacingV[2]};
    if (originV.size() == 3)
        origin = {originV[0], originV[1], originV[2]};
    if (!(spacing.x > 0 && spacing.y > 0 && spacing.z > 0))
        fail(path, "Spacing must be three positive numbers");
    std::array<glm::dvec3, 3> axes{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
    if (directionV.size() == 9) // row-major direction matrix: columns are the axes
        for (int a = 0; a < 3; ++a)
            axes[static_cast<std::size_t>(a)] = {directionV[static_cast<std::size_t>(a)],
                                                 directionV[static_cast<std::size_t>(3 + a)],
                                                 directionV[static_cast<std::size_t>(6 + a)]};
    // The first voxel sits at origin + extent minimum * spacing along the axes.
    glm::dvec3 first = origin;
    for (int a = 0; a < 3; ++a)
        first += axes[static_cast<std::size_t>(a)] *
                 (spacing[a] * static_cast<double>(extent[static_cast<std::size_t>(2 * a)]));
    for (int a = 0; a < 3; ++a)
        axes[static_cast<std::size_t>(a)] *= spacing[a];
    // VTK images carry no patient-space convention; we take them as RAS, like NIfTI.
    out.grid.voxelToWorld = gridMatrix(first, axes);
    checkMatrix(path, out.grid.voxelToWorld);
    const std::string type = attribute("DataArray", "type");
    if (type.empty())
        fail(path, "no <DataArray> with the voxel values");
    out.type = scalarFromName(type, ok);
    if (!ok)
        fail(path, "DataArray type '" + type + "' is not supported");
    out.bytesPerVoxel = bytesOf(out.type);
    const std::string components = attribute("DataArray", "NumberOfComponents");
    if (!components.empty() && components != "1")
        fail(path, "the voxel array has " + components + " components; only scalar volumes are supported");
    if (attribute("DataArray", "format") == "appended") {
        if (appended == std::string::npos)
            fail(path, "the data is declared as appended but there is no <AppendedData> section");
        const auto offsetV = parseNumbers<long long>(attribute("DataArray", "offset"), ok);
        const auto underscore = text.find('_', appended);
        const std::uint64_t headerSize = attribute("VTKFile", "header_type") == "UInt64" ? 8 : 4;
        if (offsetV.size() != 1 || offsetV[0] < 0 || underscore == std::string::npos)
            fail(path, "appended data offset is invalid");
        const std::uint64_t blockStart = underscore + 1 + static_cast<std::uint64_t>(offsetV[0]);
        if (fileSize(path) < blockStart + headerSize)
            fail(path, "the appended voxel data is truncated (the file ends before the data block)");
        const std::uint64_t expectedBytes = static_cast<std::uint64_t>(dims.x) * dims.y * dims.z * out.bytesPerVoxel;
        // <AppendedData> lies beyond `header`, where attribute() looks.
        const std::string appendedTag = text.substr(appended, text.find('>', appended) - appended);
        const bool base64 = appendedTag.find("encoding=\"base64\"") != std::string::npos;
        if (!attribute("VTKFile", "compressor").empty())
            checkCompressedBlocks(path, text, blockStart, headerSize, base64, expectedBytes);
        if (attribute("VTKFile", "compressor").empty() && appendedTag.find("encoding=\"raw\"") != std::string::npos) {
            std::ifstream data(path, std::ios::binary);
            data.seekg(static_cast<std::streamoff>(blockStart));
            std::uint64_t byteCount = 0;
            data.read(reinterpret_cast<char*>(&byteCount), static_cast<std::streamsize>(headerSize));
            const std::uint64_t expected = static_cast<std::uint64_t>(dims.x) * dims.y * dims.z * out.bytesPerVoxel;
            if (byteCount < expected || fileSize(path) < blockStart + headerSize + expected)
                fail(path, "the appended voxel data is truncated: " +
                               std::to_string(fileSize(path) - std::min(fileSize(path), blockStart + headerSize)) +
                               " of " + std::to_string(expected) + " bytes present");
        }
    }
    return out;
}

} // namespace ves::detail
