#!/bin/sh
# Runs a command that must fail cleanly: a non-zero exit that is not a signal (no crash, no
# abort) and EXPECTED in what it prints. Usage: expect-failure.sh EXPECTED COMMAND [ARGS...]
# With SKIP_IF_IT_SUCCEEDS set, a command that succeeds prints "SKIPPED: <the variable's text>"
# (for faults a bigger machine does not have; ctest turns that into a skip).
expected=$1
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" -eq 0 ] && [ -n "${SKIP_IF_IT_SUCCEEDS:-}" ]; then
    echo "SKIPPED: $SKIP_IF_IT_SUCCEEDS"
    exit 0
fi
if [ "$rc" -eq 0 ]; then
    echo "expect-failure: the command succeeded" >&2
    exit 1
fi
if [ "$rc" -gt 128 ]; then
    echo "expect-failure: the command died of signal $((rc - 128))" >&2
    exit 1
fi
case $out in
*"$expected"*) exit 0 ;;
esac
echo "expect-failure: the output lacks '$expected'" >&2
exit 1
