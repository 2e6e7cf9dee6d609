#pragma once
// Errors and warnings reported by the core. Every message names what went wrong, where
// (file, line) and, where there is one, what the user can do about it.
#include <stdexcept>
#include <string>
#include <vector>

namespace ves {

// Thrown by loaders and parsers for input that cannot be used. The current scene is never
// touched by a failed load, so catching this is always safe.
class LoadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Non-fatal problems found while loading (NaN voxels replaced, unknown keys ignored, ...).
struct Diagnostics {
    std::vector<std::string> warnings;
    void warn(std::string message) { warnings.push_back(std::move(message)); }
};

} // namespace ves
