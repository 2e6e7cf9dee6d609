#!/bin/sh
# vesalius-render --cut, --crop and --cut-face refuse bad values cleanly: a non-zero exit status (2
# for a bad option, 1 for a plane or box outside the loaded volume, never a signal) and a message
# that names the option, the value and what to give instead. Usage: cut-errors.sh VESALIUS_RENDER OUT_DIR
render=$1
out_dir=$2
mkdir -p "$out_dir"
failures=0
check() { # EXPECTED-STATUS EXPECTED-FRAGMENT ARGS...
    status=$1
    expected=$2
    shift 2
    out=$("$render" --phantom --phantom-voxel-mm 8 --size 32x32 --out "$out_dir/error.png" "$@" 2>&1)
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
check 2 "--cut needs axial, coronal or sagittal, optionally with :MM (e.g. coronal:20), got 'oblique'" --cut oblique
check 2 "--cut axial:abc: the position after ':' must be a number of mm, got 'abc'" --cut axial:abc
check 2 "got 'nan'" --cut axial:nan
check 2 "at most 3 cut planes can be on at once" --cut axial --cut coronal --cut sagittal --cut axial
check 2 "--cut-face needs ct (the CT's grey under --window) or labels (the structures' colours), got 'grey'" --cut coronal --cut-face grey
check 2 "--cut-face applies to cut faces; add --cut axial|coronal|sagittal or --crop" --cut-face labels
check 2 "--crop needs six comma-separated numbers of mm, x0,x1,y0,y1,z0,z1 (world RAS), got '1,2,3'" --crop 1,2,3
check 2 "--crop needs six numbers of mm, x0,x1,y0,y1,z0,z1 (world RAS), got 'a'" --crop a,1,2,3,4,5
check 2 "--crop 10,-10,0,5,0,5: crop box: inverted along x (10 > -10 mm); give the lower bound first" --crop 10,-10,0,5,0,5
check 2 "crop box: empty along z (both bounds 7 mm); give a box of some thickness" --crop 0,1,0,1,7,7
check 2 "--crop needs six comma-separated numbers" --crop 1,2,3,4,5,6,
check 2 "--window needs soft-tissue, lung, bone or W,L" --cut axial --window -5,40
check 1 "--cut axial:99999: the plane is outside the volume, which runs from" --cut axial:99999
check 1 "give a position in that range, or none for the centre" --cut sagittal:-5000
check 1 "--crop: the box misses the volume along world x" --crop 5000,6000,-10,10,-10,10
[ "$failures" -eq 0 ]
