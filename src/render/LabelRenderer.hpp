#pragma once
// Draws placed labels over a rendered frame (L2), in two passes as in the thesis: first halos
// (wider leader lines and dots, and the text's halo, in the halo colour), then leader lines,
// anchor dots and text in the label colour; the selected label in the selection colour.
// Text comes from a FreeType glyph atlas (core/GlyphAtlas) at the target's device pixel size.
// Needs a current GL 4.5 context; never creates one.
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Scene.hpp"
#include "core/text/GlyphAtlas.hpp"
#include "render/GlObjects.hpp"
#include "render/ShapeRenderer.hpp"
#include "render/VolumeRenderer.hpp"

namespace ves {

// One label to draw; positions in target pixels, y down from the top-left corner.
struct LabelDrawItem {
    std::string caption;
    glm::vec2 anchorPx{0.0f};
    glm::vec2 leaderEndPx{0.0f};  // where the leader line meets the label box
    glm::vec2 textOriginPx{0.0f}; // pen origin of the caption's first baseline
    bool selected = false;
    bool pin = false; // a pin's label: its colour and a larger dot, the pin's mark
};

struct LabelStyle {
    glm::vec4 text{0.96f, 0.96f, 0.94f, 1.0f};
    glm::vec4 halo{0.04f, 0.05f, 0.07f, 0.85f};
    glm::vec4 selected{kSelectionColor, 1.0f};
    glm::vec4 pin{0.45f, 0.85f, 1.0f, 1.0f}; // light blue: a student's own marks, unlike any label
    float lineWidthPx = 1.25f;               // device px
    float dotRadiusPx = 2.5f;
    float pinDotRadiusPx = 4.5f;
    float haloWidthPx = 2.0f; // added around lines, dots and glyphs
};

class LabelRenderer {
public:
    // `fontFile` from findFontFile(); `pixelSize` the caption em size in device pixels.
    LabelRenderer(const std::string& fontFile, double pixelSize);

    // Caption box size in device pixels (advance x line box) and the baseline's distance from its
    // top, for the layout; the same numbers draw() uses.
    glm::vec2 captionSizePx(const std::string& caption);
    float baselineFromTopPx();
    double pixelSize() const { return m_atlas.pixelSize(); }

    void draw(const std::vector<LabelDrawItem>& items, const RenderTarget& target, const LabelStyle& style);

private:
    struct Caption {
        gl::Texture texture; // RG8: r = glyph coverage, g = halo
        int width = 0, height = 0, originX = 0, originY = 0;
    };
    const Caption& caption(const std::string& text, float haloPx);

    GlyphAtlas m_atlas;
    std::map<std::pair<std::string, float>, Caption> m_captions;
    ShapeRenderer m_shapes;
    gl::Program m_textProgram;
    gl::VertexArray m_emptyVao;
};

} // namespace ves
