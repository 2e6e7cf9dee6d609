#!/bin/sh
# Every numeric option of vesalius-render refuses a value outside its declared range
# (core/SettingRanges.hpp): exit status 2 before anything is loaded, and a message
# that names the option and the range. Usage: out-of-range.sh VESALIUS_RENDER
render=$1
failures=0
check() { # EXPECTED-FRAGMENT ARGS...
    expected=$1
    shift
    out=$("$render" "$@" 2>&1)
    rc=$?
    case $out in
    *"$expected"*) found=yes ;;
    *) found=no ;;
    esac
    if [ "$rc" -ne 2 ] || [ "$found" != yes ]; then
        echo "FAIL: vesalius-render $* exited $rc; expected 2 and '$expected' in:"
        printf '%s\n' "$out" | head -3
        failures=$((failures + 1))
    else
        echo "ok: $* -> $(printf '%s\n' "$out" | head -1)"
    fi
}
check "--phantom-voxel-mm must be in 0.5..8 mm" --phantom-voxel-mm 20
check "--phantom-voxel-mm must be in 0.5..8 mm" --phantom-voxel-mm 0.1
check "each in 1..16384 px" --size 0x10
check "each in 1..16384 px" --size 20000x10
check "each in 1..16384 px" --size 10x10x
check "--samples-per-voxel must be in 0.05..64" --samples-per-voxel 100
check "--samples-per-voxel needs a number" --samples-per-voxel nan
check "--weights SEG must be in 0..10000" --weights 1,0,0,0,-1,0
check "--silhouette P must be in 0..10" --silhouette 0.4,3,-1
check "--silhouette S1 must be in 0..100" --silhouette -0.1,3,0.5
check "--silhouette needs 3 comma-separated numbers" --silhouette 0.4,3
check "--darkening must be in 0..100" --darkening -1
check "--lens X must be in 0..1" --lens 2,0.5,0.2
check "--lens R must be in 0..10" --lens 0.5,0.5,-1
check "--importance value must be in 0..1000000" --importance Liver=-1
check "--ert must be in 0.001..1" --ert 0
check "--ert needs a number" --ert inf
check "--font-px must be in 4..200 px" --font-px 1
check "--label-coherence must be in 1..360 degrees" --label-coherence 0
check "--frames must be in 1..100000" --frames 0
[ "$failures" -eq 0 ] || { echo "$failures option(s) accepted a value outside its range"; exit 1; }
