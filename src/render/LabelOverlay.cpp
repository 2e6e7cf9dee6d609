#include "render/LabelOverlay.hpp"

#include <algorithm>

#include "core/labels/PinLabels.hpp"
#include "core/text/FontLocator.hpp"

namespace ves {

IdImage toIdImage(const IdMap& map)
{
    IdImage image;
    image.width = map.width;
    image.height = map.height;
    const std::size_t n = static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height);
    image.segmentIds = map.segment; // both top row first
    image.foreground.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        image.foreground[i] = map.depthMm[i] >= 0.0f;
    return image;
}

std::vector<LabelRequest> labelRequests(const Scene& scene, const Anatomy& anatomy, const std::string& language)
{
    std::vector<LabelRequest> requests;
    const auto described = anatomy.labelIndex();
    for (std::size_t s = 1; s < scene.segments.size(); ++s) {
        const SegmentState& seg = scene.segments[s];
        if (seg.visibility != SegmentVisibility::Visible)
            continue;
        const auto it = described.find(seg.labelValue);
        const AnatomyLabel* label = it != described.end() ? it->second : nullptr;
        LabelRequest r;
        r.segment = static_cast<std::uint32_t>(s);
        r.caption = label ? localized(label->caption, language) : "Label " + std::to_string(seg.labelValue);
        r.selected = scene.selectedSegment == static_cast<int>(s);
        r.priority = seg.importance + (r.selected ? 1e6 : 0.0);
        requests.push_back(std::move(r));
    }
    return requests;
}

LabelOverlay::LabelOverlay(double fontPx, double devicePixelRatio)
    : settings(screenLabelSettings(devicePixelRatio)),
      m_renderer(findFontFile(), fontPx * std::max(devicePixelRatio, 0.25))
{
}

const LabelLayout& LabelOverlay::update(const IdMap& map, const Scene& scene, const Anatomy& anatomy,
                                        const std::string& language, glm::ivec2 targetSizePx, const VolumeGrid* grid)
{
    // Map pixels per target pixel (1 for a full-resolution frame).
    const double scale = map.width > 0 && targetSizePx.x > 0 ? static_cast<double>(map.width) / targetSizePx.x : 1.0;
    IdImage image = toIdImage(map);
    std::vector<LabelRequest> requests;
    if (grid && !scene.pins.empty())
        requests = addPinLabels(image, map.depthMm, scene, *grid, pinRadiusPx * scale, pinDepthToleranceMm(*grid));
    for (LabelRequest& r : labelRequests(scene, anatomy, language))
        requests.push_back(std::move(r));
    for (LabelRequest& r : requests)
        r.textSizePx = m_renderer.captionSizePx(r.caption) * static_cast<float>(scale);
    LabelLayoutSettings scaled = settings;
    scaled.minVisibleAreaPx = static_cast<std::int64_t>(static_cast<double>(settings.minVisibleAreaPx) * scale * scale);
    scaled.boxMarginPx *= scale;
    scaled.hullGapPx *= scale;
    scaled.boxPaddingPx *= scale;
    scaled.viewportPaddingPx *= scale;
    scaled.anchorClearancePx *= scale;
    // The previous layout in map pixels, so that coherence compares like with like.
    LabelLayout previous = std::move(m_layout);
    const auto toMap = [](LabelLayout& l, double f) {
        for (PlacedLabel& p : l.labels) {
            p.anchorPx *= f;
            p.boxPx.min *= f;
            p.boxPx.max *= f;
            p.leaderEndPx *= f;
        }
    };
    toMap(previous, scale);
    m_layout = layoutLabels(image, requests, scaled, previous.labels.empty() ? nullptr : &previous);
    if (scale != 1.0) {
        toMap(m_layout, 1.0 / scale);
        for (glm::ivec2& v : m_layout.hullPx)
            v = glm::ivec2(glm::round(glm::dvec2(v) / scale));
        for (PlacedLabel& p : m_layout.labels)
            p.anchorPixel = glm::ivec2(glm::floor(p.anchorPx));
    }
    return m_layout;
}

void LabelOverlay::draw(const RenderTarget& target, const LabelStyle& style)
{
    std::vector<LabelDrawItem> items;
    const float baseline = m_renderer.baselineFromTopPx();
    const auto padding = static_cast<float>(settings.boxPaddingPx);
    for (const PlacedLabel& label : m_layout.labels) {
        LabelDrawItem item;
        item.caption = label.caption;
        item.anchorPx = glm::vec2(label.anchorPx);
        item.leaderEndPx = glm::vec2(label.leaderEndPx);
        item.textOriginPx = glm::vec2(label.boxPx.min) + glm::vec2(padding, padding + baseline);
        item.selected = label.selected;
        item.pin = isPinLabelId(label.segment);
        items.push_back(std::move(item));
    }
    m_renderer.draw(items, target, style);
}

} // namespace ves
