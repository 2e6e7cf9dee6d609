#!/bin/sh
# The man pages of the build (cmake/ManPages.cmake: help2man from --help, gzipped) render with
# groff (-ww: all warnings) and with man -l without a single warning, and hold what --help says:
# the NAME line, the version, the options of the samples.
# Usage: man-pages.sh MAN_DIR   (exit 77, a skip, when the build made none: no help2man)
set -eu
dir=$1
if [ ! -f "$dir/vesalius.1.gz" ] && ! command -v help2man >/dev/null; then
    echo "SKIPPED: no man pages in $dir: help2man was not installed at configure time (scripts/install-deps.sh)"
    exit 77
fi
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
for name in vesalius vesalius-render; do
    page=$dir/$name.1.gz
    [ -f "$page" ] || { fail "no $page"; continue; }
    gzip -t "$page" || fail "$page is not gzip"
    text=$(gzip -dc "$page" | groff -man -Tutf8 -ww 2>"$dir/$name.groff.err") || fail "groff failed on $page"
    [ ! -s "$dir/$name.groff.err" ] || fail "groff warns on $page: $(cat "$dir/$name.groff.err")"
    MANWIDTH=100 man --warnings -l "$page" >/dev/null 2>"$dir/$name.man.err" || fail "man -l failed on $page"
    [ ! -s "$dir/$name.man.err" ] || fail "man -l warns on $page: $(cat "$dir/$name.man.err")"
    plain=$(printf '%s\n' "$text" | sed 's/.\x08//g')
    printf '%s\n' "$plain" | grep -q "^ *$name - " || fail "$page: no NAME line '$name - ...'"
    printf '%s\n' "$plain" | grep -q -- "--sample" || fail "$page: --sample is not described"
    printf '%s\n' "$plain" | grep -q "$name [0-9]" || fail "$page: no version"
done
[ $failures -eq 0 ] || exit 1
echo "man pages in $dir render without warnings"
