// NIfTI header check (NIfTI-1 and NIfTI-2; single-file .nii / .nii.gz and two-file .hdr / .img):
// the binary header in either byte order, data type, sform / qform matrix, where the voxels are,
// file size and header extensions.
#include "core/io/HeaderChecks.hpp"
#include "core/util/Strings.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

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

// The fields we use, read from a NIfTI-1 (348-byte) or NIfTI-2 (540-byte) header in either byte
// order; offsets from the two standards' header layouts.
struct NiftiFields {
    int version = 1;
    bool bigEndian = false;
    bool twoFile = false; // magic "ni1" / "ni2": the voxels are in a separate .img file
    std::int64_t dim[8] = {};
    double pixdim[8] = {};
    int datatype = 0, bitpix = 0, intentCode = 0;
    double voxOffset = 0.0, sclSlope = 0.0, sclInter = 0.0;
    int qformCode = 0, sformCode = 0;
    double quatern[3] = {}, qoffset[3] = {};
    double srow[3][4] = {};
    std::size_t headerBytes = 348;
};

class HeaderBytes {
public:
    HeaderBytes(const std::string& bytes, bool swap) : m_bytes(bytes), m_swap(swap) {}
    template <typename T> T get(std::size_t offset) const
    {
        T value{};
        char raw[sizeof(T)];
        std::memcpy(raw, m_bytes.data() + offset, sizeof(T));
        if (m_swap)
            std::reverse(raw, raw + sizeof(T));
        std::memcpy(&value, raw, sizeof(T));
        return value;
    }

private:
    const std::string& m_bytes;
    bool m_swap;
};

bool hostIsLittleEndian()
{
    const std::uint16_t one = 1;
    unsigned char first = 0;
    std::memcpy(&first, &one, 1);
    return first == 1;
}

