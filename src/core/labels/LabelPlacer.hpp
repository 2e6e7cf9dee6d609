#pragma once
// Placement of label boxes around the hull (internal to layoutLabels, LabelLayout.cpp): the
// candidates, the frame of columns and rows they go in, and the Placer that assigns sides and
// spreads the boxes (LabelPlacer.cpp) and routes the leaders clear of crossings and of other
// labels' anchors (LeaderRouting.cpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/labels/LabelLayout.hpp"
#include "core/labels/LayoutGeometry.hpp"

namespace ves::detail {

constexpr std::size_t kSides = 4;
constexpr int kNoSide = -1;

// One label that may be placed. Coordinates full-res px.
struct Candidate {
    std::size_t request = 0;
    glm::ivec2 anchorPixel{0};
    glm::dvec2 anchorPx{0.0};
    glm::dvec2 sizePx{0.0}; // box size, text plus padding
    std::int64_t areaPx = 0;
    double priority = 0.0;
    bool selected = false;
    std::uint32_t segment = 0;
    int previousSide = kNoSide; // side in the previous layout, kNoSide when it had no label there
    glm::dvec2 previousCentrePx{0.0};
    glm::dvec2 previousAnchorPx{0.0};
};

// Strict weak order: selected first, then higher priority, larger area, smaller segment id.
bool moreImportant(const Candidate& a, const Candidate& b);

// Where boxes can go: beside the hull's bounding box, `gap` away, inside the padded viewport.
// Columns (left, right) are aligned on the line facing the hull, rows (top, bottom) likewise, so
// every leader stays on the hull side of that line and cannot touch a box of its own side but
// its own (boxes of one side lie beyond the line, leaders ending at distinct points of it).
struct Frame {
    RectPx viewportPx;
    RectPx hullBoxPx;
    glm::dvec2 hullCentrePx{0.0};
    double marginPx = 0.0;
    double columnLineLeftPx = 0.0, columnLineRightPx = 0.0; // x of the left/right columns' inner edges
    double rowLineTopPx = 0.0, rowLineBottomPx = 0.0;       // y of the top/bottom rows' inner edges
    double rowLoPx = 0.0, rowHiPx = 0.0;                    // x range of the rows
};

struct Placement {
    std::array<std::vector<int>, kSides> order; // candidate indices along each side
    std::vector<RectPx> boxPx;                  // per candidate
    std::vector<glm::dvec2> leaderEndPx;        // per candidate
    std::vector<int> sideOf;                    // per candidate, kNoSide when unplaced
    std::vector<int> overflow;                  // candidates that found no room
    std::vector<double> shiftPx;                // per candidate, added to its desired position along its side
};

class Placer {
public:
    Placer(const std::vector<Candidate>& cands, const Frame& frame, const LabelLayoutSettings& settings)
        : m_cands(cands), m_frame(frame), m_settings(settings)
    {
    }

    Placement place(const std::vector<int>& active);

private:
    void assignSides(const std::vector<int>& active, Placement& p);
    void orderSide(int side, Placement& p) const;
    bool spreadSide(int side, Placement& p) const;
    void untangle(Placement& p) const;
    bool clearAnchors(Placement& p) const; // true when it moved a box
    const Candidate& cand(int i) const { return m_cands[static_cast<std::size_t>(i)]; }

    const std::vector<Candidate>& m_cands;
    Frame m_frame;
    const LabelLayoutSettings& m_settings;
};

} // namespace ves::detail
