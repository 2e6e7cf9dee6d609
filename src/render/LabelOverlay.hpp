#pragma once
// Labels for a rendered scene, shared by the window and the CLI: builds the label requests from
// the scene and its anatomy description, lays them out on the frame's ID map (core/LabelLayout,
// keeping the previous frame's layout for temporal coherence, L3) and draws them (L2).
#include <optional>
#include <string>
#include <vector>

#include "core/labels/LabelLayout.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"
#include "render/LabelRenderer.hpp"
#include "render/VolumeRenderer.hpp"

namespace ves {

// The ID map as the layout reads it: rows flipped to top-first, foreground where a sample
// contributed (depth >= 0).
IdImage toIdImage(const IdMap& map);

// One request per segment that is visible (not ghosted or hidden), not the unlabelled tissue
// (segment 0), in the given caption language; text sizes left 0 for the caller to measure.
// Priority: the selected segment first, then higher importance.
std::vector<LabelRequest> labelRequests(const Scene& scene, const Anatomy& anatomy, const std::string& language);

class LabelOverlay {
public:
    // Captions at `fontPx` logical pixels times the device pixel ratio; throws std::runtime_error
    // when no font is found (naming the remedy).
    explicit LabelOverlay(double fontPx = 13.0, double devicePixelRatio = 1.0);

    // Lays the labels out for a target of `targetSizePx` device pixels from the frame's ID map,
    // which may be smaller (a reduced-resolution frame while interacting): then the layout runs
    // on the map with scaled text sizes and its coordinates are scaled back to the target.
    // With `grid` (the CT's, which the frame shows), the scene's pins seen in the view are labelled
    // too, before the structures (core/labels/PinLabels.hpp); their labels have pin label ids.
    const LabelLayout& update(const IdMap& map, const Scene& scene, const Anatomy& anatomy, const std::string& language,
                              glm::ivec2 targetSizePx, const VolumeGrid* grid = nullptr);
    const LabelLayout& update(const IdMap& map, const Scene& scene, const Anatomy& anatomy,
                              const std::string& language = "", const VolumeGrid* grid = nullptr)
    {
        return update(map, scene, anatomy, language, {map.width, map.height}, grid);
    }
    const LabelLayout& layout() const { return m_layout; }
    void draw(const RenderTarget& target, const LabelStyle& style = {});
    // Forget the previous layout (new data set, or a jump in view).
    void reset() { m_layout = {}; }

    LabelLayoutSettings settings;
    double pinRadiusPx = 3.0; // target px: the disc a pin's label anchors on

private:
    LabelRenderer m_renderer;
    LabelLayout m_layout;
};

} // namespace ves
