#!/bin/sh
# vesalius-render --slice and its options refuse bad values cleanly: a non-zero exit status (2 for
# a bad option, 1 for a position outside the loaded volume, never a signal) and a message that
# names the option, the value and what to give instead. Usage: slice-errors.sh VESALIUS_RENDER OUT_DIR
render=$1
out_dir=$2
mkdir -p "$out_dir"
failures=0
check() { # EXPECTED-STATUS EXPECTED-FRAGMENT ARGS...
    status=$1
    expected=$2
    shift 2
    out=$("$render" --phantom --phantom-voxel-mm 8 --out "$out_dir/error.png" "$@" 2>&1)
    rc=$?
    case $out in
    *"$expected"*) found=yes ;;
    *) found=no ;;
    esac
    if [ "$rc" -ne "$status" ] || [ "$found" != yes ]; then
        echo "FAIL: vesalius-render $* exited $rc; expected $status and '$expected' in:"
        printf '%s\n' "$out" | head -3
        failures=$((failures + 1))
    else
        echo "ok: $* -> $(printf '%s\n' "$out" | head -1)"
    fi
}
check 2 "--slice needs axial, coronal or sagittal, optionally with :MM (e.g. axial:-120), got 'oblique'" --slice oblique
check 2 "--slice needs axial, coronal or sagittal" --slice Axial
check 2 "--slice axial:abc: the position after ':' must be a number of mm, got 'abc'" --slice axial:abc
check 2 "the position after ':' must be a number of mm, got ''" --slice coronal:
check 2 "--window needs soft-tissue, lung, bone or W,L (width > 0 and level in HU, e.g. 400,40), got '0,40'" --slice axial --window 0,40
check 2 "got 'brain'" --slice axial --window brain
check 2 "--slice-labels needs fill, outline or none, got 'dotted'" --slice axial --slice-labels dotted
check 2 "--window applies to cross-sections and cut faces; add --slice, --cut or --crop" --window lung
check 2 "--slice-labels applies to cross-sections; add --slice" --slice-labels fill
check 2 "--cut, --crop and --cut-face cut the 3D view; --slice renders a cross-section" --slice axial --cut coronal
check 2 "--frames, --label-coherence, --view and --lens apply to the 3D view only" --slice axial --frames 3
check 2 "apply to the 3D view only" --slice sagittal --view left
check 1 "--slice axial:99999: the position is outside the volume; its axial slices run from" --slice axial:99999
check 1 "give a position in that range, or none for the centre" --slice sagittal:-5000
[ "$failures" -eq 0 ]
