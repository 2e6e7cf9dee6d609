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
inline void deleteShader(GLuint id)
{
    glDeleteShader(id);
}

using Texture = Handle<deleteTexture>;
using Framebuffer = Handle<deleteFramebuffer>;
using Buffer = Handle<deleteBuffer>;
using VertexArray = Handle<deleteVertexArray>;
using Program = Handle<deleteProgram>;
using Shader = Handle<deleteShader>; // one compiled stage, attachable to several programs

Texture createTexture(GLenum target);
// A 3D texture of one level with nearest filtering: per-voxel or per-block lookup tables
// (labels, occupancy, importance bounds) that must never be interpolated.
Texture createNearestTexture3D(GLenum internalFormat, int width, int height, int depth);
// Trilinear filtering, clamped to the edge: what the CT and its gradient are sampled with.
Texture createLinearTexture3D(GLenum internalFormat, int width, int height, int depth);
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

// Saves the GL state our renderers touch and restores it on destruction: Qt shares the context
// with its own painting, so nothing we set may leak out. The list follows Dear ImGui's OpenGL 3
// backend (its backup list is the specification) plus what we use beyond it: framebuffers (draw
// and read), program, vertex array and array buffer, the active unit and the textures bound on
// units 0..kGuardedTextureUnits-1 (2D, 3D, 2D array, buffer), viewport and scissor box, blend
// (enable, functions, equations), colour and depth masks, depth, cull (face, winding), stencil and
// scissor tests, and the pixel pack and unpack alignments.
inline constexpr int kGuardedTextureUnits = 11;

class StateGuard {
public:
    StateGuard();
    ~StateGuard();
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;

private:
    static constexpr int kTextureTargets = 4;
    GLint m_drawFramebuffer = 0, m_readFramebuffer = 0, m_program = 0, m_vertexArray = 0, m_arrayBuffer = 0;
    GLint m_activeTexture = 0;
    GLint m_textures[kGuardedTextureUnits][kTextureTargets]{};
    GLint m_viewport[4]{}, m_scissorBox[4]{};
    GLint m_blendSrcRgb = 0, m_blendDstRgb = 0, m_blendSrcAlpha = 0, m_blendDstAlpha = 0;
    GLint m_blendEquationRgb = 0, m_blendEquationAlpha = 0;
    GLboolean m_colorMask[4]{GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE}, m_depthMask = GL_TRUE;
    GLboolean m_depthTest = GL_FALSE, m_cullFace = GL_FALSE, m_blend = GL_FALSE, m_scissor = GL_FALSE;
    GLboolean m_stencil = GL_FALSE;
    GLint m_cullFaceMode = GL_BACK, m_frontFace = GL_CCW;
    GLint m_unpackAlignment = 4, m_packAlignment = 4;
};

} // namespace ves::gl
