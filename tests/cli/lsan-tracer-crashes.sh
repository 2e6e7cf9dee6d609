#!/bin/sh
# scripts/lsan-tracer-crashes.py, shown ctest logs written here by hand: it names the failed tests
# when each failed only by LeakSanitizer's tracer crash, and refuses when any failed otherwise (a
# leak report, a failed check, a test without output, the tracer line without the fatal error).
# Usage: lsan-tracer-crashes.sh SCRIPT SCRATCH
set -eu
script=$1
scratch=$2
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
# log NAME OUTPUT...: one test's block as ctest writes it into LastTest.log.
block() {
    name=$1
    shift
    printf -- '----------------------------------------------------------\n'
    printf '1/3 Testing: %s\n1/3 Test: %s\nCommand: "/bin/true"\nDirectory: /tmp\n' "$name" "$name"
    printf '"%s" start time: Dec 24 21:00 UTC\nOutput:\n' "$name"
    printf -- '----------------------------------------------------------\n'
    printf '%s\n' "$@"
    printf '<end of output>\nTest time =   1.00 sec\n'
    printf -- '----------------------------------------------------------\nTest Failed.\n'
}
tracer="Tracer caught signal 11: addr=0x3798 pc=0x7fc4e16e80f0 sp=0x7fc4cd7ffd10"
fatal="==5665==LeakSanitizer has encountered a fatal error."
leak="==5665==ERROR: LeakSanitizer: detected memory leaks"
# check NAME EXPECTED_STATUS EXPECTED_OUTPUT FAILED_LIST: LastTest.log is $scratch/log.
check() {
    name=$1
    status=$2
    expected=$3
    failed=$4
    dir=$scratch/$name
    rm -rf "$dir"
    mkdir -p "$dir"
    mv "$scratch/log" "$dir/LastTest.log"
    [ -z "$failed" ] || printf '%s\n' $failed >"$dir/LastTestsFailed.log"
    got=0
    out=$(python3 "$script" "$dir" 2>"$dir/stderr") || got=$?
    [ "$got" = "$status" ] || fail "$name: exit status $got, expected $status ($(cat "$dir/stderr"))"
    [ "$out" = "$expected" ] || fail "$name: printed '$out', expected '$expected'"
}
mkdir -p "$scratch"
{ block cli.a "PASS" "$tracer" "$fatal" "Aborted"; block cli.b "ok"; block gui.c+x "$tracer" "$fatal"; } >"$scratch/log"
check only-tracer-crashes 0 'cli\.a|gui\.c\+x' "1:cli.a 3:gui.c+x"
{ block cli.a "$tracer" "$fatal"; block cli.b "FAIL: image differs"; } >"$scratch/log"
check a-real-failure-too 1 "" "1:cli.a 2:cli.b"
block cli.a "$leak" "SUMMARY: AddressSanitizer: 24 byte(s) leaked" >"$scratch/log"
check a-leak 1 "" "1:cli.a"
block cli.a "$tracer" >"$scratch/log"
check tracer-line-alone 1 "" "1:cli.a"
block cli.a "$tracer" "$fatal" >"$scratch/log"
check failed-test-not-in-the-log 1 "" "1:cli.a 2:cli.z"
block cli.a "$tracer" "$fatal" >"$scratch/log"
check no-failed-list 1 "" ""
[ "$failures" = 0 ] || exit 1
echo "lsan-tracer-crashes: 6 cases as expected"
