#!/bin/sh
# vesalius-render --anatomy-out (issue 17): the effective anatomy description of a TotalSegmentator
# data set (a small CT, a label map and a class list) carries the descriptions and the German
# captions and the states of --hide; loaded back with --anatomy it is written out unchanged; an
# unwritable path is a clear error. Usage: anatomy-out.sh VESALIUS_RENDER OUT_DIR
set -u
render=$1
dir=$2/anatomy-out
rm -rf "$dir"
mkdir -p "$dir"
fail() {
    echo "anatomy-out: $*" >&2
    exit 1
}

sh "$(dirname "$0")/small-vti.sh" "$dir/ct.vti" || fail "cannot write the CT"
# The label map on the CT's 4 x 3 x 2 grid: liver (5) and spleen (1).
{
    printf '<?xml version="1.0"?>\n<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">\n'
    printf '<ImageData WholeExtent="0 3 0 2 0 1" Origin="0 0 0" Spacing="1 1 1">\n<Piece Extent="0 3 0 2 0 1">\n'
    printf '<PointData Scalars="labels">\n<DataArray type="UInt8" Name="labels" format="ascii">\n'
    printf '5 5 5 0 1 1 0 0 5 5 0 0 0 0 0 0 1 1 0 0 0 0 0 0\n'
    printf '</DataArray>\n</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n'
} >"$dir/labels.vti"
printf '1\tspleen\n5\tliver\n' >"$dir/classes.tsv"

"$render" --ct "$dir/ct.vti" --labels "$dir/labels.vti" --classes "$dir/classes.tsv" --hide spleen \
    --anatomy-out "$dir/first.xml" >"$dir/first.log" 2>&1 || { cat "$dir/first.log"; fail "the first export failed"; }
grep -q 'wrote .*first.xml (2 structures)' "$dir/first.log" || { cat "$dir/first.log"; fail "no 'wrote' line"; }
grep -q '<caption lang="de">Leber</caption>' "$dir/first.xml" || fail "no German caption of the liver"
grep -q '<info>The largest internal organ' "$dir/first.xml" || fail "no description of the liver"
grep -q '<synonym lang="sv">' "$dir/first.xml" || fail "no Swedish synonyms"
grep -q '<state>hidden</state>' "$dir/first.xml" || fail "the spleen hidden by --hide is not hidden"
grep -q '<name lang="de">Verdauungssystem</name>' "$dir/first.xml" || fail "no German group name"

# Loaded back as the anatomy of the same data, and written again: the same document.
"$render" --ct "$dir/ct.vti" --labels "$dir/labels.vti" --anatomy "$dir/first.xml" \
    --anatomy-out "$dir/second.xml" >"$dir/second.log" 2>&1 || { cat "$dir/second.log"; fail "the second export failed"; }
cmp "$dir/first.xml" "$dir/second.xml" || fail "the description changed on the round trip"

# An unwritable path: exit 1 with a message naming the option, the path and what to do.
"$render" --ct "$dir/ct.vti" --labels "$dir/labels.vti" --classes "$dir/classes.tsv" \
    --anatomy-out "$dir/no-such-folder/out.xml" >"$dir/bad.log" 2>&1
rc=$?
[ "$rc" -eq 1 ] || { cat "$dir/bad.log"; fail "an unwritable path exits $rc, not 1"; }
grep -q -- "--anatomy-out: .*no-such-folder/out.xml: could not save" "$dir/bad.log" || { cat "$dir/bad.log"; fail "unclear message"; }
grep -q "folder you can write to" "$dir/bad.log" || { cat "$dir/bad.log"; fail "the message says not what to do"; }
echo "anatomy-out: ok"
