#!/bin/sh
# vesalius-render loads a data set through the crash-isolating probe (core/io/DatasetProbe): a
# reader crash is a message and exit status 1, never a signal. The crash is injected into the
# probe with VES_PROBE_CRASH_FOR_TESTS=1, on a small valid VTI CT (VTK's reader) that renders
# without it; the phantom has no reader, and a MetaImage CT is decoded by our own code: both render
# even so (no probe runs for them).
# Usage: reader-crash.sh VESALIUS_RENDER WORK_DIR
render=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
# A 4 x 3 x 2 CT of 24 int16 voxels of 100: as VTI and as MetaImage.
sh "$(dirname "$0")/small-vti.sh" "$work/ct.vti"
printf 'ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\nElementSpacing = 1 1 1\nElementDataFile = ct.raw\n' >"$work/ct.mhd"
i=0
while [ $i -lt 24 ]; do
    printf '\144\000' # 100
    i=$((i + 1))
done >"$work/ct.raw"
failures=0
fail() {
    echo "FAIL: $1"
    sed 's/^/    stderr: /' "$work/err" | tail -3
    failures=$((failures + 1))
}

"$render" --ct "$work/ct.vti" --size 16x16 --out "$work/a.png" >/dev/null 2>"$work/err"
rc=$?
[ "$rc" -eq 0 ] || fail "the CT does not render without the crash (exit $rc)"

VES_PROBE_CRASH_FOR_TESTS=1 "$render" --ct "$work/ct.vti" --size 16x16 --out "$work/b.png" >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -gt 128 ]; then
    fail "vesalius-render ended by signal $((rc - 128)) when the reader crashed"
elif [ "$rc" -ne 1 ]; then
    fail "exit $rc when the reader crashed; expected 1"
elif ! grep -q "ct.vti: the reader crashed on it" "$work/err"; then
    fail "the message does not say the reader crashed on ct.vti"
elif [ -e "$work/b.png" ]; then
    fail "an image was written although the reader crashed"
else
    echo "ok: $(tail -1 "$work/err")"
fi

VES_PROBE_CRASH_FOR_TESTS=1 "$render" --phantom --size 16x16 --out "$work/c.png" >/dev/null 2>"$work/err"
rc=$?
[ "$rc" -eq 0 ] || fail "the phantom does not render with the probe crashing (exit $rc): it must not run the probe"

VES_PROBE_CRASH_FOR_TESTS=1 "$render" --ct "$work/ct.mhd" --size 16x16 --out "$work/d.png" >/dev/null 2>"$work/err"
rc=$?
[ "$rc" -eq 0 ] || fail "the MetaImage CT does not render with the probe crashing (exit $rc): our own decoder needs no probe"

echo "4 checks, $failures failed"
[ "$failures" -eq 0 ] && rm -rf "$work"
[ "$failures" -eq 0 ]
