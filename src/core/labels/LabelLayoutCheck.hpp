#pragma once
// Independent check of the guarantees a label layout promises (see LabelLayout.hpp). layoutLabels
// runs it on every result before returning; tests run it on random inputs.
#include <string>
#include <vector>

#include "core/labels/IdImage.hpp"
#include "core/labels/LabelLayout.hpp"

namespace ves {

enum class LayoutViolationKind {
    NotFinite,            // a coordinate is NaN or infinite
    BoxOutsideImage,      // a box is not entirely inside [0, width] x [0, height]
    BoxesTooClose,        // two boxes closer than the margin
    BoxTouchesHull,       // a box shares a point with the hull polygon
    LeaderTouchesBox,     // a leader shares a point with another label's box
    LeadersTouch,         // two leaders share a point
    LeaderNearAnchor,     // a leader passes closer than the clearance to another label's anchor dot
    LeaderOffBox,         // a leader does not end on its own box's boundary
    AnchorOutsideSegment, // the anchor pixel is outside the image or not a pixel of the segment
    DuplicateSegment      // two labels for one segment
};

struct LayoutViolation {
    LayoutViolationKind kind = LayoutViolationKind::NotFinite;
    int first = -1;  // index into layout.labels
    int second = -1; // the other label involved, or -1
};

// `boxMarginPx`: the least gap between boxes; `anchorClearancePx`: how far every leader must stay
// from the other labels' anchors (the dot's radius plus a margin; 0 checks only that no leader
// touches another's anchor, which LeadersTouch already covers).
std::vector<LayoutViolation> checkLabelLayout(const IdImage& image, const LabelLayout& layout, double boxMarginPx,
                                              double anchorClearancePx = 0.0);
// The same with the margins of the settings the layout was made with.
std::vector<LayoutViolation> checkLabelLayout(const IdImage& image, const LabelLayout& layout,
                                              const LabelLayoutSettings& settings);
std::string toString(const LayoutViolation& violation);

} // namespace ves
