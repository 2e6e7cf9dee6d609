#include "core/labels/LabelLayout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "core/labels/ConvexHull.hpp"
#include "core/labels/IntervalSpreading.hpp"
#include "core/labels/LabelLayoutCheck.hpp"
#include "core/labels/SegmentAnchors.hpp"

namespace ves {

namespace {

constexpr std::size_t kSides = 4;
constexpr int kNoSide = -1;
constexpr int kClearanceRounds = 16; // rounds of pushing leaders off other labels' anchors
constexpr int kSettleRounds = 3;     // re-placements against the frame's own layout

int sideIndex(LabelSide side)
{
    return static_cast<int>(side);
}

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
bool moreImportant(const Candidate& a, const Candidate& b)
{
    if (a.selected != b.selected)
        return a.selected;
    if (a.priority != b.priority)
        return a.priority > b.priority;
    if (a.areaPx != b.areaPx)
        return a.areaPx > b.areaPx;
    return a.segment < b.segment;
}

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

bool fits(const Candidate& c, int side, const Frame& f)
{
    const RectPx& vp = f.viewportPx;
    switch (side) {
    case 0:
        return f.columnLineLeftPx - c.sizePx.x >= vp.min.x && c.sizePx.y <= vp.height();
    case 1:
        return f.columnLineRightPx + c.sizePx.x <= vp.max.x && c.sizePx.y <= vp.height();
    case 2:
        return f.rowLineTopPx - c.sizePx.y >= vp.min.y && c.sizePx.x <= f.rowHiPx - f.rowLoPx;
    default:
        return f.rowLineBottomPx + c.sizePx.y <= vp.max.y && c.sizePx.x <= f.rowHiPx - f.rowLoPx;
    }
}

// Extent (px) along the side needed by a set of boxes: sizes plus margins between them.
double extentPx(const std::vector<int>& members, const std::vector<Candidate>& cands, int side, double marginPx)
{
    double sum = 0.0;
    for (int i : members)
        sum += (side < 2 ? cands[static_cast<std::size_t>(i)].sizePx.y : cands[static_cast<std::size_t>(i)].sizePx.x) +
               marginPx;
    return members.empty() ? 0.0 : sum - marginPx;
}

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

void Placer::assignSides(const std::vector<int>& active, Placement& p)
{
    const double margin = m_frame.marginPx;
    const double hullW = std::max(m_frame.hullBoxPx.width(), 1.0), hullH = std::max(m_frame.hullBoxPx.height(), 1.0);
    const glm::dvec2 centre = m_frame.hullCentrePx;
    // Preferred column per label: by anchor x against the hull centre, kept from the previous
    // layout while the anchor is within the hysteresis band.
    std::vector<int> byX = active;
    std::sort(byX.begin(), byX.end(), [this](int a, int b) {
        const Candidate &ca = cand(a), &cb = cand(b);
        if (ca.anchorPx.x != cb.anchorPx.x)
            return ca.anchorPx.x < cb.anchorPx.x;
        if (ca.anchorPx.y != cb.anchorPx.y)
            return ca.anchorPx.y < cb.anchorPx.y;
        return ca.segment < cb.segment;
    });
    const std::size_t n = byX.size();
    std::vector<int> preferred(n);
    std::size_t geometricSplit = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Candidate& c = cand(byX[i]);
        const int geometric = c.anchorPx.x < centre.x ? 0 : 1;
        geometricSplit += geometric == 0;
        const bool keep = (c.previousSide == 0 || c.previousSide == 1) &&
                          std::abs(c.anchorPx.x - centre.x) < m_settings.sideHysteresis * hullW;
        preferred[i] = keep ? c.previousSide : geometric;
    }
    // Left/right split at one position along x (so left leaders stay left of right leaders and
    // the two columns' leaders cannot cross), chosen to disagree with as few preferences as
    // possible; ties go to the split closest to the geometric one.
    std::size_t split = 0;
    {
        std::size_t rightsBefore = 0;
        std::size_t leftsFrom = static_cast<std::size_t>(std::count(preferred.begin(), preferred.end(), 0));
        std::size_t bestCost = static_cast<std::size_t>(-1);
        for (std::size_t k = 0; k <= n; ++k) {
            if (k > 0) {
                rightsBefore += preferred[k - 1] == 1;
                leftsFrom -= preferred[k - 1] == 0;
            }
            const std::size_t cost =
                (rightsBefore + leftsFrom) * (n + 1) + (k > geometricSplit ? k - geometricSplit : geometricSplit - k);
            if (cost < bestCost) {
                bestCost = cost;
                split = k;
            }
        }
    }
    std::array<std::vector<int>, 2> column; // in x order
    std::vector<int> pending;               // for the rows
    for (std::size_t i = 0; i < n; ++i) {
        const int want = i < split ? 0 : 1;
        if (fits(cand(byX[i]), want, m_frame))
            column[static_cast<std::size_t>(want)].push_back(byX[i]);
        else if (fits(cand(byX[i]), 1 - want, m_frame))
            column[static_cast<std::size_t>(1 - want)].push_back(byX[i]);
        else
            pending.push_back(byX[i]);
    }
    // Column capacity: move the label nearest the split to the other column while that has room,
    // else send the least important label to the rows.
    const double capacity = m_frame.viewportPx.height();
    for (int guard = 0; guard < static_cast<int>(4 * n + 4); ++guard) {
        const bool overL = extentPx(column[0], m_cands, 0, margin) > capacity;
        const bool overR = extentPx(column[1], m_cands, 1, margin) > capacity;
        if (!overL && !overR)
            break;
        const std::size_t from = overL ? 0 : 1, to = 1 - from;
        std::vector<int>& src = column[from];
        if (src.empty())
            break; // cannot happen with a non-empty viewport; defensive
        const int edge = from == 0 ? src.back() : src.front();
        const double need = cand(edge).sizePx.y + (column[to].empty() ? 0.0 : margin);
        if (fits(cand(edge), static_cast<int>(to), m_frame) &&
            extentPx(column[to], m_cands, static_cast<int>(to), margin) + need <= capacity) {
            src.erase(std::find(src.begin(), src.end(), edge));
            if (to == 0)
                column[0].push_back(edge);
            else
                column[1].insert(column[1].begin(), edge);
            continue;
        }
        auto least =
            std::min_element(src.begin(), src.end(), [this](int a, int b) { return moreImportant(cand(b), cand(a)); });
        pending.push_back(*least);
        src.erase(least);
    }
    p.order[0] = column[0];
    p.order[1] = column[1];
    // Rows span the whole viewport width, filled most important first. A row box reaching into
    // a column's corner may clash with a column box or leader; the final check then drops the
    // less important of the two (restricting rows to between the columns would lose wide labels
    // that only fit a row, the selected one included).
    m_frame.rowLoPx = m_frame.viewportPx.min.x;
    m_frame.rowHiPx = m_frame.viewportPx.max.x;
    std::sort(pending.begin(), pending.end(), [this](int a, int b) { return moreImportant(cand(a), cand(b)); });
    const double rowCapacity = m_frame.rowHiPx - m_frame.rowLoPx;
    for (int i : pending) {
        const Candidate& c = cand(i);
        int want = c.anchorPx.y < centre.y ? 2 : 3;
        if ((c.previousSide == 2 || c.previousSide == 3) &&
            std::abs(c.anchorPx.y - centre.y) < m_settings.sideHysteresis * hullH)
            want = c.previousSide;
        bool placed = false;
        for (int side : {want, 5 - want}) {
            std::vector<int>& row = p.order[static_cast<std::size_t>(side)];
            const double need = c.sizePx.x + (row.empty() ? 0.0 : margin);
            if (fits(c, side, m_frame) && extentPx(row, m_cands, side, margin) + need <= rowCapacity) {
                row.push_back(i);
                placed = true;
                break;
            }
        }
        if (!placed)
            p.overflow.push_back(i);
    }
    for (std::size_t s = 0; s < kSides; ++s)
        for (int i : p.order[s])
            p.sideOf[static_cast<std::size_t>(i)] = static_cast<int>(s);
}

// Order along a side: by the previous box centre for labels that were on this side before (keeps
// their order), else by the anchor, along the side's axis.
void Placer::orderSide(int side, Placement& p) const
{
    const int axis = side < 2 ? 1 : 0;
    const auto key = [this, side, axis](int i) {
        const Candidate& c = cand(i);
        return c.previousSide == side ? c.previousCentrePx[axis] : c.anchorPx[axis];
    };
    std::vector<int>& members = p.order[static_cast<std::size_t>(side)];
    std::sort(members.begin(), members.end(), [&](int a, int b) {
        const double ka = key(a), kb = key(b);
        if (ka != kb)
            return ka < kb;
        return cand(a).segment < cand(b).segment;
    });
}

// Boxes and leader ends of one side from its order. False when the boxes do not fit.
bool Placer::spreadSide(int side, Placement& p) const
{
    const std::vector<int>& members = p.order[static_cast<std::size_t>(side)];
    if (members.empty())
        return true;
    const int axis = side < 2 ? 1 : 0;
    const double w = std::clamp(m_settings.coherenceWeight, 0.0, 1.0);
    std::vector<double> desired, sizes;
    desired.reserve(members.size());
    sizes.reserve(members.size());
    for (int i : members) {
        const Candidate& c = cand(i);
        // New on this side: level with the anchor. Kept: where the previous box was, moved as far
        // as the anchor moved, and from there towards the anchor by at most (1 - w) times that
        // motion. A still anchor keeps its box exactly where it was.
        double target = c.anchorPx[axis];
        if (c.previousSide == side) {
            const double followed = c.previousCentrePx[axis] + (c.anchorPx[axis] - c.previousAnchorPx[axis]);
            const double limit = (1.0 - w) * glm::length(c.anchorPx - c.previousAnchorPx);
            target = followed + std::clamp(c.anchorPx[axis] - followed, -limit, limit);
        }
        desired.push_back(target + p.shiftPx[static_cast<std::size_t>(i)]);
        sizes.push_back(c.sizePx[axis]);
    }
    const double lo = axis == 1 ? m_frame.viewportPx.min.y : m_frame.rowLoPx;
    const double hi = axis == 1 ? m_frame.viewportPx.max.y : m_frame.rowHiPx;
    const std::vector<double> starts = spreadInterval(desired, sizes, m_frame.marginPx, lo, hi);
    if (starts.empty())
        return false;
    for (std::size_t k = 0; k < members.size(); ++k) {
        const std::size_t i = static_cast<std::size_t>(members[k]);
        const glm::dvec2 size = m_cands[i].sizePx;
        RectPx& box = p.boxPx[i];
        switch (side) {
        case 0:
            box = {{m_frame.columnLineLeftPx - size.x, starts[k]}, {m_frame.columnLineLeftPx, starts[k] + size.y}};
            p.leaderEndPx[i] = {box.max.x, box.centre().y};
            break;
        case 1:
            box = {{m_frame.columnLineRightPx, starts[k]}, {m_frame.columnLineRightPx + size.x, starts[k] + size.y}};
            p.leaderEndPx[i] = {box.min.x, box.centre().y};
            break;
        case 2:
            box = {{starts[k], m_frame.rowLineTopPx - size.y}, {starts[k] + size.x, m_frame.rowLineTopPx}};
            p.leaderEndPx[i] = {box.centre().x, box.max.y};
            break;
        default:
            box = {{starts[k], m_frame.rowLineBottomPx}, {starts[k] + size.x, m_frame.rowLineBottomPx + size.y}};
            p.leaderEndPx[i] = {box.centre().x, box.min.y};
            break;
        }
    }
    return true;
}

// Swaps the order of two labels of one side whose leaders cross and re-spreads the side, until
// no two leaders of a side cross or the swap budget is spent. (Leaders of the left and right
// columns cannot cross thanks to the x split; other crossings are left to the final check.)
void Placer::untangle(Placement& p) const
{
    for (int swaps = 0; swaps < m_settings.maxUntangleSwaps; ++swaps) {
        bool swapped = false;
        for (std::size_t s = 0; s < kSides && !swapped; ++s) {
            std::vector<int>& members = p.order[s];
            for (std::size_t a = 0; a < members.size() && !swapped; ++a)
                for (std::size_t b = a + 1; b < members.size() && !swapped; ++b) {
                    const std::size_t i = static_cast<std::size_t>(members[a]);
                    const std::size_t j = static_cast<std::size_t>(members[b]);
                    if (segmentsIntersect(m_cands[i].anchorPx, p.leaderEndPx[i], m_cands[j].anchorPx,
                                          p.leaderEndPx[j])) {
                        std::swap(members[a], members[b]);
                        spreadSide(static_cast<int>(s), p);
                        swapped = true;
                    }
                }
        }
        if (!swapped)
            return;
    }
}

// A leader that passes closer than the clearance to another label's anchor is turned away from it
// by moving its box along its side (its anchor end stays). For a leader from anchor a to the end
// (X, E) on its side's line (coordinates across and along the side, relative to a: dx = X - a,
// u = E - a), a dot q = (qx, qy) lies within the clearance c of the leader's line when
// (dx qy - u qx)^2 < c^2 (dx^2 + u^2), i.e. for u strictly between
// dx (qx qy -+ c sqrt(qx^2 + qy^2 - c^2)) / (qx^2 - c^2) (where |qx| > c, the dot on the way to the
// side). The end goes to the nearer edge of the union of these intervals around it (the same edge
// in later rounds), through a shift of the box's desired position, and the side is spread again.
// A few rounds; what remains (dots next to the anchor, a box held by the view's edge or its
// neighbours) is left to the final check.
bool Placer::clearAnchors(Placement& p) const
{
    const double clearance = m_settings.anchorClearancePx;
    bool movedAny = false;
    if (clearance <= 0.0)
        return movedAny;
    std::vector<double> direction(m_cands.size(), 0.0); // -1 / +1 once a label was pushed
    for (int round = 0; round < kClearanceRounds; ++round) {
        std::array<bool, kSides> moved{};
        for (std::size_t s = 0; s < kSides; ++s) {
            const int along = s < 2 ? 1 : 0, across = 1 - along;
            for (int i : p.order[s]) {
                const std::size_t ui = static_cast<std::size_t>(i);
                const glm::dvec2 a = m_cands[ui].anchorPx, e = p.leaderEndPx[ui];
                const double dx = e[across] - a[across], u = e[along] - a[along];
                const double c = clearance + 0.25;
                // Most leaders are clear: a cheap test (no root) before the intervals.
                bool near = false;
                for (const std::vector<int>& others : p.order)
                    for (int j : others) {
                        const glm::dvec2 q = m_cands[static_cast<std::size_t>(j)].anchorPx - a;
                        const double qx = q[across], qy = q[along], cross = dx * qy - u * qx;
                        near = near || (j != i && qx * dx > 0.0 && std::abs(qx) > c && std::abs(qx) < std::abs(dx) &&
                                        cross * cross < c * c * (dx * dx + u * u));
                    }
                if (!near)
                    continue;
                std::vector<std::pair<double, double>> forbidden; // intervals of u
                for (const std::vector<int>& others : p.order)
                    for (int j : others) {
                        if (j == i)
                            continue;
                        const glm::dvec2 q = m_cands[static_cast<std::size_t>(j)].anchorPx - a;
                        const double qx = q[across], qy = q[along];
                        if (qx * dx <= 0.0 || std::abs(qx) <= c || std::abs(qx) >= std::abs(dx))
                            continue;
                        const double root = c * std::sqrt(qx * qx + qy * qy - c * c);
                        const double u1 = dx * (qx * qy - root) / (qx * qx - c * c);
                        const double u2 = dx * (qx * qy + root) / (qx * qx - c * c);
                        forbidden.emplace_back(std::min(u1, u2), std::max(u1, u2));
                    }
                if (forbidden.empty())
                    continue;
                // The connected stretch of forbidden positions around u, if any.
                std::sort(forbidden.begin(), forbidden.end());
                double lo = 0.0, hi = 0.0;
                bool inside = false;
                for (const auto& [from, to] : forbidden) {
                    if (inside && from <= hi) {
                        hi = std::max(hi, to);
                        continue;
                    }
                    if (inside)
                        break;
                    if (from < u && u < to) {
                        lo = from;
                        hi = to;
                        inside = true;
                    }
                }
                if (!inside)
                    continue;
                double& dir = direction[ui];
                if (dir == 0.0)
                    dir = u - lo <= hi - u ? -1.0 : 1.0;
                p.shiftPx[ui] += (dir < 0.0 ? lo - 0.5 : hi + 0.5) - u;
                moved[s] = true;
            }
        }
        // Re-spread; stop when nothing moved any more (boxes held by the view's edge or their
        // neighbours).
        const std::vector<glm::dvec2> endsBefore = p.leaderEndPx;
        for (std::size_t s = 0; s < kSides; ++s)
            if (moved[s])
                spreadSide(static_cast<int>(s), p);
        double progressPx = 0.0;
        for (std::size_t i = 0; i < endsBefore.size(); ++i)
            progressPx = std::max(progressPx, glm::length(p.leaderEndPx[i] - endsBefore[i]));
        if (progressPx < 0.01)
            return movedAny;
        movedAny = true;
    }
    return movedAny;
}

Placement Placer::place(const std::vector<int>& active)
{
    Placement p;
    p.boxPx.assign(m_cands.size(), RectPx{});
    p.leaderEndPx.assign(m_cands.size(), glm::dvec2(0.0));
    p.sideOf.assign(m_cands.size(), kNoSide);
    p.shiftPx.assign(m_cands.size(), 0.0);
    if (active.empty())
        return p;
    assignSides(active, p);
    for (int side = 0; side < static_cast<int>(kSides); ++side) {
        orderSide(side, p);
        // Capacity was checked, so this only fails on rounding; then shed the least important.
        while (!spreadSide(side, p)) {
            std::vector<int>& members = p.order[static_cast<std::size_t>(side)];
            auto least = std::min_element(members.begin(), members.end(),
                                          [this](int a, int b) { return moreImportant(cand(b), cand(a)); });
            p.sideOf[static_cast<std::size_t>(*least)] = kNoSide;
            p.overflow.push_back(*least);
            members.erase(least);
        }
    }
    untangle(p);
    if (clearAnchors(p))
        untangle(p);
    return p;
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
        if (static_cast<double>(a.areaPx) < minArea && !requests[r].selected) {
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
