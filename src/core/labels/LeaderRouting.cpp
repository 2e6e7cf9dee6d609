// Leader routing of a placement: untangling crossing leaders of one side and turning leaders away
// from other labels' anchors.
#include "core/labels/LabelPlacer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ves::detail {

namespace {

constexpr int kClearanceRounds = 16; // rounds of pushing leaders off other labels' anchors

} // namespace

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

} // namespace ves::detail
