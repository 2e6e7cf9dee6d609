#include "core/labels/PinLabels.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ves {

double pinDepthToleranceMm(const VolumeGrid& grid)
{
    return std::max(5.0, 3.0 * grid.minSpacingMm());
}

std::vector<LabelRequest> addPinLabels(IdImage& image, const std::vector<float>& depthMm, const Scene& scene,
                                       const VolumeGrid& grid, double radiusPx, double toleranceMm)
{
    validateIdImage(image, "addPinLabels");
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (depthMm.size() != pixels)
        throw std::invalid_argument("addPinLabels: the depth map has " + std::to_string(depthMm.size()) +
                                    " pixels, the ID image " + std::to_string(pixels));
    std::vector<LabelRequest> requests;
    if (pixels == 0)
        return requests;
    const double aspect = static_cast<double>(image.width) / image.height;
    for (std::size_t i = 0; i < scene.pins.size(); ++i) {
        const Pin& pin = scene.pins[i];
        const int segment = pin.labelValue != 0 ? scene.segmentOfLabel(pin.labelValue) : -1;
        if (segment >= 0 && scene.segments[static_cast<std::size_t>(segment)].visibility == SegmentVisibility::Hidden)
            continue; // its structure is hidden, and the pin with it
        const std::optional<ScreenPoint> p = projectToScreen(scene.camera, aspect, grid, pin.positionMm);
        if (!p)
            continue;
        const int x = std::clamp(static_cast<int>((p->ndc.x * 0.5 + 0.5) * image.width), 0, image.width - 1);
        const int y = std::clamp(static_cast<int>((0.5 - p->ndc.y * 0.5) * image.height), 0, image.height - 1);
        const std::size_t at =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x);
        if (!pinSeen(p->depthMm, depthMm[at], toleranceMm))
            continue;
        const std::uint32_t id = pinLabelId(i);
        const int r = std::max(0, static_cast<int>(std::ceil(radiusPx)));
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                const int px = x + dx, py = y + dy;
                if (px < 0 || py < 0 || px >= image.width || py >= image.height || dx * dx + dy * dy > r * r)
                    continue;
                const std::size_t k =
                    static_cast<std::size_t>(py) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(px);
                image.segmentIds[k] = id;
                image.foreground[k] = 1;
            }
        LabelRequest request;
        request.segment = id;
        request.caption = pinCaption(i, pin.note);
        request.priority = 2e6 + static_cast<double>(kMaxPins - std::min(i, kMaxPins)); // above the selection
        request.alwaysShown = true;
        requests.push_back(std::move(request));
    }
    return requests;
}

} // namespace ves
