#!/bin/sh
# vesalius --session FILE reaches the window (Qt takes "-session" for X session management, so the
# program reads it before Qt starts): with --screenshot, the session's problems come on standard
# error instead of a dialog, and the screenshot is still saved (the scene kept). A session the
# window cannot open names the file; one with an unknown key is applied with a warning naming it.
# Needs an X display (the suite's Xvfb); skipped (77) without one.
# Usage: app-session.sh VESALIUS OUT_DIR
set -u
app=$1
out=$2
[ -n "${DISPLAY:-}" ] || { echo "no X display: skipped"; exit 77; }
mkdir -p "$out"
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
run() { # SESSION SCREENSHOT: the window on the phantom, its standard error in $out/stderr
    rm -f "$2"
    timeout 300 "$app" --session "$1" --screenshot "$2" 2>"$out/stderr" >/dev/null
    status=$?
    cat "$out/stderr"
    [ -s "$2" ] || fail "no screenshot at $2 (status $status)"
}
run "$out/no-such-session.json" "$out/missing.png"
grep -q "Could not open the session" "$out/stderr" || fail "a missing session is not reported"
grep -q "no-such-session.json" "$out/stderr" || fail "the message does not name the file"
printf '{"version": 1, "lens": {"enabled": true}, "slices": {"layout": "four-up"}, "colour_of_the_day": 1}\n' \
    >"$out/session.json"
run "$out/session.json" "$out/session.png"
grep -q "colour_of_the_day" "$out/stderr" || fail "the session's unknown key is not named"
[ "$failures" = 0 ] || exit 1
echo "app-session: ok"
