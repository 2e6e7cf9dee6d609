#!/usr/bin/env bash
# Regenerates the pictures of docs/RENDERING.md with the headless renderer (make build first).
set -euo pipefail
cd "$(dirname "$0")/.."
R=build/bin/vesalius-render
OUT=docs/rendering
D=../shared/data/totalseg-abdomen
mkdir -p "$OUT"
S="--size 384x384"
run() { "$R" $S "$@" >/dev/null; }

# Shading: Blinn-Phong and tone on the phantom.
run --phantom --shading blinn-phong --out "$OUT/phantom-blinn-phong.png"
run --phantom --shading tone --out "$OUT/phantom-tone.png"
run --phantom --shading none --out "$OUT/phantom-unshaded.png"
# Ghosting: skin visible vs the default (skin ghosted, fat hidden), muscles ghosted.
run --phantom --show skin --show "subcutaneous fat" --out "$OUT/phantom-skin.png"
run --phantom --ghost "muscular system" --ghost "skeletal system" --out "$OUT/phantom-ghosted.png"
# Importance-aware composition through the focus lens, measure by measure.
LENS="--composition importance --lens 0.45,0.62,0.22"
run --phantom $LENS --weights 1,0,0,0,1,0 --importance heart=10 --importance liver=6 --out "$OUT/phantom-lens-segment.png"
run --phantom $LENS --weights 1,4,0,0,0,0 --out "$OUT/phantom-lens-intensity.png"
run --phantom $LENS --weights 1,0,4,0,0,0 --out "$OUT/phantom-lens-gradient.png"
run --phantom $LENS --weights 1,0,0,6,0,0 --out "$OUT/phantom-lens-silhouette.png"
run --phantom $LENS --weights 1,0,0,0,1,3 --importance heart=10 --out "$OUT/phantom-lens-background.png"
run --phantom --darkening 8 --out "$OUT/phantom-darkening.png"
# Labels (L1, L2): textbook figure of the phantom, the selected structure highlighted, Latin captions.
run --phantom --size 800x600 --shading tone --labels-overlay --select liver --out "$OUT/phantom-labels.png"
run --phantom --size 800x600 --shading tone --labels-overlay --language la --out "$OUT/phantom-labels-latin.png"
if [ -f "$D/ct.nii.gz" ]; then
  CT="--ct $D/ct.nii.gz --labels $D/labels.nii.gz --classes $D/classes.tsv"
  run $CT --out "$OUT/ct-front.png"
  run $CT --shading tone --out "$OUT/ct-tone.png"
  run $CT --samples-per-voxel 2 --out "$OUT/ct-staircase.png"
  run $CT --samples-per-voxel 2 --session <(echo '{"version": 1, "settings": {"smooth_boundaries": true}}') --out "$OUT/ct-smooth.png"
  run $CT --composition importance --lens 0.5,0.6,0.25 --weights 1,0,0,0,1,0 --importance liver=8 \
      --importance "Kidney (right)=8" --importance "Kidney (left)=8" --importance pancreas=8 --out "$OUT/ct-lens.png"
  run $CT --hide 0 --hide "Skeletal system" --hide "Muscular system" --out "$OUT/ct-organs.png"
  run $CT --size 800x600 --shading tone --labels-overlay --out "$OUT/ct-labels-front.png"
  run $CT --size 800x600 --shading tone --labels-overlay --view left --out "$OUT/ct-labels-side.png"
fi
echo "wrote $OUT"
