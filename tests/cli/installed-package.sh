#!/bin/sh
# The Debian package installed as a user has it: extracted with dpkg-deb -x into a scratch root
# (no dpkg database, nothing of the build or source tree on any path), its programs run from /
# with a fresh HOME:
#   - the installed vesalius-render renders --sample phantom, and --sample abdomen-ct when the
#     package holds the sample (that half is skipped, saying so, when the build had no sample);
#   - the installed window, under Xvfb, opens the sample and saves --screenshot;
#   - the man pages and the sample's ATTRIBUTION are where Debian and the About box say.
# Each image is checked by ves_cli_colour_check: its size, not blank, and the liver's colour on
# the organs. Usage: installed-package.sh DEB WORK_DIR VERSION HAVE_SAMPLE(ON|OFF) COLOUR_CHECK
set -eu
deb=$1
work=$2
version=$3
have_sample=$4
check=$5
rm -rf "$work"
mkdir -p "$work/home"
root=$work/root
dpkg-deb -x "$deb" "$root"
usr=$root/usr

failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
# The liver: #9c4a2f in the phantom's description, #86401f in the TotalSegmentator table.
phantom_liver='#9c4a2f'
ct_liver='#86401f'

# As a user starts them: from /, a HOME of their own, none of the build's variables.
run() {
    (cd / && env -u VES_SHADER_DIR -u VES_SAMPLES_DIR HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" \
        XDG_CACHE_HOME="$work/home/.cache" "$@")
}

for f in share/man/man1/vesalius.1.gz share/man/man1/vesalius-render.1.gz; do
    [ -f "$usr/$f" ] || fail "not in the package: /usr/$f"
done
out=$(run "$usr/bin/vesalius-render" --version) || fail "vesalius-render --version failed"
[ "$out" = "Vesalius $version" ] || fail "vesalius-render --version printed '$out'"

run "$usr/bin/vesalius-render" --sample phantom --phantom-voxel-mm 3 --size 320x240 --out "$work/phantom.png" \
    || fail "the installed vesalius-render did not render --sample phantom"
"$check" "$work/phantom.png" 320 240 "$phantom_liver" || fail "the phantom image ($work/phantom.png)"

if [ "$have_sample" = ON ]; then
    sample=$usr/share/vesalius/samples/abdomen-ct
    for f in ct.nii.gz labels.nii.gz classes.tsv ATTRIBUTION; do
        [ -f "$sample/$f" ] || fail "not in the package: $sample/$f"
    done
    grep -q 'CC BY 4.0' "$sample/ATTRIBUTION" || fail "the sample's ATTRIBUTION lacks the CC BY 4.0 notice"
    run "$usr/bin/vesalius-render" --sample abdomen-ct --size 320x320 --out "$work/abdomen-ct.png" \
        || fail "the installed vesalius-render did not render --sample abdomen-ct"
    "$check" "$work/abdomen-ct.png" 320 320 "$ct_liver" || fail "the abdominal CT image ($work/abdomen-ct.png)"
    window_sample=abdomen-ct
    window_liver=$ct_liver
else
    echo "SKIPPED (half): the build had no abdominal CT sample (VES_SAMPLE_DATA_DIR), so the package has none;" \
        "the window opens --sample phantom instead"
    [ ! -e "$usr/share/vesalius/samples/abdomen-ct" ] || fail "a package without the sample holds its folder"
    window_sample=phantom
    window_liver=$phantom_liver
fi

# The window: on the display the suite runs under, else on an Xvfb of its own.
under_x() {
    if [ -n "${DISPLAY:-}" ]; then
        "$@"
    else
        xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
    fi
}
under_x sh -c "cd / && env -u VES_SHADER_DIR -u VES_SAMPLES_DIR HOME='$work/home' \
    XDG_CONFIG_HOME='$work/home/.config' XDG_CACHE_HOME='$work/home/.cache' QT_QPA_PLATFORM=xcb \
    timeout 300 '$usr/bin/vesalius' --sample $window_sample --screenshot '$work/window.png'" \
    || fail "the installed window did not save a screenshot"
# The window's first size is 1280 x 800 (MainWindow), with nothing remembered in the fresh HOME.
if [ -f "$work/window.png" ]; then
    "$check" "$work/window.png" 1280 800 "$window_liver" || fail "the window's screenshot ($work/window.png)"
else
    fail "no screenshot of the window"
fi

[ $failures -eq 0 ] || exit 1
echo "the package installed in $root runs: vesalius-render and the window show the samples"
