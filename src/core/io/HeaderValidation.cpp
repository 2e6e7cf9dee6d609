// Header validation: the helpers shared by the per-format checks (HeaderChecks.hpp) and the
// format-independent checks of HeaderValidation.hpp (voxel count, scalar sizes, LPS to RAS).
// The formats themselves: NiftiHeader.cpp, MetaImageHeader.cpp, NrrdHeader.cpp, VtiHeader.cpp.
#include "core/io/HeaderValidation.hpp"
#include "core/io/HeaderChecks.hpp"
#include "core/util/Strings.hpp"

#include <cmath>
#include <fstream>
#include <limits>

namespace ves::detail {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& problem)
{
    throw LoadError(path.string() + ": " + problem);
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
    // Only a printf-style pattern ("slice%03d.raw 1 10 1") and LIST are lists; any other name, one
    // with spaces included ("ct scan.raw", as ITK writes it), is one file.
    if (name.find('%') != std::string::npos || toLowerAscii(name).rfind("list", 0) == 0)
        fail(path,
             "data file '" + name +
                 "' is a file pattern or list; only a single data file is supported (merge the slices into one file)");
}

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

} // namespace ves::detail
