// The label layout pipeline (layoutLabels): request validation, candidates from the segment
// anchors, the frame around the hull, placement and the final check that drops labels until the
// guarantees hold, then settling against the frame's own layout. Placement: LabelPlacer.hpp.
#include "core/labels/LabelLayout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "core/labels/ConvexHull.hpp"
#include "core/labels/LabelLayoutCheck.hpp"
#include "core/labels/LabelPlacer.hpp"
#include "core/labels/SegmentAnchors.hpp"

namespace ves {

namespace {

using detail::Candidate;
using detail::Frame;
using detail::moreImportant;
using detail::Placement;
using detail::Placer;

constexpr int kSettleRounds = 3; // re-placements against the frame's own layout

int sideIndex(LabelSide side)
{
    return static_cast<int>(side);
}

void validate(const std::vector<LabelRequest>& requests, const LabelLayoutSettings& s)
{
    std::unordered_set<std::uint32_t> seen;
    for (const LabelRequest& r : requests) {
        if (!seen.insert(r.segment).second)
            throw std::invalid_argument("layoutLabels: segment " + std::to_string(r.segment) + " requested twice");
        if (!std::isfinite(r.textSizePx.x) || !std::isfinite(r.textSizePx.y) || r.textSizePx.x < 0.0f ||
            r.textSizePx.y < 0.0f)
            throw std::invalid_argument("layoutLabels: invalid text size for segment " + std::to_string(r.segment));
        if (!std::isfinite(r.priority))
            throw std::invalid_argument("layoutLabels: non-finite priority for segment " + std::to_string(r.segment));
    }
    const auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!nonNegative(s.boxMarginPx) || !nonNegative(s.hullGapPx) || !nonNegative(s.boxPaddingPx) ||
        !nonNegative(s.viewportPaddingPx) || !nonNegative(s.anchorClearancePx) || !nonNegative(s.sideHysteresis) ||
        !nonNegative(s.coherenceWeight) || !nonNegative(s.columnHysteresis) || !nonNegative(s.areaHysteresis) ||
        s.areaHysteresis > 1.0)
        throw std::invalid_argument("layoutLabels: distances, hysteresis and weights must be finite and >= 0");
    if (s.reductionFactor < 1 || s.reductionFactor > 64)
        throw std::invalid_argument("layoutLabels: reduction factor " + std::to_string(s.reductionFactor) +
                                    " outside [1, 64]");
    if (s.minVisibleAreaPx < 0 || s.maxUntangleSwaps < 0)
        throw std::invalid_argument("layoutLabels: minimum area and swap budget must be >= 0");
}

// One placement of every request from its anchor (hull and anchors computed once per frame), with
// `previous` for coherence.
LabelLayout placeLabels(const IdImage& image, const std::vector<LabelRequest>& requests,
                        const LabelLayoutSettings& settings, const LabelLayout* previous,
                        const std::vector<glm::ivec2>& hullPx, const std::vector<SegmentAnchor>& anchors)
{
    LabelLayout layout;
    layout.hullPx = hullPx;

    std::unordered_map<std::uint32_t, const PlacedLabel*> before;
    if (previous)
        for (const PlacedLabel& l : previous->labels)
            before.emplace(l.segment, &l);

    Frame frame;
    const double pad = settings.viewportPaddingPx;
    frame.viewportPx = {{pad, pad}, {image.width - pad, image.height - pad}};
    frame.marginPx = settings.boxMarginPx;
    std::vector<DroppedLabel> dropped(requests.size(), DroppedLabel{});
    std::vector<bool> isDropped(requests.size(), false);
    const auto drop = [&](std::size_t request, DropReason reason) {
        dropped[request] = {requests[request].segment, reason};
        isDropped[request] = true;
    };
    std::vector<Candidate> cands;
    for (std::size_t r = 0; r < requests.size(); ++r) {
        const SegmentAnchor& a = anchors[r];
        if (!a.valid) {
            drop(r, DropReason::NotVisible);
            continue;
        }
        // Hysteresis against flicker: a label shown in the previous frame stays while its
        // segment keeps most of the area a new label needs.
        const bool shownBefore = before.count(requests[r].segment) != 0;
        const double minArea =
            static_cast<double>(settings.minVisibleAreaPx) * (shownBefore ? settings.areaHysteresis : 1.0);
        if (static_cast<double>(a.areaPx) < minArea && !requests[r].selected && !requests[r].alwaysShown) {
            drop(r, DropReason::TooSmall);
            continue;
        }
        Candidate c;
        c.request = r;
        c.anchorPixel = a.anchorPixel;
        c.anchorPx = glm::dvec2(a.anchorPixel) + 0.5;
        c.sizePx = glm::dvec2(requests[r].textSizePx) + 2.0 * settings.boxPaddingPx;
        c.areaPx = a.areaPx;
        c.priority = requests[r].priority;
        c.selected = requests[r].selected;
        c.segment = requests[r].segment;
        if (const auto it = before.find(c.segment); it != before.end()) {
            c.previousSide = sideIndex(it->second->side);
            c.previousCentrePx = it->second->boxPx.centre();
            c.previousAnchorPx = it->second->anchorPx;
        }
        cands.push_back(c);
    }

    std::vector<int> active;
    if (!layout.hullPx.empty() && frame.viewportPx.width() > 0.0 && frame.viewportPx.height() > 0.0) {
        const double gap = std::max(settings.hullGapPx, 1.0);
        frame.hullBoxPx = {glm::dvec2(layout.hullPx.front()), glm::dvec2(layout.hullPx.front())};
        for (const glm::ivec2& v : layout.hullPx) {
            frame.hullBoxPx.min = glm::min(frame.hullBoxPx.min, glm::dvec2(v));
            frame.hullBoxPx.max = glm::max(frame.hullBoxPx.max, glm::dvec2(v));
        }
        frame.hullCentrePx = frame.hullBoxPx.centre();
        frame.columnLineLeftPx = frame.hullBoxPx.min.x - gap;
        frame.columnLineRightPx = frame.hullBoxPx.max.x + gap;
        if (previous) {
            // Columns stay where they were while the hull, shrinking, leaves them outside and
            // not more than the hysteresis away: rotating views then move labels only vertically.
            const double slack = settings.columnHysteresis * frame.hullBoxPx.width();
            double previousLeft = -HUGE_VAL, previousRight = HUGE_VAL;
            for (const PlacedLabel& l : previous->labels) {
                if (l.side == LabelSide::Left)
                    previousLeft = std::max(previousLeft, l.boxPx.max.x);
                else if (l.side == LabelSide::Right)
                    previousRight = std::min(previousRight, l.boxPx.min.x);
            }
            const double freshLeft = frame.columnLineLeftPx, freshRight = frame.columnLineRightPx;
            if (previousLeft <= frame.columnLineLeftPx && previousLeft >= frame.columnLineLeftPx - slack)
                frame.columnLineLeftPx = previousLeft;
            if (previousRight >= frame.columnLineRightPx && previousRight <= frame.columnLineRightPx + slack)
                frame.columnLineRightPx = previousRight;
            // A kept column must not push a caption that fits beside the hull off its side (it
            // would go to the far column, its leader across the figure): then it hugs the hull.
            for (const Candidate& c : cands) {
                if (frame.columnLineLeftPx - c.sizePx.x < frame.viewportPx.min.x &&
                    freshLeft - c.sizePx.x >= frame.viewportPx.min.x)
                    frame.columnLineLeftPx = freshLeft;
                if (frame.columnLineRightPx + c.sizePx.x > frame.viewportPx.max.x &&
                    freshRight + c.sizePx.x <= frame.viewportPx.max.x)
                    frame.columnLineRightPx = freshRight;
            }
        }
        frame.rowLineTopPx = frame.hullBoxPx.min.y - gap;
        frame.rowLineBottomPx = frame.hullBoxPx.max.y + gap;
        for (std::size_t i = 0; i < cands.size(); ++i)
            active.push_back(static_cast<int>(i));
    } else {
        for (const Candidate& c : cands)
            drop(c.request, DropReason::NoRoom);
    }

    // Place, check, and drop the least important label involved in a violation until the check
    // passes (each round removes one label, so this ends).
    Placer placer(cands, frame, settings);
    while (true) {
        Placement p = placer.place(active);
        for (int i : p.overflow) {
            drop(cands[static_cast<std::size_t>(i)].request, DropReason::NoRoom);
            active.erase(std::find(active.begin(), active.end(), i));
        }
        layout.labels.clear();
        std::vector<int> labelCandidate;
        std::vector<int> placedOrder = active;
        std::sort(placedOrder.begin(), placedOrder.end(), [&cands](int a, int b) {
            return cands[static_cast<std::size_t>(a)].request < cands[static_cast<std::size_t>(b)].request;
        });
        for (int i : placedOrder) {
            const Candidate& c = cands[static_cast<std::size_t>(i)];
            const int side = p.sideOf[static_cast<std::size_t>(i)];
            PlacedLabel l;
            l.segment = c.segment;
            l.caption = requests[c.request].caption;
            l.anchorPixel = c.anchorPixel;
            l.anchorPx = c.anchorPx;
            l.boxPx = p.boxPx[static_cast<std::size_t>(i)];
            l.leaderEndPx = p.leaderEndPx[static_cast<std::size_t>(i)];
            l.side = static_cast<LabelSide>(side);
            const std::vector<int>& members = p.order[static_cast<std::size_t>(side)];
            l.slot = static_cast<int>(std::find(members.begin(), members.end(), i) - members.begin());
            l.priority = c.priority;
            l.selected = c.selected;
            layout.labels.push_back(std::move(l));
            labelCandidate.push_back(i);
        }
        const std::vector<LayoutViolation> violations = checkLabelLayout(image, layout, settings);
        if (violations.empty())
            break;
        int victim = -1;
        for (const LayoutViolation& v : violations)
            for (int label : {v.first, v.second}) {
                if (label < 0)
                    continue;
                const int i = labelCandidate[static_cast<std::size_t>(label)];
                if (victim < 0 ||
                    moreImportant(cands[static_cast<std::size_t>(victim)], cands[static_cast<std::size_t>(i)]))
                    victim = i;
            }
        drop(cands[static_cast<std::size_t>(victim)].request, DropReason::NoRoom);
        active.erase(std::find(active.begin(), active.end(), victim));
    }
    for (std::size_t r = 0; r < requests.size(); ++r)
        if (isDropped[r])
            layout.dropped.push_back(dropped[r]);
    return layout;
}

// The same labels in the same boxes (within a tenth of a pixel).
bool sameLayout(const LabelLayout& a, const LabelLayout& b)
{
    if (a.labels.size() != b.labels.size())
        return false;
    for (std::size_t i = 0; i < a.labels.size(); ++i)
        if (a.labels[i].segment != b.labels[i].segment ||
            glm::length(a.labels[i].boxPx.min - b.labels[i].boxPx.min) > 0.1 ||
            glm::length(a.labels[i].boxPx.max - b.labels[i].boxPx.max) > 0.1)
            return false;
    return true;
}

} // namespace

