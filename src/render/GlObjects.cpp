#include "GlObjects.hpp"

#include <stdexcept>

namespace ves::gl {

Texture createTexture(GLenum target)
{
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return Texture(id);
}

Texture createNearestTexture3D(GLenum internalFormat, int width, int height, int depth)
{
    Texture t = createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, internalFormat, width, height, depth);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
}

Framebuffer createFramebuffer()
{
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return Framebuffer(id);
}

Buffer createBuffer()
{
    GLuint id = 0;
    glCreateBuffers(1, &id);
    return Buffer(id);
}

VertexArray createVertexArray()
{
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return VertexArray(id);
}

void requireGl45(const std::string& who)
{
    // epoxy_gl_version() reads GL_VERSION, which every context version has.
    const int version = epoxy_gl_version();
    if (epoxy_is_desktop_gl() && version >= 45)
        return;
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    throw std::runtime_error(who + " needs OpenGL 4.5, but this context offers " +
                             std::string(epoxy_is_desktop_gl() ? "OpenGL " : "OpenGL ES ") +
                             std::to_string(version / 10) + "." + std::to_string(version % 10) + " (" +
                             (renderer ? renderer : "unknown renderer") +
                             "); update the graphics driver (Mesa 20 or later) or use a GPU with OpenGL 4.5");
}

void checkGlError(const std::string& what)
{
    GLenum error = glGetError();
    if (error == GL_NO_ERROR)
        return;
    while (glGetError() != GL_NO_ERROR) {
    }
    if (error == GL_OUT_OF_MEMORY)
        throw std::runtime_error(
            what +
            ": the GPU is out of memory (GL_OUT_OF_MEMORY); render a smaller image, load a smaller volume or lower the "
            "GPU memory budget");
    throw std::runtime_error(what + ": OpenGL error 0x" + [&] {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04x", error);
        return std::string(buf);
    }());
}

StateGuard::StateGuard()
{
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_framebuffer);
    glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vertexArray);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &m_activeTexture);
    glGetIntegerv(GL_VIEWPORT, m_viewport);
    glGetIntegerv(GL_CULL_FACE_MODE, &m_cullFaceMode);
    m_depthTest = glIsEnabled(GL_DEPTH_TEST);
    m_cullFace = glIsEnabled(GL_CULL_FACE);
    m_blend = glIsEnabled(GL_BLEND);
    m_scissor = glIsEnabled(GL_SCISSOR_TEST);
}

StateGuard::~StateGuard()
{
    // The saved objects may have been deleted meanwhile (a program deleted while current lives
    // on only until another one is used): restoring such a name would raise GL_INVALID_VALUE.
    const auto framebuffer = static_cast<GLuint>(m_framebuffer);
    const auto program = static_cast<GLuint>(m_program);
    const auto vertexArray = static_cast<GLuint>(m_vertexArray);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer == 0 || glIsFramebuffer(framebuffer) ? framebuffer : 0);
    glUseProgram(program != 0 && glIsProgram(program) ? program : 0);
    glBindVertexArray(vertexArray == 0 || glIsVertexArray(vertexArray) ? vertexArray : 0);
    glActiveTexture(static_cast<GLenum>(m_activeTexture));
    glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
    glCullFace(static_cast<GLenum>(m_cullFaceMode));
    const auto set = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
    set(GL_DEPTH_TEST, m_depthTest);
    set(GL_CULL_FACE, m_cullFace);
    set(GL_BLEND, m_blend);
    set(GL_SCISSOR_TEST, m_scissor);
}

} // namespace ves::gl
