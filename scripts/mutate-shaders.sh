#!/usr/bin/env bash
# Mutation testing of the shaders (issue 13): applies each mutant of scripts/shader-mutants.txt, one
# at a time, to a copy of shaders/ in a temporary folder, runs the GPU tests on that copy through
# VES_SHADER_DIR (src/render/ShaderProgram.cpp reads shader files from there instead of the
# embedded ones; nothing is rebuilt and the source tree is never written), and prints
# `caught N of M`. A mutant is caught when at least one GPU test fails on it.
#
# Before the mutants: the unmutated copy must pass (else every mutant would count as caught), and
# a copy without lib/raymarch.glsl must fail (else the tests would not be reading the copy).
# A mutant whose text is not found exactly once, or that does not compile, is reported as invalid
# and makes the script exit non-zero: the list must be fixed, not counted.
#
# Usage: scripts/mutate-shaders.sh [BUILD_DIR] [NAME_REGEX]
#   BUILD_DIR   the build folder with bin/ves_gpu_tests (default: build)
#   NAME_REGEX  run only the mutants whose name matches (default: all)
# Environment: VES_MUTATION_FILTER, a gtest filter (default: the GPU suite without the two tests
# that only compile every variant, which take half the suite's time and see no pixel, and without
# the slow real-CT and step-invariance tests, which check convergence, not any one formula).
# One run of the tests takes 10-20 s on llvmpipe with 2 cores (gtest stops at the first failure);
# the whole list a few minutes.
set -uo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
only="${2:-.}"
tests="$build/bin/ves_gpu_tests"
list="$root/scripts/shader-mutants.txt"
filter="${VES_MUTATION_FILTER:--Variants.EveryValidVariantCompilesAndRenders:RayCastProgram.TheUniformTableStatesExactlyWhatEveryVariantReads:StepInvariance.*:LabelOverlay.*:*SelectionOutline*}"
[ -x "$tests" ] || { echo "mutate-shaders: $tests not found; build first" >&2; exit 2; }

work="$(mktemp -d "${TMPDIR:-/tmp}/ves-mutants.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# A copy of the test binary, so that a rebuild during the run cannot change what is tested.
cp "$tests" "$work/ves_gpu_tests"
tests="$work/ves_gpu_tests"

# Runs the GPU tests on the shader folder $1; output in $2. Exit status: that of the tests.
# Runs in the work folder: failing image tests write diff pictures into the current folder.
run_tests() {
    (cd "$work" && VES_SHADER_DIR="$1" timeout 600 "$tests" --gtest_filter="$filter" --gtest_fail_fast --gtest_brief=1 >"$2" 2>&1)
}

fresh_copy() {
    rm -rf "$work/shaders"
    cp -r "$root/shaders" "$work/shaders"
}

fresh_copy
if ! run_tests "$work/shaders" "$work/log"; then
    echo "mutate-shaders: the GPU tests fail on the unmutated shaders; fix that first:" >&2
    tail -n 30 "$work/log" >&2
    exit 2
fi
rm "$work/shaders/lib/raymarch.glsl"
if run_tests "$work/shaders" "$work/log"; then
    echo "mutate-shaders: the tests passed without lib/raymarch.glsl: VES_SHADER_DIR is not read" >&2
    exit 2
fi

caught=0 total=0 invalid=0
survivors=()
while IFS=$'\t' read -r name file old new; do
    case "$name" in '' | '#'*) continue ;; esac
    [[ "$name" =~ $only ]] || continue
    fresh_copy
    if ! python3 - "$work/shaders/$file" "$old" "$new" <<'EOF'; then
import sys
path, old, new = sys.argv[1], sys.argv[2], sys.argv[3]
unescape = lambda s: s.replace("\\n", "\n").replace("\\t", "\t")
old, new = unescape(old), unescape(new)
text = open(path).read()
if text.count(old) != 1:
    sys.exit(f"found {text.count(old)} times, not once: {old!r}")
open(path, "w").write(text.replace(old, new))
EOF
        echo "INVALID   $name ($file): the text to replace is not there exactly once"
        invalid=$((invalid + 1))
        continue
    fi
    total=$((total + 1))
    if run_tests "$work/shaders" "$work/log"; then
        echo "SURVIVED  $name ($file)"
        survivors+=("$name")
    elif grep -q "shader compile failed\|shader link failed" "$work/log"; then
        echo "INVALID   $name ($file): does not compile"
        invalid=$((invalid + 1))
        total=$((total - 1))
    else
        by="$(grep -m1 -o '^\[  FAILED  \] [A-Za-z0-9_/.]*' "$work/log" | sed 's/^\[  FAILED  \] //')"
        # A mutant that leaves a uniform unread fails the ray-cast program's link check
        # (src/render/RayCastProgram.cpp) in whichever test links first, not through a picture.
        if grep -q "does not match src/render/RayCastProgram.cpp" "$work/log"; then
            by="${by:-a test} through the ray-cast program's uniform check"
        fi
        echo "caught    $name ($file) by ${by:-a crash or timeout}"
        caught=$((caught + 1))
    fi
done <"$list"

echo "caught $caught of $total"
[ ${#survivors[@]} -eq 0 ] || echo "survivors: ${survivors[*]}"
[ "$invalid" -eq 0 ] || { echo "$invalid invalid mutants: fix scripts/shader-mutants.txt" >&2; exit 2; }
[ "$caught" -eq "$total" ]
