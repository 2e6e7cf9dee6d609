#!/usr/bin/env bash
# Regenerates the screenshots of docs/USER_GUIDE.md from the real window (make build first):
# the window runs its guide tour on the phantom in a virtual X display and saves each step.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/guide
xvfb-run -a -s "-screen 0 1400x900x24" build/bin/vesalius --guide-screenshots docs/guide
echo "wrote docs/guide"
