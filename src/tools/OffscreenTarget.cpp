#include "tools/OffscreenTarget.hpp"

#include <cstring>
#include <stdexcept>

#include <png.h>

namespace ves {

OffscreenTarget::OffscreenTarget(int width, int height) : m_width(width), m_height(height)
{
    m_color = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(m_color.id(), 1, GL_RGBA8, width, height);
    m_framebuffer = gl::createFramebuffer();
    glNamedFramebufferTexture(m_framebuffer.id(), GL_COLOR_ATTACHMENT0, m_color.id(), 0);
    if (glCheckNamedFramebufferStatus(m_framebuffer.id(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                                 " offscreen framebuffer");
    gl::checkGlError("creating the offscreen framebuffer");
}

std::vector<std::uint8_t> OffscreenTarget::readPixels() const
{
    std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(m_width) * m_height * 4);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(m_color.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(bottomUp.size()),
                      bottomUp.data());
    std::vector<std::uint8_t> topDown(bottomUp.size());
    const std::size_t row = static_cast<std::size_t>(m_width) * 4;
    for (int y = 0; y < m_height; ++y)
        std::memcpy(&topDown[static_cast<std::size_t>(y) * row],
                    &bottomUp[static_cast<std::size_t>(m_height - 1 - y) * row], row);
    return topDown;
}

void OffscreenTarget::upload(const std::vector<std::uint8_t>& rgba)
{
    const std::size_t row = static_cast<std::size_t>(m_width) * 4;
    if (rgba.size() != row * static_cast<std::size_t>(m_height))
        throw std::invalid_argument("OffscreenTarget::upload: " + std::to_string(rgba.size()) + " bytes for a " +
                                    std::to_string(m_width) + "x" + std::to_string(m_height) + " image");
    std::vector<std::uint8_t> bottomUp(rgba.size());
    for (int y = 0; y < m_height; ++y)
        std::memcpy(&bottomUp[static_cast<std::size_t>(y) * row],
                    &rgba[static_cast<std::size_t>(m_height - 1 - y) * row], row);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(m_color.id(), 0, 0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    gl::checkGlError("uploading an image to the offscreen framebuffer");
}

void writePng(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgba)
{
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(width);
    image.height = static_cast<png_uint_32>(height);
    image.format = PNG_FORMAT_RGBA;
    if (!png_image_write_to_file(&image, path.c_str(), 0, rgba.data(), 0, nullptr))
        throw std::runtime_error(path.string() + ": cannot write PNG (" + image.message + ")");
}

} // namespace ves
