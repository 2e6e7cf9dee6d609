#include "render/ShapeRenderer.hpp"

#include <cmath>
#include <cstddef>

#include "render/ShaderProgram.hpp"

namespace ves {

namespace {

// Per instance, as shaders/labels/shape.vert reads it: segment p0, p1 (px), radius (px), RGBA.
struct ShapeInstance {
    float segment[4];
    float radius;
    float color[4];
};

} // namespace

std::vector<Capsule> ringCapsules(glm::vec2 centrePx, float radiusPx, float widthPx, const glm::vec4& color)
{
    // Chords short enough (about 4 px) that the polygon reads as a circle.
    const int n = std::clamp(static_cast<int>(std::ceil(2.0 * 3.14159265 * radiusPx / 4.0)), 12, 720);
    std::vector<Capsule> out;
    for (int i = 0; i < n; ++i) {
        const double a0 = 2.0 * 3.14159265358979 * i / n, a1 = 2.0 * 3.14159265358979 * (i + 1) / n;
        out.push_back({centrePx + radiusPx * glm::vec2(std::cos(a0), std::sin(a0)),
                       centrePx + radiusPx * glm::vec2(std::cos(a1), std::sin(a1)), 0.5f * widthPx, color});
    }
    return out;
}

void beginOverlayPass(const RenderTarget& target)
{
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST); // a host painting with QPainter may leave it on
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // premultiplied colours
}

ShapeRenderer::ShapeRenderer()
{
    gl::requireGl45("The overlay renderer");
    m_program = buildProgram("labels/shape.vert", "labels/shape.frag", {});
    m_buffer = gl::createBuffer();
    m_vao = gl::createVertexArray();
    const GLuint vao = m_vao.id();
    glVertexArrayVertexBuffer(vao, 0, m_buffer.id(), 0, sizeof(ShapeInstance));
    glVertexArrayBindingDivisor(vao, 0, 1);
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 4, GL_FLOAT, GL_FALSE, offsetof(ShapeInstance, segment));
    glEnableVertexArrayAttrib(vao, 1);
    glVertexArrayAttribFormat(vao, 1, 1, GL_FLOAT, GL_FALSE, offsetof(ShapeInstance, radius));
    glEnableVertexArrayAttrib(vao, 2);
    glVertexArrayAttribFormat(vao, 2, 4, GL_FLOAT, GL_FALSE, offsetof(ShapeInstance, color));
    for (GLuint a = 0; a < 3; ++a)
        glVertexArrayAttribBinding(vao, a, 0);
    gl::checkGlError("creating the shape renderer");
}

void ShapeRenderer::upload(const std::vector<Capsule>& capsules)
{
    std::vector<ShapeInstance> instances;
    instances.reserve(capsules.size());
    for (const Capsule& c : capsules)
        instances.push_back(
            {{c.p0Px.x, c.p0Px.y, c.p1Px.x, c.p1Px.y}, c.radiusPx, {c.color.r, c.color.g, c.color.b, c.color.a}});
    glNamedBufferData(m_buffer.id(), static_cast<GLsizeiptr>(instances.size() * sizeof(ShapeInstance)),
                      instances.data(), GL_STREAM_DRAW);
}

void ShapeRenderer::drawRange(std::size_t first, std::size_t count, glm::vec2 targetSizePx)
{
    if (count == 0)
        return;
    const GLuint p = m_program.id();
    glUseProgram(p);
    glProgramUniform2f(p, glGetUniformLocation(p, "u_targetSizePx"), targetSizePx.x, targetSizePx.y);
    glBindVertexArray(m_vao.id());
    glDrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count), static_cast<GLuint>(first));
}

void ShapeRenderer::draw(const std::vector<Capsule>& capsules, const RenderTarget& target)
{
    if (capsules.empty() || target.width <= 0 || target.height <= 0)
        return;
    gl::StateGuard guard;
    beginOverlayPass(target);
    upload(capsules);
    drawRange(0, capsules.size(), {static_cast<float>(target.width), static_cast<float>(target.height)});
    glBlendFunc(GL_ONE, GL_ZERO);
    gl::checkGlError("drawing overlay shapes");
}

} // namespace ves
