// NIfTI-1 header check (single-file .nii and .nii.gz): the binary header, byte order, data type,
// sform / qform matrix, file size and header extensions.
#include "core/io/HeaderChecks.hpp"
#include "core/util/Strings.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <zlib.h>

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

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

} // namespace ves::detail