LabelLayout layoutLabels(const IdImage& image, const std::vector<LabelRequest>& requests,
                         const LabelLayoutSettings& settings, const LabelLayout* previous)
{
    validateIdImage(image, "layoutLabels");
    validate(requests, settings);
    const std::vector<glm::ivec2> hullPx = foregroundHullPx(image.foreground, image.width, image.height);
    std::vector<std::uint32_t> segments;
    segments.reserve(requests.size());
    for (const LabelRequest& r : requests)
        segments.push_back(r.segment);
    const std::vector<SegmentAnchor> anchors = findSegmentAnchors(image, segments, settings.reductionFactor);
    LabelLayout layout = placeLabels(image, requests, settings, previous, hullPx, anchors);
    const bool anyNoRoom = std::any_of(layout.dropped.begin(), layout.dropped.end(),
                                       [](const DroppedLabel& d) { return d.reason == DropReason::NoRoom; });
    if (!previous || !anyNoRoom)
        return layout; // placing again would give the same boxes: nothing was dropped to retry
    // With a previous layout, place again against the result until it stays as it is: the next
    // frame of a still camera (a selection changed, nothing else) then shows the same layout
    // rather than retrying, one frame later, labels this frame dropped. A few rounds at most.
    for (int round = 0; round < kSettleRounds; ++round) {
        LabelLayout again = placeLabels(image, requests, settings, &layout, hullPx, anchors);
        const bool settled = sameLayout(again, layout);
        layout = std::move(again);
        if (settled)
            break;
    }
    return layout;
}

const PlacedLabel* LabelLayout::labelAt(glm::dvec2 pointPx) const
{
    for (const PlacedLabel& label : labels)
        if (pointPx.x >= label.boxPx.min.x && pointPx.x <= label.boxPx.max.x && pointPx.y >= label.boxPx.min.y &&
            pointPx.y <= label.boxPx.max.y)
            return &label;
    return nullptr;
}

LabelLayoutSettings screenLabelSettings(double devicePixelRatio)
{
    const double dpr = std::max(devicePixelRatio, 0.25);
    LabelLayoutSettings settings;
    settings.minVisibleAreaPx = static_cast<std::int64_t>(120 * dpr * dpr);
    settings.boxMarginPx *= dpr;
    settings.hullGapPx *= dpr;
    settings.boxPaddingPx *= dpr;
    settings.viewportPaddingPx *= dpr;
    settings.anchorClearancePx *= dpr;
    return settings;
}

std::string toString(LabelSide side)
{
    static const char* const names[] = {"left", "right", "top", "bottom"};
    return names[static_cast<int>(side)];
}

std::string toString(DropReason reason)
{
    static const char* const names[] = {"not visible", "too small", "no room"};
    return names[static_cast<int>(reason)];
}

} // namespace ves
