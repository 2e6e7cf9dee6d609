#pragma once
// GLSL programs from the files in shaders/ (embedded at build time). `#include "file"` lines are
// expanded with `#line` directives, so a compile error is reported with the file and line it is in,
// together with the variant's defines.
#include <string>
#include <vector>

#include "GlObjects.hpp"

namespace ves {

// Compiles and links a vertex + fragment program with `defines` ("NAME" or "NAME VALUE") put
// first. Throws std::runtime_error with the variant, file and line of the first error.
gl::Program buildProgram(const std::string& vertexFile, const std::string& fragmentFile,
                         const std::vector<std::string>& defines);

// A compute program (GL 4.3) from one file, same include and error handling.
gl::Program buildComputeProgram(const std::string& computeFile, const std::vector<std::string>& defines);

} // namespace ves
