#include "core/model/VisibilityHistory.hpp"

#include <algorithm>
#include <utility>

namespace ves {

VisibilityStates visibilityOf(const Scene& scene)
{
    VisibilityStates states;
    states.reserve(scene.segments.size());
    for (const SegmentState& s : scene.segments)
        states.push_back(s.visibility);
    return states;
}

bool applyVisibility(Scene& scene, const VisibilityStates& states)
{
    if (states.size() != scene.segments.size())
        return false;
    for (std::size_t s = 0; s < states.size(); ++s)
        scene.segments[s].visibility = states[s];
    scene.touch();
    return true;
}

VisibilityHistory::VisibilityHistory(std::size_t maxSteps) : m_maxSteps(std::max<std::size_t>(1, maxSteps)) {}

void VisibilityHistory::reset(VisibilityStates now)
{
    m_undo.clear();
    m_redo.clear();
    m_known = std::move(now);
}

bool VisibilityHistory::record(const VisibilityStates& now)
{
    if (now.size() != m_known.size()) {
        reset(now);
        return false;
    }
    if (now == m_known)
        return false;
    m_undo.push_back({m_known, now});
    if (m_undo.size() > m_maxSteps)
        m_undo.erase(m_undo.begin());
    m_redo.clear();
    m_known = now;
    return true;
}

std::optional<VisibilityStates> VisibilityHistory::undo()
{
    if (m_undo.empty())
        return std::nullopt;
    Step step = std::move(m_undo.back());
    m_undo.pop_back();
    m_known = step.before;
    m_redo.push_back(std::move(step));
    return m_known;
}

std::optional<VisibilityStates> VisibilityHistory::redo()
{
    if (m_redo.empty())
        return std::nullopt;
    Step step = std::move(m_redo.back());
    m_redo.pop_back();
    m_known = step.after;
    m_undo.push_back(std::move(step));
    return m_known;
}

} // namespace ves
