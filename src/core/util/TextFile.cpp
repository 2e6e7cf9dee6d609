#include "core/util/TextFile.hpp"

#include <fstream>
#include <sstream>

#include "core/Error.hpp"

namespace ves {

std::string readTextFile(const std::filesystem::path& path, const std::string& what, std::uintmax_t maxBytes)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw LoadError(path.string() + ": cannot open the " + what + " (missing or unreadable file)");
    std::error_code ec;
    if (const std::uintmax_t bytes = std::filesystem::file_size(path, ec); !ec && bytes > maxBytes) {
        const auto mib = [](std::uintmax_t b) { return std::to_string((b + (1u << 20) - 1) >> 20); };
        throw LoadError(path.string() + ": is " + mib(bytes) + " MiB; a " + what + " is at most " + mib(maxBytes) +
                        " MiB (is this the right file?)");
    }
    std::ostringstream content;
    content << in.rdbuf();
    return content.str();
}

} // namespace ves
