#pragma once
// Anti-aliased overlay shapes (leader lines, anchor dots, the focus lens ring) as capsules: a
// segment widened by a radius, a dot being a capsule with p0 == p1 (shaders/labels/shape.*).
// Positions in target pixels with y down from the top-left corner. Needs a current GL 4.5 context.
#include <vector>

#include <glm/glm.hpp>

#include "render/GlObjects.hpp"
#include "render/VolumeRenderer.hpp"

namespace ves {

struct Capsule {
    glm::vec2 p0Px{0.0f}, p1Px{0.0f};
    float radiusPx = 1.0f;
    glm::vec4 color{1.0f}; // straight RGBA
};

// The capsules of a circle outline of `radiusPx` around `centrePx`, `widthPx` wide.
std::vector<Capsule> ringCapsules(glm::vec2 centrePx, float radiusPx, float widthPx, const glm::vec4& color);

// State for drawing overlays over a finished frame: the target bound with its viewport, no depth,
// culling, scissor or stencil, all colour channels written, premultiplied alpha blending. The
// caller keeps a gl::StateGuard alive around it.
void beginOverlayPass(const RenderTarget& target);

class ShapeRenderer {
public:
    ShapeRenderer();

    // Draws the capsules in order over what the target holds, blended, with the GL state saved
    // and restored around it.
    void draw(const std::vector<Capsule>& capsules, const RenderTarget& target);

    // For callers that set up the state themselves: upload once, then draw ranges.
    void upload(const std::vector<Capsule>& capsules);
    void drawRange(std::size_t first, std::size_t count, glm::vec2 targetSizePx);

private:
    gl::Program m_program;
    gl::Buffer m_buffer;
    gl::VertexArray m_vao;
};

} // namespace ves
