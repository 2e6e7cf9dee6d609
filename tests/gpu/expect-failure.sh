#!/bin/sh
# Runs a command that must fail cleanly: a non-zero exit that is not a signal (no crash, no
# abort) and EXPECTED in what it prints. Usage: expect-failure.sh EXPECTED COMMAND [ARGS...]
expected=$1
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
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
