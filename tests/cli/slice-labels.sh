#!/bin/sh
# vesalius-render --slice with --labels-overlay and --layout-out: labels with leader lines around
# the body of an axial slice of the phantom, checked against the slice's own ID map (--idmap-out,
# label values under every pixel): every anchor lies on a pixel of its structure, every box inside
# the image and off the body, the liver's label on the image's left (the patient's right), and the
# image with labels differs from the one without.
# Usage: slice-labels.sh VESALIUS_RENDER OUT_DIR
set -eu
render=$1
out=$2
mkdir -p "$out"
common="--phantom --phantom-voxel-mm 4 --slice axial --size 700x300"
"$render" $common --out "$out/plain.png" --idmap-out "$out/idmap.json" >/dev/null
printed=$("$render" $common --labels-overlay --layout-out "$out/layout.json" --out "$out/labels.png")
printf '%s\n' "$printed"
python3 - "$out/idmap.json" "$out/layout.json" "$out/plain.png" "$out/labels.png" <<'PY'
import json, sys
idmap = json.load(open(sys.argv[1]))
layout = json.load(open(sys.argv[2]))
w, h, label = idmap["width"], idmap["height"], idmap["label"]
assert (layout["width"], layout["height"]) == (w, h), "layout and ID map sizes differ"
placed = layout["labels"]
problems = []
if len(placed) < 4:
    problems.append(f"only {len(placed)} labels placed")
for l in placed:
    ax, ay = int(l["anchor"][0]), int(l["anchor"][1])
    if label[ay * w + ax] != l["label"]:
        problems.append(f"{l['caption']}: anchor ({ax}, {ay}) lies on label {label[ay * w + ax]}, not {l['label']}")
    x0, y0, x1, y1 = l["box"]
    if x0 < 0 or y0 < 0 or x1 > w or y1 > h:
        problems.append(f"{l['caption']}: box {l['box']} outside the {w}x{h} image")
    # Off the body: no labelled pixel under the box's corners and centre.
    for px, py in ((x0, y0), (x1 - 1, y0), (x0, y1 - 1), (x1 - 1, y1 - 1), ((x0 + x1) / 2, (y0 + y1) / 2)):
        if label[int(py) * w + int(px)] != 0:
            problems.append(f"{l['caption']}: box {l['box']} covers a structure at ({int(px)}, {int(py)})")
            break
liver = [l for l in placed if l["caption"] == "Liver"]
if not liver:
    problems.append("no label for the liver")
elif not liver[0]["anchor"][0] < w / 2:
    problems.append(f"the liver's anchor {liver[0]['anchor']} is not on the image's left (the patient's right)")
if open(sys.argv[3], "rb").read() == open(sys.argv[4], "rb").read():
    problems.append("the image with labels is the image without them")
for p in problems:
    print("FAIL:", p)
sys.exit(1 if problems else 0)
PY
echo "slice-labels: ok"
