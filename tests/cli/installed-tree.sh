#!/bin/sh
# `cmake --install` gives a tree that runs on its own: the programs, the probe in libexec, the
# desktop files, the man pages; the installed vesalius-render, started from / with no path into the build or
# source tree, prints the version, renders the phantom, and opens a VTI CT through the installed
# probe (VTK's reader runs only in the probe, so a missing probe would fail the load).
# Usage: installed-tree.sh BUILD_DIR WORK_DIR VERSION
set -eu
build=$1
work=$2
version=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"

failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
for f in bin/vesalius bin/vesalius-render libexec/vesalius/vesalius-probe \
    share/applications/org.vesalius.Vesalius.desktop share/metainfo/org.vesalius.Vesalius.metainfo.xml \
    share/mime/packages/org.vesalius.Vesalius.xml share/icons/hicolor/scalable/apps/org.vesalius.Vesalius.svg \
    share/icons/hicolor/48x48/apps/org.vesalius.Vesalius.png share/icons/hicolor/128x128/apps/org.vesalius.Vesalius.png \
    share/icons/hicolor/256x256/apps/org.vesalius.Vesalius.png share/man/man1/vesalius.1.gz \
    share/man/man1/vesalius-render.1.gz; do
    [ -f "$prefix/$f" ] || fail "not installed: $f"
done
for f in bin/vesalius-probe bin/vesalius-bench; do
    [ ! -e "$prefix/$f" ] || fail "installed but should not be: $f"
done
# The build tree's RUNPATH is dropped on install: nothing points back into the build.
if readelf -d "$prefix/bin/vesalius-render" | grep -E 'R(UN)?PATH' | grep -q "$build"; then
    fail "the installed vesalius-render keeps a RUNPATH into the build tree"
fi

# A 4 x 3 x 2 VTI CT of 24 int16 voxels of 100.
sh "$(dirname "$0")/small-vti.sh" "$work/ct.vti"

render=$prefix/bin/vesalius-render
cd /
out=$(env -u VES_SHADER_DIR "$render" --version) || fail "--version failed"
[ "$out" = "Vesalius $version" ] || fail "--version printed '$out', not 'Vesalius $version'"
env -u VES_SHADER_DIR "$render" --phantom --phantom-voxel-mm 4 --size 64x64 --out "$work/phantom.png" \
    || fail "the installed vesalius-render did not render the phantom"
[ -s "$work/phantom.png" ] || fail "no phantom image"
env -u VES_SHADER_DIR "$render" --ct "$work/ct.vti" --size 32x32 --out "$work/vti.png" 2>"$work/vti.err" \
    || fail "the installed vesalius-render did not open a VTI: $(cat "$work/vti.err")"
! grep -q "without crash isolation" "$work/vti.err" || fail "the installed probe was not found: $(cat "$work/vti.err")"
out=$(env -u VES_SHADER_DIR "$prefix/bin/vesalius" --version) || fail "vesalius --version failed"
[ "$out" = "Vesalius $version" ] || fail "vesalius --version printed '$out'"

[ $failures -eq 0 ] || exit 1
echo "installed tree under $prefix runs on its own"
