#pragma once
// Pins in the label layout (issue 17, item 4): a pin seen in the view becomes a small "segment" of
// the ID image, a disc around its pixel with an id of its own, and a label request, so that the
// structures' layout places its label too, with the same guarantees.
#include <cstdint>
#include <vector>

#include "core/labels/IdImage.hpp"
#include "core/labels/LabelLayout.hpp"
#include "core/model/Scene.hpp"

namespace ves {

// Pin label ids: far above every segment index (a label map has at most 65536 structures).
inline constexpr std::uint32_t kPinLabelIdBase = 0x40000000u;
inline bool isPinLabelId(std::uint32_t id)
{
    return id >= kPinLabelIdBase;
}
inline std::uint32_t pinLabelId(std::size_t index)
{
    return kPinLabelIdBase + static_cast<std::uint32_t>(index);
}

// How far in front of a pin the view's surface may lie with the pin still seen: the ID map's
// depth is that of the sample contributing most, a voxel or two under the surface clicked.
double pinDepthToleranceMm(const VolumeGrid& grid);

// Adds the pins of `scene` seen in the view to `image` and returns their label requests, in pin
// order. `depthMm` is the ID map's depth per pixel (row 0 at the top, like `image`). A pin is seen
// when it lies in the view, its structure is not hidden and nothing lies in front of it by more
// than `toleranceMm` (pinSeen). Its disc, `radiusPx` around its pixel, becomes foreground with its
// label id; the request has its caption (pinCaption), text size 0 (for the caller to measure), is
// labelled whatever its area (alwaysShown) and comes before every structure (priority).
std::vector<LabelRequest> addPinLabels(IdImage& image, const std::vector<float>& depthMm, const Scene& scene,
                                       const VolumeGrid& grid, double radiusPx, double toleranceMm);

} // namespace ves
