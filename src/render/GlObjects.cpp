#include "GlObjects.hpp"

#include <iterator>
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

Texture createLinearTexture3D(GLenum internalFormat, int width, int height, int depth)
{
    Texture t = createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, internalFormat, width, height, depth);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(t.id(), wrap, GL_CLAMP_TO_EDGE);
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

namespace {

// The texture targets a unit may hold for us, with their binding queries.
constexpr GLenum kGuardedTargets[][2] = {{GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D},
                                         {GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D},
                                         {GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BINDING_2D_ARRAY},
                                         {GL_TEXTURE_BUFFER, GL_TEXTURE_BINDING_BUFFER}};

} // namespace

StateGuard::StateGuard()
{
    static_assert(std::size(kGuardedTargets) == kTextureTargets);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_drawFramebuffer);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_readFramebuffer);
    glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vertexArray);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &m_arrayBuffer);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &m_activeTexture);
    for (int unit = 0; unit < kGuardedTextureUnits; ++unit) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        for (int t = 0; t < kTextureTargets; ++t)
            glGetIntegerv(kGuardedTargets[t][1], &m_textures[unit][t]);
    }
    glActiveTexture(static_cast<GLenum>(m_activeTexture));
    glGetIntegerv(GL_VIEWPORT, m_viewport);
    glGetIntegerv(GL_SCISSOR_BOX, m_scissorBox);
    glGetIntegerv(GL_BLEND_SRC_RGB, &m_blendSrcRgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &m_blendDstRgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &m_blendSrcAlpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &m_blendDstAlpha);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &m_blendEquationRgb);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &m_blendEquationAlpha);
    glGetBooleanv(GL_COLOR_WRITEMASK, m_colorMask);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &m_depthMask);
    glGetIntegerv(GL_CULL_FACE_MODE, &m_cullFaceMode);
    glGetIntegerv(GL_FRONT_FACE, &m_frontFace);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &m_unpackAlignment);
    glGetIntegerv(GL_PACK_ALIGNMENT, &m_packAlignment);
    m_depthTest = glIsEnabled(GL_DEPTH_TEST);
    m_cullFace = glIsEnabled(GL_CULL_FACE);
    m_blend = glIsEnabled(GL_BLEND);
    m_scissor = glIsEnabled(GL_SCISSOR_TEST);
    m_stencil = glIsEnabled(GL_STENCIL_TEST);
}

StateGuard::~StateGuard()
{
    // The saved objects may have been deleted meanwhile (a program deleted while current lives
    // on only until another one is used): restoring such a name would raise GL_INVALID_VALUE.
    const auto alive = [](GLint name, GLboolean (*isObject)(GLuint)) {
        const auto n = static_cast<GLuint>(name);
        return n == 0 || isObject(n) ? n : 0u;
    };
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, alive(m_drawFramebuffer, glIsFramebuffer));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, alive(m_readFramebuffer, glIsFramebuffer));
    const auto program = static_cast<GLuint>(m_program);
    glUseProgram(program != 0 && glIsProgram(program) ? program : 0);
    glBindVertexArray(alive(m_vertexArray, glIsVertexArray));
    glBindBuffer(GL_ARRAY_BUFFER, alive(m_arrayBuffer, glIsBuffer));
    for (int unit = 0; unit < kGuardedTextureUnits; ++unit) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        for (int t = 0; t < kTextureTargets; ++t)
            glBindTexture(kGuardedTargets[t][0], alive(m_textures[unit][t], glIsTexture));
    }
    glActiveTexture(static_cast<GLenum>(m_activeTexture));
    glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
    glScissor(m_scissorBox[0], m_scissorBox[1], m_scissorBox[2], m_scissorBox[3]);
    glBlendFuncSeparate(static_cast<GLenum>(m_blendSrcRgb), static_cast<GLenum>(m_blendDstRgb),
                        static_cast<GLenum>(m_blendSrcAlpha), static_cast<GLenum>(m_blendDstAlpha));
    glBlendEquationSeparate(static_cast<GLenum>(m_blendEquationRgb), static_cast<GLenum>(m_blendEquationAlpha));
    glColorMask(m_colorMask[0], m_colorMask[1], m_colorMask[2], m_colorMask[3]);
    glDepthMask(m_depthMask);
    glCullFace(static_cast<GLenum>(m_cullFaceMode));
    glFrontFace(static_cast<GLenum>(m_frontFace));
    glPixelStorei(GL_UNPACK_ALIGNMENT, m_unpackAlignment);
    glPixelStorei(GL_PACK_ALIGNMENT, m_packAlignment);
    const auto set = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
    set(GL_DEPTH_TEST, m_depthTest);
    set(GL_CULL_FACE, m_cullFace);
    set(GL_BLEND, m_blend);
    set(GL_SCISSOR_TEST, m_scissor);
    set(GL_STENCIL_TEST, m_stencil);
}

} // namespace ves::gl
