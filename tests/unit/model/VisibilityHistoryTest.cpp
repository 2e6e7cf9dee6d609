// VisibilityHistory: steps recorded from the states after each change, undone and redone in order,
// against sequences written out by hand; the hard cases: no change, a new branch after undo, the
// step limit, states of another size, applying to a scene of another size.
#include <gtest/gtest.h>

#include "core/model/VisibilityHistory.hpp"

using namespace ves;

namespace {

constexpr SegmentVisibility V = SegmentVisibility::Visible, G = SegmentVisibility::Ghosted,
                            H = SegmentVisibility::Hidden;

} // namespace

TEST(VisibilityHistory, UndoAndRedoWalkTheStepsInOrder)
{
    VisibilityHistory history;
    history.reset({V, V, V});
    EXPECT_FALSE(history.canUndo());
    EXPECT_FALSE(history.record({V, V, V})); // nothing changed: no step
    EXPECT_TRUE(history.record({V, H, V}));
    EXPECT_TRUE(history.record({G, H, V}));
    EXPECT_EQ(history.undoCount(), 2u);
    EXPECT_EQ(history.undo(), (VisibilityStates{V, H, V}));
    EXPECT_EQ(history.undo(), (VisibilityStates{V, V, V}));
    EXPECT_FALSE(history.undo());
    EXPECT_EQ(history.redoCount(), 2u);
    EXPECT_EQ(history.redo(), (VisibilityStates{V, H, V}));
    // Applying what undo gave is no new step: the history knows that state already.
    EXPECT_FALSE(history.record({V, H, V}));
    EXPECT_TRUE(history.canRedo());
    // A new change after an undo drops the steps that were undone.
    EXPECT_TRUE(history.record({V, H, H}));
    EXPECT_FALSE(history.canRedo());
    EXPECT_EQ(history.undo(), (VisibilityStates{V, H, V}));
    EXPECT_EQ(history.undo(), (VisibilityStates{V, V, V}));
    EXPECT_FALSE(history.canUndo());
}

TEST(VisibilityHistory, KeepsAtMostTheLimitAndResetsOnOtherData)
{
    VisibilityHistory history(2);
    history.reset({V});
    history.record({H});
    history.record({G});
    history.record({V});
    EXPECT_EQ(history.undoCount(), 2u); // the oldest step (V -> H) went
    EXPECT_EQ(history.undo(), (VisibilityStates{G}));
    EXPECT_EQ(history.undo(), (VisibilityStates{H}));
    EXPECT_FALSE(history.undo());
    // States of another size are other data: a fresh start, no step.
    EXPECT_FALSE(history.record({V, V}));
    EXPECT_FALSE(history.canUndo());
    EXPECT_FALSE(history.canRedo());
    EXPECT_TRUE(history.record({V, H}));
    VisibilityHistory zero(0); // at least one step is kept
    zero.reset({V});
    zero.record({H});
    EXPECT_TRUE(zero.canUndo());
}

TEST(VisibilityHistory, ScenesGiveAndTakeTheirStates)
{
    Scene scene;
    scene.segments.resize(3);
    scene.segments[1].visibility = H;
    EXPECT_EQ(visibilityOf(scene), (VisibilityStates{V, H, V}));
    const std::uint64_t revision = scene.revision;
    EXPECT_TRUE(applyVisibility(scene, {G, V, H}));
    EXPECT_EQ(visibilityOf(scene), (VisibilityStates{G, V, H}));
    EXPECT_NE(scene.revision, revision); // the views render again
    EXPECT_FALSE(applyVisibility(scene, {V, V}));
    EXPECT_EQ(visibilityOf(scene), (VisibilityStates{G, V, H}));
}
