#!/usr/bin/env bash
# Frame-time figures for docs/BENCHMARKS.md until the bench tool (issue 6) exists: medians of
# --frames orbits, all measured in one run on the same machine. Usage: scripts/quick-timings.sh
set -euo pipefail
cd "$(dirname "$0")/.."
R=build/bin/vesalius-render
D=../shared/data/totalseg-abdomen
N=${FRAMES:-20}
SIZE=${SIZE:-256x256}
median() { "$R" --size "$SIZE" --frames "$N" "$@" | awk '/ms_per_frame_median/ {print $2}'; }
row() { local name=$1; shift; printf '| %s | %s |\n' "$name" "$(median "$@")"; }
for data in phantom ct; do
  if [ "$data" = phantom ]; then A=(--phantom); else
    [ -f "$D/ct.nii.gz" ] || continue
    A=(--ct "$D/ct.nii.gz" --labels "$D/labels.nii.gz" --classes "$D/classes.tsv"); fi
  echo "### $data, $SIZE, $(nproc) cores"
  echo "| configuration | ms/frame (median of $N) |"
  echo "| --- | --- |"
  row "front-to-back, Blinn-Phong (default)" "${A[@]}"
  row "front-to-back, no ERT" "${A[@]}" --ert 1
  row "importance-aware, global weight 0 (compiles to front-to-back)" "${A[@]}" --composition importance --weights 0,1,1,1,1,1
  row "importance-aware, segment measure, lens" "${A[@]}" --composition importance --weights 1,0,0,0,1,0 --lens 0.5,0.5,0.3
  row "importance-aware, all measures, lens" "${A[@]}" --composition importance --weights 1,0.5,0.5,0.5,1,0.5 --lens 0.5,0.5,0.3
  row "tone shading" "${A[@]}" --shading tone
  row "no shading" "${A[@]}" --shading none
  row "empty-space skipping off" "${A[@]}" --session <(echo '{"version":1,"settings":{"empty_space_skipping":false}}')
  row "smooth boundaries" "${A[@]}" --session <(echo '{"version":1,"settings":{"smooth_boundaries":true}}')
  row "compute path" "${A[@]}" --path compute
  if [ "$data" = ct ]; then
    row "skin/context, muscles, skeleton hidden" "${A[@]}" --hide 0 --hide "Skeletal system" --hide "Muscular system"
    row "  same, empty-space skipping off" "${A[@]}" --hide 0 --hide "Skeletal system" --hide "Muscular system" --session <(echo '{"version":1,"settings":{"empty_space_skipping":false}}')
  else
    row "skin, fat, muscles, skeleton hidden" "${A[@]}" --hide "Integumentary system" --hide "Skeletal system" --hide "Muscular system"
    row "  same, empty-space skipping off" "${A[@]}" --hide "Integumentary system" --hide "Skeletal system" --hide "Muscular system" --session <(echo '{"version":1,"settings":{"empty_space_skipping":false}}')
  fi
  echo
done
