#pragma once
// External label layout from an ID map (pure function, no GL, no Qt): places a caption box per
// visible segment outside the convex hull of the rendered foreground, textbook style, with a
// leader line from a dot inside the organ to the box. All output coordinates are full-res image
// pixels (row 0 = top, y down); pixel (x, y) covers [x, x + 1] x [y, y + 1].
//
// Guarantees of every returned layout (checked by checkLabelLayout before it is returned; labels
// are dropped until they hold): no two boxes closer than boxMarginPx; no box touching the hull
// polygon; no box touching another label's leader; no two leaders sharing a point; no leader
// closer than anchorClearancePx to another label's anchor; every box inside the image; every
// anchor pixel a pixel of its segment. A label is shown only for a segment
// with at least minVisibleAreaPx visible pixels, except the selected segment, which gets a label
// whenever it is visible at all and a place for it exists. When there is no room, the least
// important labels (not selected, then lowest priority, then smallest area) are dropped.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/labels/IdImage.hpp"
#include "core/labels/LayoutGeometry.hpp"

namespace ves {

struct LabelRequest {
    std::uint32_t segment = 0;
    std::string caption;
    glm::vec2 textSizePx{0.0f}; // measured caption size, px; the box adds boxPaddingPx around it
    double priority = 0.0;      // higher = more important (kept longer when there is no room)
    bool selected = false;      // at most one request should be selected
    bool alwaysShown = false;   // labelled whatever its area, like the selected one (pins)
};

struct LabelLayoutSettings {
    std::int64_t minVisibleAreaPx = 64; // full-res px a segment needs to get a label
    double boxMarginPx = 4.0;           // minimum gap between label boxes, px
    double hullGapPx = 12.0;            // gap between the hull and the boxes, px (at least 1 is used)
    double boxPaddingPx = 2.0;          // box = text size + this on every side, px
    double viewportPaddingPx = 8.0;     // boxes are placed this far inside the image border, px
    int reductionFactor = 2;            // anchors are searched on the ID map reduced by this (>= 1)
    // Least distance from a leader to every other label's anchor, px: the dot's radius and halo
    // (LabelStyle: 2.5 + 2) and half a line, so that no leader runs through another's dot.
    double anchorClearancePx = 5.0;
    // Temporal coherence with a previous layout: a label keeps its left/right (top/bottom) side
    // while its anchor is less than this fraction of the hull width (height) across the centre
    // (small: a label whose anchor has clearly moved to the other half changes side)...
    double sideHysteresis = 0.05;
    // ...and its box follows its anchor's motion since the previous layout, drifting back towards
    // the anchor by at most (1 - coherenceWeight) times that motion: a box whose anchor keeps still
    // (same camera, another selection) keeps its place, one whose anchor moves catches up with it.
    double coherenceWeight = 0.5;
    // ...and the left and right columns keep their x while the hull stays inside them and the
    // gap grows by less than this fraction of the hull width.
    double columnHysteresis = 0.15;
    // A label of the previous layout keeps its place while its segment has at least this fraction
    // of minVisibleAreaPx (in [0, 1]), so labels near the threshold do not flicker.
    double areaHysteresis = 0.6;
    int maxUntangleSwaps = 200; // leader-crossing repairs per layout attempt
};

enum class LabelSide { Left, Right, Top, Bottom };

struct PlacedLabel {
    std::uint32_t segment = 0;
    std::string caption;
    glm::ivec2 anchorPixel{0};   // full-res pixel of the segment holding the dot
    glm::dvec2 anchorPx{0.0};    // the dot: centre of anchorPixel, full-res px
    RectPx boxPx;                // caption box, full-res px
    glm::dvec2 leaderEndPx{0.0}; // where the leader meets the box edge facing the hull
    LabelSide side = LabelSide::Left;
    int slot = 0; // position along the side: 0 = top (left, right) or left (top, bottom)
    double priority = 0.0;
    bool selected = false;
};

enum class DropReason { NotVisible, TooSmall, NoRoom };

struct DroppedLabel {
    std::uint32_t segment = 0;
    DropReason reason = DropReason::NoRoom;
};

struct LabelLayout {
    std::vector<PlacedLabel> labels;   // in request order
    std::vector<glm::ivec2> hullPx;    // convex hull of the foreground, pixel corners, full-res px
    std::vector<DroppedLabel> dropped; // in request order

    // The label whose caption box (edges included) holds `pointPx` (y down), or nullptr: what a
    // click or hover at that point names.
    const PlacedLabel* labelAt(glm::dvec2 pointPx) const;
};

// Throws std::invalid_argument for an inconsistent image (see validateIdImage), a segment requested
// twice, a negative or non-finite text size or priority, or invalid settings. `previous`, when
// given, is the layout of the previous frame (for temporal coherence; any image size).
LabelLayout layoutLabels(const IdImage& image, const std::vector<LabelRequest>& requests,
                         const LabelLayoutSettings& settings = {}, const LabelLayout* previous = nullptr);

// The settings of labels on a screen with `devicePixelRatio` device pixels per logical pixel (the
// window's 3D view and slice views, and the CLI at 1): a segment needs 120 logical px to get a
// label, and every distance is in logical px.
LabelLayoutSettings screenLabelSettings(double devicePixelRatio);

std::string toString(LabelSide side);
std::string toString(DropReason reason);

} // namespace ves
