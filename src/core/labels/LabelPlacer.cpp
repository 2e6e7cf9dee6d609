// Label placement: sides for the candidates (a left/right split along x, then rows for what the
// columns cannot hold), their order along each side and the spreading of their boxes.
#include "core/labels/LabelPlacer.hpp"

#include <algorithm>
#include <cmath>

#include "core/labels/IntervalSpreading.hpp"

namespace ves::detail {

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

namespace {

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

} // namespace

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

} // namespace ves::detail
