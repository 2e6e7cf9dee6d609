#pragma once
// Undo and redo of the structures' visibility (visible, ghosted, hidden), every change the student
// makes counted once: the window records the scene's states after each change (several changes
// in one event, a group ticked in the tree, are one step), and undo or redo gives back the states
// to apply. Plain data, no Qt.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/model/Scene.hpp"

namespace ves {

using VisibilityStates = std::vector<SegmentVisibility>; // per dense segment index

VisibilityStates visibilityOf(const Scene& scene);
// Sets every segment's visibility from `states`; false (and nothing changed) when the sizes differ.
bool applyVisibility(Scene& scene, const VisibilityStates& states);

class VisibilityHistory {
public:
    // At most `maxSteps` (>= 1) steps are kept to undo; the oldest go first.
    explicit VisibilityHistory(std::size_t maxSteps = 200);

    // New data (or a fresh start): `now` is the known state, nothing to undo or redo.
    void reset(VisibilityStates now);
    // The states after a change: a step from the known state when they differ from it (and the
    // redo steps are dropped); returns whether a step was added. States of another size than the
    // known one (other data) reset the history instead.
    bool record(const VisibilityStates& now);

    bool canUndo() const { return !m_undo.empty(); }
    bool canRedo() const { return !m_redo.empty(); }
    std::size_t undoCount() const { return m_undo.size(); }
    std::size_t redoCount() const { return m_redo.size(); }
    // The states before the last step (after the next one undone), which become the known state;
    // nullopt when there is nothing to undo (redo).
    std::optional<VisibilityStates> undo();
    std::optional<VisibilityStates> redo();

private:
    struct Step {
        VisibilityStates before, after;
    };
    std::vector<Step> m_undo, m_redo;
    VisibilityStates m_known;
    std::size_t m_maxSteps;
};

} // namespace ves
