#pragma once
// Helpers shared by the per-format header checks (NiftiHeader.cpp, MetaImageHeader.cpp,
// NrrdHeader.cpp, VtiHeader.cpp); defined in HeaderValidation.cpp. Internal to ves_io.
#include <array>
#include <cstdint>
#include <filesystem>
#include <locale>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/io/HeaderValidation.hpp"

namespace ves::detail {

// Throws LoadError naming the file.
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem);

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

std::uint64_t fileSize(const std::filesystem::path& path);
void requireReadableFile(const std::filesystem::path& path);

// The scalar type of a MetaImage, NRRD or VTK XML type name; ok is false for an unknown name.
ScalarType scalarFromName(const std::string& raw, bool& ok);

// The "key = value" (MetaImage) or "key: value" (NRRD) fields of a text header.
using HeaderFields = std::map<std::string, std::string>;

glm::dmat4 gridMatrix(const glm::dvec3& origin, const std::array<glm::dvec3, 3>& axes);
// Fails unless the matrix is finite and its axes span a volume.
void checkMatrix(const std::filesystem::path& path, const glm::dmat4& m);
// Fails for a data file name that is a file pattern or list.
void checkDataFileName(const std::filesystem::path& path, const std::string& name);

} // namespace ves::detail
