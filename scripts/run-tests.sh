#!/usr/bin/env bash
# Runs the whole suite headless: GPU tests on EGL (surfaceless Mesa), GUI tests under xvfb-run.
#
# One exception to "a failure fails the run": LeakSanitizer's own stop-the-world tracer sometimes
# crashes at process exit ("Tracer caught signal 11", google/sanitizers#1353), after the test has
# passed and before any leak is looked for (under load it hit 2 of ~90 GL programs in one run).
# A test that failed only that way is run again, up to twice; any other failure, or the crash on
# every try, fails the run.
set -euo pipefail
preset=${1:-strict}
export LC_NUMERIC=${LC_NUMERIC:-}
build_dir=$(dirname "$0")/../$([ "$preset" = sanitize ] && echo build-sanitize || echo build)
run_ctest() {
    # One X server for the whole run; the GUI tests use the xcb platform on it.
    xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset "$preset" -j "$(nproc)" --timeout 600 "$@"
}
if run_ctest; then
    exit 0
fi
for attempt in 1 2; do
    tracer_crashes=$(python3 "$(dirname "$0")/lsan-tracer-crashes.py" "$build_dir/Testing/Temporary") || exit 1
    echo "run-tests: LeakSanitizer's tracer crashed at exit in: ${tracer_crashes//|/, }; running those again ($attempt of 2)"
    if run_ctest -R "^(${tracer_crashes})\$"; then
        exit 0
    fi
done
exit 1
