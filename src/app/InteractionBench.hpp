#pragma once
// What a user feels while dragging the camera (R10, docs/FEATURES.md), measured in the real window:
// synthetic mouse events drag the view for a while, and probe events posted throughout say how
// long an event waits before the window handles it.
#include <string>

#include "core/io/Dataset.hpp"

namespace ves {

struct InteractionFigures {
    // Probe events, during the drag and the 3 s after it (the full frame): posting to delivery.
    double eventLatencyP99Ms = 0.0; // 99th percentile
    double eventLatencyMaxMs = 0.0;
    double dragMsPerFrameMedian = 0.0; // interval between completed frames during the drag, median
    int frames = 0;                    // frames completed during the drag
    int probes = 0;
    double dragResolutionScaleMedian = 0.0; // of the window's resolution, the drag frames' median
    double fullFrameAfterReleaseMs = -1.0;  // release to the full-quality frame shown; -1: not within 3 s
};

// Opens the main window on `spec` at `widthPx` x `heightPx` (logical pixels), waits for its first
// frame, drags the camera for `seconds` (then lets go and probes 3 s more) and returns the figures. Needs a
// QApplication and a display.
InteractionFigures measureInteraction(const DatasetSpec& spec, int widthPx, int heightPx, double seconds);

// `vesalius-bench --interaction [--ct CT --labels L --classes C | --anatomy A] [--seconds S]`:
// prints the figures, the last two lines `event_latency_p99_ms: X` and `drag_ms_per_frame_median: Y`.
int runInteractionBench(int argc, char** argv);

} // namespace ves