NiftiFields parseHeader(const fs::path& path, const std::string& head)
{
    if (head.size() < 4)
        fail(path, "file is too short for a NIfTI header (" + std::to_string(head.size()) + " of 348 bytes)");
    std::int32_t size = 0;
    std::memcpy(&size, head.data(), 4);
    NiftiFields f;
    bool swap = false;
    if (size == 348 || size == 0x5c010000) {
        f.version = 1;
        swap = size != 348;
    } else if (size == 540 || size == 0x1c020000) {
        f.version = 2;
        swap = size != 540;
        f.headerBytes = 540;
    } else {
        fail(path, "not a NIfTI file (sizeof_hdr is " + std::to_string(size) + ", not 348 or 540)");
    }
    f.bigEndian = hostIsLittleEndian() == swap;
    if (head.size() < f.headerBytes)
        fail(path, "file is too short for a NIfTI-" + std::to_string(f.version) + " header (" +
                       std::to_string(head.size()) + " of " + std::to_string(f.headerBytes) + " bytes)");
    const HeaderBytes h(head, swap);
    std::string magic;
    if (f.version == 1) {
        magic = head.substr(344, 4);
        for (int i = 0; i < 8; ++i) {
            f.dim[i] = h.get<std::int16_t>(40 + 2 * static_cast<std::size_t>(i));
            f.pixdim[i] = h.get<float>(76 + 4 * static_cast<std::size_t>(i));
        }
        f.intentCode = h.get<std::int16_t>(68);
        f.datatype = h.get<std::int16_t>(70);
        f.bitpix = h.get<std::int16_t>(72);
        f.voxOffset = h.get<float>(108);
        f.sclSlope = h.get<float>(112);
        f.sclInter = h.get<float>(116);
        f.qformCode = h.get<std::int16_t>(252);
        f.sformCode = h.get<std::int16_t>(254);
        for (int i = 0; i < 3; ++i) {
            f.quatern[i] = h.get<float>(256 + 4 * static_cast<std::size_t>(i));
            f.qoffset[i] = h.get<float>(268 + 4 * static_cast<std::size_t>(i));
            for (int c = 0; c < 4; ++c)
                f.srow[i][c] = h.get<float>(280 + 16 * static_cast<std::size_t>(i) + 4 * static_cast<std::size_t>(c));
        }
        if (magic == std::string("ni1\0", 4))
            f.twoFile = true;
        else if (magic != std::string("n+1\0", 4)) {
            if (magic == std::string(4, '\0'))
                fail(path, "an Analyze 7.5 header (no NIfTI magic), which has no reliable orientation; convert it "
                           "to NIfTI (e.g. with nibabel or FSL's fslchfiletype) and open that");
            fail(path, "bad NIfTI magic (expected \"n+1\" or \"ni1\"); the file is not NIfTI-1 or is corrupt");
        }
    } else {
        magic = head.substr(4, 8);
        f.datatype = h.get<std::int16_t>(12);
        f.intentCode = h.get<std::int32_t>(504);
        f.bitpix = h.get<std::int16_t>(14);
        for (int i = 0; i < 8; ++i) {
            f.dim[i] = h.get<std::int64_t>(16 + 8 * static_cast<std::size_t>(i));
            f.pixdim[i] = h.get<double>(104 + 8 * static_cast<std::size_t>(i));
        }
        f.voxOffset = static_cast<double>(h.get<std::int64_t>(168));
        f.sclSlope = h.get<double>(176);
        f.sclInter = h.get<double>(184);
        f.qformCode = h.get<std::int32_t>(344);
        f.sformCode = h.get<std::int32_t>(348);
        for (int i = 0; i < 3; ++i) {
            f.quatern[i] = h.get<double>(352 + 8 * static_cast<std::size_t>(i));
            f.qoffset[i] = h.get<double>(376 + 8 * static_cast<std::size_t>(i));
            for (int c = 0; c < 4; ++c)
                f.srow[i][c] = h.get<double>(400 + 32 * static_cast<std::size_t>(i) + 8 * static_cast<std::size_t>(c));
        }
        if (magic.compare(0, 4, std::string("ni2\0", 4)) == 0)
            f.twoFile = true;
        else if (magic.compare(0, 4, std::string("n+2\0", 4)) != 0)
            fail(path, "bad NIfTI-2 magic (expected \"n+2\" or \"ni2\"); the file is corrupt");
    }
    return f;
}

// The qform rotation from its quaternion (NIfTI standard, nifti1_io quatern_to_mat44).
glm::dmat4 qformMatrix(const NiftiFields& h, const glm::dvec3& spacing)
{
    double b = h.quatern[0], c = h.quatern[1], d = h.quatern[2];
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
    const double qfac = h.pixdim[0] < 0.0 ? -1.0 : 1.0;
    const glm::dmat3 r(glm::dvec3(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)),
                       glm::dvec3(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)),
                       glm::dvec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b));
    return gridMatrix({h.qoffset[0], h.qoffset[1], h.qoffset[2]},
                      {r[0] * spacing.x, r[1] * spacing.y, r[2] * (spacing.z * qfac)});
}

bool isGzipFile(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    unsigned char magic[2] = {0, 0};
    in.read(reinterpret_cast<char*>(magic), 2);
    return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

// The .img beside a two-file NIfTI's .hdr (".hdr.gz" pairs with ".img.gz" or ".img").
fs::path imageFileOf(const fs::path& header)
{
    std::string name = header.filename().string();
    const std::string lower = toLowerAscii(name);
    const bool gz = endsWith(lower, ".gz");
    const std::string stem = name.substr(0, name.size() - (gz ? 7 : 4));
    for (const std::string& ext :
         gz ? std::vector<std::string>{".img.gz", ".img"} : std::vector<std::string>{".img", ".img.gz"}) {
        std::error_code ec;
        const fs::path candidate = header.parent_path() / (stem + ext);
        if (fs::is_regular_file(candidate, ec))
            return candidate;
    }
    return header.parent_path() / (stem + ".img");
}

} // namespace

