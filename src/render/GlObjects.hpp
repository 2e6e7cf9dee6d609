#pragma once
// Move-only RAII owners of OpenGL object names. They need a current context when created and
// destroyed; the renderer never creates one itself.
#include <string>
#include <utility>

#include <epoxy/gl.h>

namespace ves::gl {

template <void (*Delete)(GLuint)> class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : m_id(id) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}
    Handle& operator=(Handle&& other) noexcept
    {
        if (this != &other) {
            reset();
            m_id = std::exchange(other.m_id, 0);
        }
        return *this;
    }
    ~Handle() { reset(); }
    void reset()
    {
        if (m_id)
            Delete(m_id);
        m_id = 0;
    }
    GLuint id() const { return m_id; }
    explicit operator bool() const { return m_id != 0; }

private:
    GLuint m_id = 0;
};

inline void deleteTexture(GLuint id)
{
    glDeleteTextures(1, &id);
}
inline void deleteFramebuffer(GLuint id)
{
    glDeleteFramebuffers(1, &id);
}
inline void deleteBuffer(GLuint id)
{
    glDeleteBuffers(1, &id);
}
inline void deleteVertexArray(GLuint id)
{
    glDeleteVertexArrays(1, &id);
}
inline void deleteProgram(GLuint id)
{
    glDeleteProgram(id);
}

using Texture = Handle<deleteTexture>;
using Framebuffer = Handle<deleteFramebuffer>;
using Buffer = Handle<deleteBuffer>;
using VertexArray = Handle<deleteVertexArray>;
using Program = Handle<deleteProgram>;

Texture createTexture(GLenum target);
// A 3D texture of one level with nearest filtering: per-voxel or per-block lookup tables
// (labels, occupancy, importance bounds) that must never be interpolated.
Texture createNearestTexture3D(GLenum internalFormat, int width, int height, int depth);
Framebuffer createFramebuffer();
Buffer createBuffer();
VertexArray createVertexArray();

// Throws std::runtime_error naming `what` when glGetError reports anything (GL_OUT_OF_MEMORY
// gets a message of its own).
void checkGlError(const std::string& what);

// Throws std::runtime_error naming the context's version and renderer when the current context
// is not OpenGL 4.5 or later (direct state access and compute shaders are used throughout);
// without it, the first GL 4.5 call would abort the process inside libepoxy.
void requireGl45(const std::string& who);

// Saves the GL state the renderer touches and restores it on destruction (Qt shares the context).
class StateGuard {
public:
    StateGuard();
    ~StateGuard();
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;

private:
    GLint m_framebuffer = 0, m_program = 0, m_vertexArray = 0, m_activeTexture = 0;
    GLint m_viewport[4]{};
    GLboolean m_depthTest = GL_FALSE, m_cullFace = GL_FALSE, m_blend = GL_FALSE, m_scissor = GL_FALSE;
    GLint m_cullFaceMode = GL_BACK;
};

} // namespace ves::gl
