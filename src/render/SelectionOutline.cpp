#include "render/SelectionOutline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "render/ShaderProgram.hpp"
#include "render/ShapeRenderer.hpp"

namespace ves {

SelectionOutline::SelectionOutline()
{
    gl::requireGl45("The selection outline");
    m_program = buildProgram("fullscreen.vert", "outline/selection.frag", {});
    m_vao = gl::createVertexArray();
    gl::checkGlError("creating the selection outline");
}

int SelectionOutline::draw(const IdMap& map, int segment, const RenderTarget& target, float widthPx,
                           const glm::vec3& color)
{
    if (segment < 1 || map.width <= 0 || map.height <= 0 || target.width <= 0 || target.height <= 0)
        return 0;
    // The structure's mask and its bounding box in GL pixels (rows bottom first, as the texture
    // wants them; the map's rows are top first).
    std::vector<std::uint8_t> mask(map.segment.size(), 0);
    int count = 0;
    glm::ivec2 lo(map.width, map.height), hi(-1, -1);
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(map.height - 1 - y) * static_cast<std::size_t>(map.width) +
                                  static_cast<std::size_t>(x);
            if (map.segment[i] != static_cast<std::uint32_t>(segment) || map.depthMm[i] < 0.0f)
                continue;
            mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(x)] = 1;
            ++count;
            lo = glm::min(lo, glm::ivec2(x, y));
            hi = glm::max(hi, glm::ivec2(x, y));
        }
    if (count == 0)
        return 0;
    if (!m_mask || m_maskWidth != map.width || m_maskHeight != map.height) {
        m_mask = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_mask.id(), 1, GL_R8UI, map.width, map.height);
        glTextureParameteri(m_mask.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(m_mask.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        m_maskWidth = map.width;
        m_maskHeight = map.height;
    }
    const gl::StateGuard guard;
    // What the guard does not keep: the unpack alignment and the scissor box (a host may use them).
    GLint alignment = 4, scissorBox[4]{};
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_SCISSOR_BOX, scissorBox);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(m_mask.id(), 0, 0, 0, map.width, map.height, GL_RED_INTEGER, GL_UNSIGNED_BYTE, mask.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    beginOverlayPass(target);
    // Only the structure's box, widened by the outline's reach, can be touched: scissor the
    // full-screen triangle to it (target pixels).
    const double sx = static_cast<double>(target.width) / map.width,
                 sy = static_cast<double>(target.height) / map.height;
    const int reach = static_cast<int>(std::ceil(3.0 + widthPx));
    const int x0 = std::max(0, static_cast<int>(std::floor(lo.x * sx)) - reach);
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y * sy)) - reach);
    const int x1 = std::min(target.width, static_cast<int>(std::ceil((hi.x + 1) * sx)) + reach);
    const int y1 = std::min(target.height, static_cast<int>(std::ceil((hi.y + 1) * sy)) + reach);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, x1 - x0, y1 - y0);
    const GLuint p = m_program.id();
    glUseProgram(p);
    glProgramUniform2f(p, glGetUniformLocation(p, "u_targetSizePx"), static_cast<float>(target.width),
                       static_cast<float>(target.height));
    glProgramUniform1f(p, glGetUniformLocation(p, "u_widthPx"), widthPx);
    glProgramUniform3f(p, glGetUniformLocation(p, "u_color"), color.r, color.g, color.b);
    glProgramUniform3f(p, glGetUniformLocation(p, "u_darkColor"), 0.05f, 0.05f, 0.06f);
    glBindTextureUnit(0, m_mask.id());
    glBindVertexArray(m_vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTextureUnit(0, 0);
    glScissor(scissorBox[0], scissorBox[1], scissorBox[2], scissorBox[3]);
    glBlendFunc(GL_ONE, GL_ZERO);
    gl::checkGlError("drawing the selection outline");
    return count;
}

} // namespace ves
