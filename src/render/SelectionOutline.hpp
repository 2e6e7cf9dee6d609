#pragma once
// The selection outline: a screen-space pass over a finished frame that draws a band in
// kSelectionColor around the pixels where the frame's ID map shows the selected structure, with
// dark contrast lines on both sides (shaders/outline/selection.frag). The structure's own pixels
// are left untouched, so it keeps its colour on every hue and at any size. Needs a current GL 4.5
// context; the GL state is saved and restored around the pass.
#include <glm/glm.hpp>

#include "core/model/Scene.hpp"
#include "render/GlObjects.hpp"
#include "render/VolumeRenderer.hpp"

namespace ves {

class SelectionOutline {
public:
    SelectionOutline();

    // Draws the outline of `segment` as `map` shows it (pixels whose id is `segment` and which a
    // sample reached) over `target`; `map` may be smaller than the target (a reduced-resolution
    // frame) and is scaled to it. `widthPx` is the coloured band's width in target pixels (2-3 at
    // a device pixel ratio of 1). Returns the number of map pixels of the structure; draws
    // nothing for segment < 1 or a structure not in view.
    int draw(const IdMap& map, int segment, const RenderTarget& target, float widthPx = 2.0f,
             const glm::vec3& color = kSelectionColor);

private:
    gl::Program m_program;
    gl::Texture m_mask;
    gl::VertexArray m_vao;
    int m_maskWidth = 0, m_maskHeight = 0;
};

} // namespace ves
