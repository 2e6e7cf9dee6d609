#!/usr/bin/env python3
"""Names the failed tests of the last ctest run that failed only because LeakSanitizer's tracer crashed.

Usage: lsan-tracer-crashes.py BUILD/Testing/Temporary

Reads LastTestsFailed.log (the failed tests) and LastTest.log (every test's output). Prints the
failed tests joined by '|' (a ctest -R alternation) and exits 0 when every failure is that crash;
otherwise names the other failures on stderr and exits 1. The crash's signature is the tracer's
own two lines (google/sanitizers#1353); a leak report, a failed check or a timeout is not it.
"""
import pathlib
import re
import sys

TRACER = "Tracer caught signal"
FATAL = "LeakSanitizer has encountered a fatal error"


def outputs(last_test_log: str) -> dict:
    """Each test's output in LastTest.log, by test name."""
    found = {}
    pattern = re.compile(r'^\d+/\d+ Test: ([^\n]+)\n(.*?)^<end of output>$', re.M | re.S)
    for match in pattern.finditer(last_test_log):
        found[match.group(1).strip()] = match.group(2)
    return found


def main(folder: pathlib.Path) -> int:
    failed_log = folder / "LastTestsFailed.log"
    if not failed_log.is_file():
        print(f"lsan-tracer-crashes: {failed_log} is missing: no failed tests to look at", file=sys.stderr)
        return 1
    failed = [line.split(":", 1)[1].strip() for line in failed_log.read_text().splitlines() if ":" in line]
    if not failed:
        print(f"lsan-tracer-crashes: {failed_log} names no test", file=sys.stderr)
        return 1
    by_name = outputs((folder / "LastTest.log").read_text(errors="replace"))
    others = [name for name in failed
              if TRACER not in by_name.get(name, "") or FATAL not in by_name.get(name, "")]
    if others:
        print("lsan-tracer-crashes: failed for another reason: " + ", ".join(others), file=sys.stderr)
        return 1
    print("|".join(re.escape(name) for name in failed))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(pathlib.Path(sys.argv[1])))
