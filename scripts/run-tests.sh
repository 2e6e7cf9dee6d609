#!/usr/bin/env bash
# Runs the whole suite headless: GPU tests on EGL (surfaceless Mesa), GUI tests under xvfb-run.
set -euo pipefail
preset=${1:-strict}
export LC_NUMERIC=${LC_NUMERIC:-}
# One X server for the whole run; the GUI tests use the xcb platform on it.
exec xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset "$preset" -j "$(nproc)" --timeout 600
