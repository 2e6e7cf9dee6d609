#!/usr/bin/env bash
# The whole benchmark suite, one command (issue 6): vesalius-bench (thesis tables, accuracy
# against time, scaling, scene-aware work), the VTK peer side by side, then the plots. Writes
# CSV, Markdown and PNG under docs/benchmarks/ (with --quick under $TMPDIR/vesalius-benchmarks-quick). Installs the Python benchmark packages
# (python3-vtk9, python3-matplotlib, python3-numpy) first; they are never linked into the app.
# Usage: scripts/benchmarks.sh [--quick]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=docs/benchmarks
QUICK=()
# A quick (smoke) run writes to a scratch folder: the tracked figures and plots stay the full run's.
if [ "${1:-}" = "--quick" ]; then
  QUICK=(--quick)
  OUT=${TMPDIR:-/tmp}/vesalius-benchmarks-quick
fi
mkdir -p "$OUT"
[ -x build/bin/vesalius-bench ] || make build
DATA=${VESALIUS_BENCH_DATA:-../shared/data/totalseg-abdomen}
scripts/bench/requirements.sh
# The load section's full-size CT (512 x 512 x 400), made once from the test CT in a scratch folder.
FULL_SIZE=()
if [ ${#QUICK[@]} -eq 0 ] && [ -f "$DATA/ct.nii.gz" ]; then
  FULL=${VESALIUS_BENCH_FULL_SIZE:-${TMPDIR:-/tmp}/vesalius-full-size-ct}
  [ -f "$FULL/labels.nii.gz" ] || /usr/bin/python3 bench/make-full-size-ct.py "$DATA" "$FULL"
  FULL_SIZE=(--full-size "$FULL")
fi
build/bin/vesalius-bench "${QUICK[@]}" --data "$DATA" "${FULL_SIZE[@]}" --out-dir "$OUT"
python3 scripts/bench/vtk_peer.py "${QUICK[@]}" --out-dir "$OUT"
python3 scripts/bench/plots.py "$OUT"
# The real window while dragging (section 7 of docs/BENCHMARKS.md): needs an X server.
INTERACTION=(--seconds 10)
[ -f "$DATA/ct.nii.gz" ] && INTERACTION+=(--ct "$DATA/ct.nii.gz" --labels "$DATA/labels.nii.gz" --classes "$DATA/classes.tsv")
[ ${#QUICK[@]} -gt 0 ] && INTERACTION=(--seconds 2)
xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/vesalius-bench --interaction "${INTERACTION[@]}" | tee "$OUT/interaction.txt"
# The same window on the full-size CT (section 8): its interaction frames and full frame.
if [ ${#FULL_SIZE[@]} -gt 0 ]; then
  xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/vesalius-bench --interaction --seconds 10 \
    --ct "$FULL/ct.nii.gz" --labels "$FULL/labels.nii.gz" --classes "$FULL/classes.tsv" | tee "$OUT/interaction-full-size.txt"
fi
echo "benchmarks written to $OUT"