fs::path niftiHeaderFileOf(const fs::path& path)
{
    const std::string lower = toLowerAscii(path.filename().string());
    if (!endsWith(lower, ".img") && !endsWith(lower, ".img.gz"))
        return path;
    const std::string name = path.filename().string();
    const bool gz = endsWith(lower, ".gz");
    const std::string stem = name.substr(0, name.size() - (gz ? 7 : 4));
    for (const char* ext : {".hdr", ".hdr.gz"}) {
        std::error_code ec;
        const fs::path candidate = path.parent_path() / (stem + ext);
        if (fs::is_regular_file(candidate, ec))
            return candidate;
    }
    fail(path, "the image file of a two-file NIfTI (.hdr/.img) pair, but its header " + stem +
                   ".hdr is not beside it; open the .hdr file with its .img next to it");
}

ValidatedHeader validateNifti(const fs::path& givenPath, const LoadLimits& limits)
{
    const fs::path path = niftiHeaderFileOf(givenPath);
    requireReadableFile(path);
    const std::string head = readPrefix(path, 540 + 4);
    const NiftiFields h = parseHeader(path, head);
    const std::string version = "NIfTI-" + std::to_string(h.version);
    if (h.dim[0] < 1 || h.dim[0] > 7)
        fail(path, "dim[0] = " + std::to_string(h.dim[0]) + " is outside 1..7; the header is corrupt");
    // CIFTI-2 (intent codes 3000-3099) stores surface and connectivity data in a NIfTI-2 shell.
    if (h.intentCode >= 3000 && h.intentCode < 3100)
        fail(path, "a CIFTI-2 file (intent code " + std::to_string(h.intentCode) +
                       ": brain surface or connectivity data, not a volume image); open a NIfTI volume instead");
    glm::ivec3 dims(1);
    for (int a = 0; a < 3; ++a) {
        const std::int64_t d = a < h.dim[0] ? h.dim[a + 1] : 1;
        if (d <= 0 || d > (1 << 30))
            fail(path, "dim[" + std::to_string(a + 1) + "] = " + std::to_string(d) +
                           ": the sizes are not all positive; the header is corrupt");
        dims[a] = static_cast<int>(d);
    }
    checkedVoxelCount(dims, limits, path.string());
    ValidatedHeader out;
    // A 4D (or higher) image: its first 3D volume, with a word.
    std::int64_t volumes = 1;
    for (int a = 4; a <= h.dim[0]; ++a) {
        if (h.dim[a] < 1)
            fail(path,
                 "dim[" + std::to_string(a) + "] = " + std::to_string(h.dim[a]) + " is invalid; the header is corrupt");
        if (volumes > (std::int64_t(1) << 40) / h.dim[a])
            fail(path, "dim[" + std::to_string(a) + "] = " + std::to_string(h.dim[a]) +
                           " is too large; the header is corrupt");
        volumes *= h.dim[a];
    }
    if (volumes > 1 && dims == glm::ivec3(1))
        fail(path, "holds no 3D image: its spatial size is 1 x 1 x 1, with " + std::to_string(volumes) +
                       " values along its other dimensions (a table or a signal, not a volume)");
    if (volumes > 1)
        out.warnings.push_back(path.string() + ": the image holds " + std::to_string(volumes) +
                               " volumes (a 4D series); showing the first");
    int bits = 0;
    if (!niftiType(h.datatype, out.type, bits))
        fail(path, "NIfTI datatype " + std::to_string(h.datatype) +
                       " is not supported (supported: 8/16/32/64-bit integers, float32, float64)");
    if (h.bitpix != bits)
        fail(path, "bitpix " + std::to_string(h.bitpix) + " disagrees with datatype " + std::to_string(h.datatype) +
                       " (" + std::to_string(bits) + " bits); the header is corrupt");
    out.bytesPerVoxel = bits / 8;
    // The upper bound keeps the conversion to an integer defined and voxOffset + dataBytes exact.
    const double minOffset = h.twoFile ? 0.0 : static_cast<double>(h.headerBytes + 4);
    if (!std::isfinite(h.voxOffset) || h.voxOffset < minOffset || h.voxOffset >= 0x1p62)
        fail(path, "vox_offset " + std::to_string(h.voxOffset) + " is invalid (must be at least " +
                       std::to_string(static_cast<int>(minOffset)) + " and below 2^62)");
    const auto voxOffset = static_cast<std::uint64_t>(h.voxOffset);
    const std::uint64_t dataBytes = dims.x * std::uint64_t(dims.y) * std::uint64_t(dims.z) * out.bytesPerVoxel;
    VoxelLayout& layout = out.layout.emplace();
    layout.file = h.twoFile ? imageFileOf(path) : path;
    if (h.twoFile) {
        std::error_code ec;
        if (!fs::is_regular_file(layout.file, ec))
            fail(path, "the header of a two-file NIfTI (.hdr/.img) pair, but its image file " +
                           layout.file.filename().string() + " is missing; keep the .img beside the .hdr");
    }
    layout.compressed = isGzipFile(layout.file);
    layout.streamSkip = voxOffset;
    layout.bigEndian = h.bigEndian;
    if (!layout.compressed && fileSize(layout.file) < voxOffset + dataBytes)
        fail(path, "the file is truncated: the header promises " + std::to_string(dataBytes) +
                       " bytes of voxel data after offset " + std::to_string(voxOffset) + " but " +
                       (h.twoFile ? layout.file.filename().string() + " has " : std::string("the file has ")) +
                       std::to_string(fileSize(layout.file)) + " bytes");
    if (h.sclSlope != 0.0 && std::isfinite(h.sclSlope) && std::isfinite(h.sclInter)) {
        out.slope = h.sclSlope;
        out.intercept = h.sclInter;
    }

    glm::dvec3 spacing(1.0);
    for (int a = 0; a < 3; ++a)
        spacing[a] = (std::isfinite(h.pixdim[a + 1]) && h.pixdim[a + 1] > 0.0) ? h.pixdim[a + 1] : 1.0;
    if (h.sformCode > 0) {
        out.grid.voxelToWorld = glm::transpose(
            glm::dmat4(glm::dvec4(h.srow[0][0], h.srow[0][1], h.srow[0][2], h.srow[0][3]),
                       glm::dvec4(h.srow[1][0], h.srow[1][1], h.srow[1][2], h.srow[1][3]),
                       glm::dvec4(h.srow[2][0], h.srow[2][1], h.srow[2][2], h.srow[2][3]), glm::dvec4(0, 0, 0, 1)));
    } else if (h.qformCode > 0) {
        out.grid.voxelToWorld = qformMatrix(h, spacing);
    } else {
        out.grid.voxelToWorld = gridMatrix(
            {0, 0, 0}, {glm::dvec3(spacing.x, 0, 0), glm::dvec3(0, spacing.y, 0), glm::dvec3(0, 0, spacing.z)});
        out.warnings.push_back(path.string() +
                               ": the header gives no orientation (qform and sform codes are 0), so "
                               "left and right are unknown; it is shown with its voxel axes taken as right, anterior "
                               "and superior");
    }
    checkMatrix(path, out.grid.voxelToWorld);
    out.grid.dims = dims;

    // Extensions (single-file NIfTI-1): a 4-byte extender, then (esize, ecode, data) blocks up to
    // vox_offset.
    if (h.version == 1 && !h.twoFile && head.size() >= 352 && head[348] != 0 && voxOffset > 352) {
        const std::string all =
            readPrefix(path, static_cast<std::size_t>(std::min<std::uint64_t>(voxOffset, 64u << 20)));
        const HeaderBytes bytes(all, h.bigEndian == hostIsLittleEndian());
        std::size_t pos = 352;
        while (pos + 8 <= all.size()) {
            const auto esize = bytes.get<std::int32_t>(pos);
            const auto ecode = bytes.get<std::int32_t>(pos + 4);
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
