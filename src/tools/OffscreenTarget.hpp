#pragma once
// An RGBA8 framebuffer to render into headless, and its pixels read back top row first.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/GlObjects.hpp"
#include "render/VolumeRenderer.hpp"

namespace ves {

class OffscreenTarget {
public:
    OffscreenTarget(int width, int height);
    RenderTarget target() const { return {m_framebuffer.id(), m_width, m_height}; }
    // RGBA, 4 bytes per pixel, first row = top of the image.
    std::vector<std::uint8_t> readPixels() const;
    // Replaces the image with `rgba` (as readPixels gives it; width * height * 4 bytes, else
    // std::invalid_argument).
    void upload(const std::vector<std::uint8_t>& rgba);

private:
    int m_width, m_height;
    gl::Texture m_color;
    gl::Framebuffer m_framebuffer;
};

// Writes RGBA pixels (top row first) as PNG through libpng. Throws std::runtime_error on failure.
void writePng(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgba);

} // namespace ves
