#pragma once
// Reading a whole description file (anatomy XML, session and TF JSON) with the checks every such
// reader needs: a clear message when it cannot be opened, and a size limit checked before reading,
// so a wrong or hostile file cannot exhaust memory in the parser.
#include <cstdint>
#include <filesystem>
#include <string>

namespace ves {

// Returns the file's bytes. Throws LoadError "PATH: cannot open the WHAT (missing or unreadable
// file)" or "PATH: is N MiB; a WHAT is at most M MiB" when larger than maxBytes.
std::string readTextFile(const std::filesystem::path& path, const std::string& what, std::uintmax_t maxBytes);

} // namespace ves
