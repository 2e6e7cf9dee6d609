#include "render/LabelRenderer.hpp"

#include <cmath>
#include <cstddef>

#include "core/text/TextImage.hpp"
#include "render/ShaderProgram.hpp"

namespace ves {

LabelRenderer::LabelRenderer(const std::string& fontFile, double pixelSize) : m_atlas(fontFile, pixelSize)
{
    gl::requireGl45("The label renderer");
    m_textProgram = buildProgram("labels/text.vert", "labels/text.frag", {});
    m_emptyVao = gl::createVertexArray();
    gl::checkGlError("creating the label renderer");
}

glm::vec2 LabelRenderer::captionSizePx(const std::string& text)
{
    const TextMetrics m = m_atlas.measure(text);
    return {std::ceil(m.advance), std::ceil(m.ascender + m.descender + (m.lines - 1) * m.lineHeight)};
}

float LabelRenderer::baselineFromTopPx()
{
    return std::ceil(m_atlas.measure("H").ascender);
}

const LabelRenderer::Caption& LabelRenderer::caption(const std::string& text, float haloPx)
{
    const auto key = std::make_pair(text, haloPx);
    if (auto it = m_captions.find(key); it != m_captions.end())
        return it->second;
    const TextImage image = renderTextImage(m_atlas, m_atlas.layout(text), haloPx);
    Caption c;
    c.width = image.width;
    c.height = image.height;
    c.originX = image.originX;
    c.originY = image.originY;
    if (image.width > 0 && image.height > 0) {
        std::vector<std::uint8_t> rg(image.coverage.size() * 2);
        for (std::size_t i = 0; i < image.coverage.size(); ++i) {
            rg[2 * i] = image.coverage[i];
            rg[2 * i + 1] = image.halo[i];
        }
        c.texture = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(c.texture.id(), 1, GL_RG8, image.width, image.height);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage2D(c.texture.id(), 0, 0, 0, image.width, image.height, GL_RG, GL_UNSIGNED_BYTE, rg.data());
        // Drawn at integer pixel positions 1:1, so nearest keeps the glyphs sharp.
        glTextureParameteri(c.texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(c.texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTextureParameteri(c.texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(c.texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl::checkGlError("uploading a label caption");
    }
    // Captions of earlier frames stay cached; bound the cache for long sessions.
    if (m_captions.size() > 512)
        m_captions.clear();
    return m_captions.emplace(key, std::move(c)).first->second;
}

void LabelRenderer::draw(const std::vector<LabelDrawItem>& items, const RenderTarget& target, const LabelStyle& style)
{
    if (items.empty() || target.width <= 0 || target.height <= 0)
        return;
    gl::StateGuard guard;
    beginOverlayPass(target);
    const glm::vec2 size(static_cast<float>(target.width), static_cast<float>(target.height));

    // Shapes: all halos first, then all lines and dots, so no halo covers another label's line.
    std::vector<Capsule> shapes;
    for (const LabelDrawItem& item : items) {
        shapes.push_back({item.anchorPx, item.leaderEndPx, 0.5f * style.lineWidthPx + style.haloWidthPx, style.halo});
        const float dot = item.pin ? style.pinDotRadiusPx : style.dotRadiusPx;
        shapes.push_back({item.anchorPx, item.anchorPx, dot + style.haloWidthPx, style.halo});
    }
    const std::size_t haloShapes = shapes.size();
    for (const LabelDrawItem& item : items) {
        const glm::vec4& color = item.selected ? style.selected : item.pin ? style.pin : style.text;
        shapes.push_back({item.anchorPx, item.leaderEndPx, 0.5f * style.lineWidthPx, color});
        shapes.push_back({item.anchorPx, item.anchorPx, item.pin ? style.pinDotRadiusPx : style.dotRadiusPx, color});
    }
    m_shapes.upload(shapes);

    const GLuint text = m_textProgram.id();
    const auto drawTexts = [&](int channel) {
        glUseProgram(text);
        glBindVertexArray(m_emptyVao.id());
        glProgramUniform2f(text, glGetUniformLocation(text, "u_targetSizePx"), size.x, size.y);
        glProgramUniform1i(text, glGetUniformLocation(text, "u_channel"), channel);
        for (const LabelDrawItem& item : items) {
            const Caption& c = caption(item.caption, style.haloWidthPx);
            if (!c.texture)
                continue;
            const glm::vec4& color = channel == 1    ? style.halo
                                     : item.selected ? style.selected
                                     : item.pin      ? style.pin
                                                     : style.text;
            glProgramUniform4f(text, glGetUniformLocation(text, "u_color"), color.r, color.g, color.b, color.a);
            // Whole pixels: texels map 1:1 to pixels.
            const float x0 = std::round(item.textOriginPx.x) - static_cast<float>(c.originX);
            const float y0 = std::round(item.textOriginPx.y) - static_cast<float>(c.originY);
            glProgramUniform4f(text, glGetUniformLocation(text, "u_rectPx"), x0, y0, x0 + static_cast<float>(c.width),
                               y0 + static_cast<float>(c.height));
            glBindTextureUnit(0, c.texture.id());
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        }
    };
    // Pass 1: halos. Pass 2: lines, dots and text.
    m_shapes.drawRange(0, haloShapes, size);
    drawTexts(1);
    m_shapes.drawRange(haloShapes, shapes.size() - haloShapes, size);
    drawTexts(0);
    glBlendFunc(GL_ONE, GL_ZERO);
    gl::checkGlError("drawing labels");
}

} // namespace ves
