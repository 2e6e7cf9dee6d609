#include "core/labels/LabelLayoutCheck.hpp"

#include <cmath>
#include <unordered_set>

namespace ves {

namespace {
bool finite(const glm::dvec2& p)
{
    return std::isfinite(p.x) && std::isfinite(p.y);
}

// The leader end lies on the boundary of its box (within the geometry tolerance).
bool onBoundary(const glm::dvec2& p, const RectPx& box)
{
    const double e = kGeometryEpsilonPx;
    const bool inX = p.x >= box.min.x - e && p.x <= box.max.x + e;
    const bool inY = p.y >= box.min.y - e && p.y <= box.max.y + e;
    const bool onX = std::abs(p.x - box.min.x) <= e || std::abs(p.x - box.max.x) <= e;
    const bool onY = std::abs(p.y - box.min.y) <= e || std::abs(p.y - box.max.y) <= e;
    return inX && inY && (onX || onY);
}
} // namespace

std::vector<LayoutViolation> checkLabelLayout(const IdImage& image, const LabelLayout& layout, double boxMarginPx,
                                              double anchorClearancePx)
{
    validateIdImage(image, "checkLabelLayout");
    std::vector<LayoutViolation> violations;
    const auto add = [&violations](LayoutViolationKind kind, std::size_t a, std::size_t b) {
        violations.push_back({kind, static_cast<int>(a), b == static_cast<std::size_t>(-1) ? -1 : static_cast<int>(b)});
    };
    const std::size_t none = static_cast<std::size_t>(-1);
    const std::vector<PlacedLabel>& labels = layout.labels;
    std::vector<glm::dvec2> hull(layout.hullPx.begin(), layout.hullPx.end());
    const RectPx imageRect{{0.0, 0.0}, {static_cast<double>(image.width), static_cast<double>(image.height)}};
    std::unordered_set<std::uint32_t> segments;
    std::vector<bool> usable(labels.size(), true); // finite, so pair tests are meaningful
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const PlacedLabel& l = labels[i];
        if (!segments.insert(l.segment).second)
            add(LayoutViolationKind::DuplicateSegment, i, none);
        if (!finite(l.anchorPx) || !finite(l.boxPx.min) || !finite(l.boxPx.max) || !finite(l.leaderEndPx) ||
            l.boxPx.min.x > l.boxPx.max.x || l.boxPx.min.y > l.boxPx.max.y) {
            add(LayoutViolationKind::NotFinite, i, none);
            usable[i] = false;
            continue;
        }
        const glm::ivec2 p = l.anchorPixel;
        if (p.x < 0 || p.y < 0 || p.x >= image.width || p.y >= image.height || !inSegment(image, p.x, p.y, l.segment))
            add(LayoutViolationKind::AnchorOutsideSegment, i, none);
        if (!rectInside(l.boxPx, imageRect))
            add(LayoutViolationKind::BoxOutsideImage, i, none);
        if (rectIntersectsConvexPolygon(l.boxPx, hull))
            add(LayoutViolationKind::BoxTouchesHull, i, none);
        if (!onBoundary(l.leaderEndPx, l.boxPx))
            add(LayoutViolationKind::LeaderOffBox, i, none);
    }
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (!usable[i])
            continue;
        for (std::size_t j = 0; j < labels.size(); ++j) {
            if (j == i || !usable[j])
                continue;
            if (segmentIntersectsRect(labels[i].anchorPx, labels[i].leaderEndPx, labels[j].boxPx))
                add(LayoutViolationKind::LeaderTouchesBox, i, j);
            if (anchorClearancePx > 0.0 &&
                pointSegmentDistance(labels[j].anchorPx, labels[i].anchorPx, labels[i].leaderEndPx) <
                    anchorClearancePx + kGeometryEpsilonPx)
                add(LayoutViolationKind::LeaderNearAnchor, i, j);
            if (j > i) {
                if (rectsOverlap(labels[i].boxPx, labels[j].boxPx, boxMarginPx))
                    add(LayoutViolationKind::BoxesTooClose, i, j);
                if (segmentsIntersect(labels[i].anchorPx, labels[i].leaderEndPx, labels[j].anchorPx,
                                      labels[j].leaderEndPx))
                    add(LayoutViolationKind::LeadersTouch, i, j);
            }
        }
    }
    return violations;
}

std::vector<LayoutViolation> checkLabelLayout(const IdImage& image, const LabelLayout& layout,
                                              const LabelLayoutSettings& settings)
{
    return checkLabelLayout(image, layout, settings.boxMarginPx, settings.anchorClearancePx);
}

std::string toString(const LayoutViolation& violation)
{
    static const char* const names[] = {"not finite",
                                        "box outside image",
                                        "boxes too close",
                                        "box touches hull",
                                        "leader touches box",
                                        "leaders touch",
                                        "leader near another's anchor",
                                        "leader off box",
                                        "anchor outside segment",
                                        "duplicate segment"};
    std::string s = names[static_cast<int>(violation.kind)];
    s += " (label " + std::to_string(violation.first);
    if (violation.second >= 0)
        s += ", label " + std::to_string(violation.second);
    return s + ")";
}

} // namespace ves
