#!/bin/sh
# The configured AppStream metainfo holds what it is made from (cmake/Releases.cmake,
# packaging/*.metainfo.xml.in): one <release> per "## [X.Y.Z] - DATE" section of CHANGELOG.md,
# in the same order with the same dates, the newest being project()'s version; and every
# screenshot it names is an image of the repository (its address is VES_HOMEPAGE/<path>).
# Usage: metainfo-sources.sh METAINFO CHANGELOG SOURCE_DIR HOMEPAGE VERSION
set -eu
metainfo=$1
changelog=$2
source=$3
homepage=$4
version=$5
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
expected=$(sed -n 's/^## \[\([0-9][0-9.]*\)\] - \([0-9-]*\)$/\1 \2/p' "$changelog")
actual=$(sed -n 's/.*<release version="\([^"]*\)" date="\([^"]*\)">.*/\1 \2/p' "$metainfo")
[ -n "$expected" ] || fail "no release sections in $changelog"
[ "$expected" = "$actual" ] || fail "releases: the changelog has '$expected', the metainfo '$actual'"
first=$(printf '%s\n' "$actual" | head -n 1 | cut -d' ' -f1)
[ "$first" = "$version" ] || fail "the newest release is '$first', project() says $version"
images=$(sed -n 's/.*<image>\([^<]*\)<\/image>.*/\1/p' "$metainfo")
[ -n "$images" ] || fail "no screenshots"
for image in $images; do
    path=${image#"$homepage"/}
    [ "$path" != "$image" ] || { fail "screenshot $image is not under $homepage"; continue; }
    [ -f "$source/$path" ] || fail "screenshot $image: no $path in the repository"
done
[ $failures -eq 0 ] || exit 1
echo "metainfo: releases $(printf '%s' "$actual" | tr '\n' ';') and $(printf '%s\n' "$images" | wc -l) screenshots"
