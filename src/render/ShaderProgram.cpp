#include "ShaderProgram.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace ves {

std::string_view shaderResource(std::string_view name);

namespace {

std::mutex& compileCountMutex()
{
    static std::mutex mutex;
    return mutex;
}

std::map<std::string, std::size_t>& compileCounts() // by file name, guarded by compileCountMutex
{
    static std::map<std::string, std::size_t> counts;
    return counts;
}

// The source of a shader file: the embedded copy, or, when the environment names a folder in
// VES_SHADER_DIR, the file of that name there (scripts/mutate-shaders.sh runs the GPU tests on
// mutated copies so, without rebuilding and without touching the source tree). Files read from
// the folder are kept for the life of the process, so the views stay valid.
std::string_view shaderSource(const std::string& name)
{
    const char* dir = std::getenv("VES_SHADER_DIR");
    if (dir == nullptr || *dir == '\0')
        return shaderResource(name);
    static std::mutex mutex;
    static std::map<std::string, std::string> loaded;
    const std::lock_guard lock(mutex);
    const std::filesystem::path path = std::filesystem::path(dir) / name;
    auto it = loaded.find(path.string());
    if (it == loaded.end()) {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            return {};
        std::ostringstream content;
        content << in.rdbuf();
        it = loaded.emplace(path.string(), content.str()).first;
    }
    return it->second;
}

void expand(const std::string& name, std::vector<std::string>& fileNames, std::ostringstream& out, int depth)
{
    if (depth > 16)
        throw std::runtime_error("shader include depth exceeded at " + name);
    const std::string_view source = shaderSource(name);
    if (source.empty())
        throw std::runtime_error("shader file '" + name + "' is not embedded (add it to shaders/CMakeLists)" +
                                 (std::getenv("VES_SHADER_DIR") ? " or missing from VES_SHADER_DIR" : ""));
    const int fileIndex = static_cast<int>(fileNames.size());
    fileNames.push_back(name);
    std::istringstream in{std::string(source)};
    std::string line;
    int lineNo = 0;
    static const std::regex includeLine(R"(^\s*#include\s+"([^"]+)\"\s*$)");
    std::smatch match;
    while (std::getline(in, line)) {
        ++lineNo;
        if (std::regex_match(line, match, includeLine)) {
            expand(match[1].str(), fileNames, out, depth + 1);
            out << "#line " << lineNo + 1 << " " << fileIndex << "\n";
        } else {
            out << line << "\n";
            if (line.rfind("#version", 0) == 0)
                out << "#pragma VES_DEFINES\n#line " << lineNo + 1 << " " << fileIndex << "\n";
        }
    }
}

} // namespace

std::size_t shaderCompileCount(const std::string& file)
{
    const std::lock_guard lock(compileCountMutex());
    const auto it = compileCounts().find(file);
    return it == compileCounts().end() ? 0 : it->second;
}

gl::Shader compileShader(GLenum stage, const std::string& file, const std::vector<std::string>& defines)
{
    {
        const std::lock_guard lock(compileCountMutex());
        ++compileCounts()[file];
    }
    std::vector<std::string> fileNames;
    std::ostringstream expanded;
    expand(file, fileNames, expanded, 0);
    std::string source = expanded.str();
    std::string defineBlock;
    for (const std::string& d : defines)
        defineBlock += "#define " + d + "\n";
    const auto marker = source.find("#pragma VES_DEFINES\n");
    if (marker == std::string::npos)
        throw std::runtime_error("shader " + file + " has no #version line");
    source.replace(marker, std::string("#pragma VES_DEFINES\n").size(), defineBlock);
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok)
        return gl::Shader(shader);
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    // Mesa reports "SOURCE:LINE(COL): error: ..."; name the file instead of the source number.
    std::smatch m;
    std::string where;
    static const std::regex location(R"((\d+):(\d+)\((\d+)\))");
    if (std::regex_search(log, m, location)) {
        const auto index = static_cast<std::size_t>(std::stoi(m[1].str()));
        where = (index < fileNames.size() ? fileNames[index] : file) + ":" + m[2].str() + ": ";
    }
    std::string variant;
    for (const std::string& d : defines)
        variant += (variant.empty() ? "" : " ") + d;
    throw std::runtime_error("shader compile failed in " + where +
                             "(variant: " + (variant.empty() ? "default" : variant) + ")\n" + log);
}

gl::Program linkProgram(std::initializer_list<GLuint> shaders, const std::string& what)
{
    gl::Program program(glCreateProgram());
    for (GLuint s : shaders)
        glAttachShader(program.id(), s);
    glLinkProgram(program.id());
    for (GLuint s : shaders)
        glDetachShader(program.id(), s);
    GLint ok = 0;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program.id(), length, nullptr, log.data());
        throw std::runtime_error("shader link failed for " + what + ":\n" + log);
    }
    return program;
}

GLint requireUniform(GLuint program, const char* name, const std::string& what)
{
    const GLint location = glGetUniformLocation(program, name);
    if (location < 0)
        throw std::runtime_error(what + " has no active uniform '" + name + "'");
    return location;
}

gl::Program buildComputeProgram(const std::string& computeFile, const std::vector<std::string>& defines)
{
    const gl::Shader cs = compileShader(GL_COMPUTE_SHADER, computeFile, defines);
    return linkProgram({cs.id()}, computeFile);
}

gl::Program buildProgram(const std::string& vertexFile, const std::string& fragmentFile,
                         const std::vector<std::string>& fragmentDefines)
{
    const gl::Shader vs = compileShader(GL_VERTEX_SHADER, vertexFile, {});
    const gl::Shader fs = compileShader(GL_FRAGMENT_SHADER, fragmentFile, fragmentDefines);
    return linkProgram({vs.id(), fs.id()}, vertexFile + " + " + fragmentFile);
}

} // namespace ves
