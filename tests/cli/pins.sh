#!/bin/sh
# vesalius-render --pin: pins placed on the surface at viewport points are labelled like the
# structures, their label anchored on the point given (within the pin's disc) and named "N: NOTE";
# the image with pins differs from the one without; a point on the background, a pin without
# labels and a pin on a cross-section are refused with a message.
# Usage: pins.sh VESALIUS_RENDER OUT_DIR
set -eu
render=$1
out=$2
mkdir -p "$out"
fail() { echo "pins: $*" >&2; exit 1; }
common="--phantom --phantom-voxel-mm 4 --size 480x400 --labels-overlay"
"$render" $common --out "$out/plain.png" > /dev/null
"$render" $common --pin "0.42,0.55:Hepatic flexure" --pin 0.5,0.3 --layout-out "$out/layout.json" \
    --out "$out/pins.png" > /dev/null
python3 - "$out/layout.json" "$out/plain.png" "$out/pins.png" <<'PY'
import json, sys
layout = json.load(open(sys.argv[1]))
pins = {l["pin"]: l for l in layout["labels"] if "pin" in l}
assert set(pins) == {1, 2}, f"pin labels placed: {sorted(pins)}"
assert pins[1]["caption"] == "1: Hepatic flexure", pins[1]["caption"]
assert pins[2]["caption"] == "2", pins[2]["caption"]
for n, (x, y) in {1: (0.42, 0.55), 2: (0.5, 0.3)}.items():
    ax, ay = pins[n]["anchor"]
    want = (x * 480, (1 - y) * 400)  # y down in the layout
    assert abs(ax - want[0]) <= 4 and abs(ay - want[1]) <= 4, f"pin {n} anchored at {ax, ay}, not near {want}"
structures = [l for l in layout["labels"] if "pin" not in l]
assert len(structures) >= 10, f"only {len(structures)} structure labels beside the pins"
assert open(sys.argv[2], "rb").read() != open(sys.argv[3], "rb").read(), "the pins changed nothing in the image"
PY
expect() { # EXPECTED ARGS...: fails cleanly saying EXPECTED
    expected=$1
    shift
    if "$render" "$@" > "$out/err.txt" 2>&1; then fail "'$*' succeeded"; fi
    grep -q -F -e "$expected" "$out/err.txt" || fail "'$*' said: $(cat "$out/err.txt")"
}
expect "--pin 0.01,0.99: the view shows no surface there" $common --pin 0.01,0.99:air --out "$out/x.png"
expect "--pin is drawn as a label; add --labels-overlay" --phantom-voxel-mm 8 --pin 0.5,0.5 --out "$out/x.png"
expect "--pin marks a surface of the 3D view" --phantom-voxel-mm 8 --slice axial --labels-overlay --pin 0.5,0.5
expect "--pin needs 2 comma-separated numbers" --pin 0.5:x --labels-overlay
echo "pins: ok"
