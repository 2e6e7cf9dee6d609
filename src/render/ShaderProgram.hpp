#pragma once
// GLSL programs from the files in shaders/ (embedded at build time). `#include "file"` lines are
// expanded with `#line` directives, so a compile error is reported with the file and line it is in,
// together with the variant's defines. Each stage gets only the defines given to it: none of the
// vertex shaders reads one, so one compiled vertex stage can serve every variant of a program.
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include "GlObjects.hpp"

namespace ves {

// Compiles one stage from `file` with `defines` ("NAME" or "NAME VALUE") put after its #version
// line. Throws std::runtime_error with the variant, file and line of the first error.
gl::Shader compileShader(GLenum stage, const std::string& file, const std::vector<std::string>& defines);

// Links the compiled stages into a program and detaches them again (each stays owned by its
// gl::Shader, which may go on serving other programs). Throws std::runtime_error with the log.
gl::Program linkProgram(std::initializer_list<GLuint> shaders, const std::string& what);

// Compiles and links a vertex + fragment program; `fragmentDefines` go to the fragment stage only.
gl::Program buildProgram(const std::string& vertexFile, const std::string& fragmentFile,
                         const std::vector<std::string>& fragmentDefines = {});

// A compute program (GL 4.3) from one file, same include and error handling.
gl::Program buildComputeProgram(const std::string& computeFile, const std::vector<std::string>& defines);

// The location of the uniform `name` of `program`; throws std::runtime_error naming it and `what`
// when the program has no active uniform of that name (misspelt, or not read by the GLSL).
GLint requireUniform(GLuint program, const char* name, const std::string& what);

// How many times this process has compiled `file` as a stage (the GPU tests check that the ray
// caster's vertex stage is compiled once per renderer, not once per variant).
std::size_t shaderCompileCount(const std::string& file);

} // namespace ves
