#!/bin/sh
# Renders the hicolor PNG sizes of the icon from its SVG (rsvg-convert, from librsvg2-bin); the
# PNGs are committed, so the build needs no SVG renderer. Run after editing the SVG.
set -eu
cd "$(dirname "$0")"
for size in 48 128 256; do
    mkdir -p "${size}x${size}"
    rsvg-convert -w "$size" -h "$size" org.vesalius.Vesalius.svg -o "${size}x${size}/org.vesalius.Vesalius.png"
done
