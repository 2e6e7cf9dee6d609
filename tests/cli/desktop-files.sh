#!/bin/sh
# The desktop integration files pass their validators: the .desktop entry (desktop-file-validate),
# the AppStream metainfo (appstreamcli, offline), the MIME package (update-mime-database on a copy);
# every MimeType= of the entry is defined by the MIME package or by shared-mime-info.
# Usage: desktop-files.sh DESKTOP_FILE METAINFO_FILE MIME_XML WORK_DIR
set -eu
desktop=$1
metainfo=$2
mime=$3
work=$4
rm -rf "$work"
mkdir -p "$work/mime/packages"
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
desktop-file-validate "$desktop" || fail "desktop-file-validate $desktop"
appstreamcli validate --no-net --explain "$metainfo" || fail "appstreamcli validate $metainfo"
cp "$mime" "$work/mime/packages/"
XDG_DATA_DIRS="$work" update-mime-database "$work/mime" 2>"$work/mime.err" || fail "update-mime-database: $(cat "$work/mime.err")"
[ ! -s "$work/mime.err" ] || fail "update-mime-database warns: $(cat "$work/mime.err")"
for type in $(sed -n 's/.*<mime-type type="\([^"]*\)".*/\1/p' "$mime"); do
    grep -qx "$type" "$work/mime/types" || fail "update-mime-database did not register $type"
done
grep -q '^50:application/x-nifti:\*\.nii\.gz$' "$work/mime/globs2" || fail "*.nii.gz is not NIfTI"
for type in $(sed -n 's/^MimeType=//p' "$desktop" | tr ';' ' '); do
    grep -q "type=\"$type\"" "$mime" /usr/share/mime/packages/freedesktop.org.xml \
        || fail "MimeType $type is defined nowhere"
done
[ $failures -eq 0 ] || exit 1
echo "desktop files valid"
