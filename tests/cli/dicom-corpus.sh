#!/bin/sh
# vesalius-render on every DICOM test file pydicom ships (python3-pydicom), each alone in a folder,
# as a user would run it: none may end by a signal or run past the timeout; the greyscale images
# render (exit 0), every other file exits 1 with a message on stderr that says what it is. The
# expectations are tests/corpus/pydicom-dicom.tsv, shared with the core test (DicomCorpusTest.cpp).
# Usage: dicom-corpus.sh VESALIUS_RENDER CORPUS_DIR TABLE WORK_DIR
# Exit 0: all passed; 1: a failure; 77: the corpus is absent (ctest counts it as skipped).
render=$1
corpus=$2
table=$3
work=$4
limit=${VES_CORPUS_TIMEOUT_S:-120}
if [ ! -d "$corpus" ]; then
    echo "skipped: pydicom's test files are not at $corpus (scripts/install-deps.sh installs python3-pydicom)"
    exit 77
fi
rm -rf "$work"
mkdir -p "$work"
tab=$(printf '\t')
failures=0
count=0
# Every file pydicom ships must be in the table, so that a new one is looked at.
for f in "$corpus"/*.dcm; do
    name=$(basename "$f")
    if ! grep -q "^$name$tab" "$table"; then
        echo "FAIL: pydicom ships $name, which $table does not list"
        failures=$((failures + 1))
    fi
done
while IFS="$tab" read -r name outcome detail _; do
    case $name in '' | '#'*) continue ;; esac
    count=$((count + 1))
    if [ ! -f "$corpus/$name" ]; then
        echo "FAIL: $name is listed but not in $corpus"
        failures=$((failures + 1))
        continue
    fi
    dir="$work/${name%.dcm}"
    mkdir -p "$dir"
    cp "$corpus/$name" "$dir/"
    timeout -s KILL "$limit" "$render" --ct "$dir" --size 32x32 --out "$dir.png" >"$dir.stdout" 2>"$dir.stderr"
    rc=$?
    problem=
    if [ "$rc" -eq 137 ]; then
        problem="still running after $limit s (killed)"
    elif [ "$rc" -gt 128 ]; then
        problem="ended by signal $((rc - 128))"
    elif [ "$outcome" = open ] && [ "$rc" -ne 0 ]; then
        problem="exited $rc for a greyscale image that must render"
    elif [ "$outcome" = refused ] && [ "$rc" -ne 1 ]; then
        problem="exited $rc; a refused file must exit 1"
    elif [ "$outcome" = refused ] && ! grep -qF -- "$detail" "$dir.stderr"; then
        problem="stderr lacks \"$detail\""
    elif [ "$outcome" = refused ] && ! grep -qF -- "$name" "$dir.stderr"; then
        problem="stderr does not name the file"
    elif grep -qF "vesalius-probe: load error" "$dir.stderr"; then
        problem="the probe's protocol line leaked into the message"
    elif [ "$outcome" = open ] && [ ! -s "$dir.png" ]; then
        problem="exited 0 without writing the image"
    fi
    if [ -n "$problem" ]; then
        echo "FAIL: $name ($outcome): $problem"
        sed 's/^/    stderr: /' "$dir.stderr" | tail -3
        failures=$((failures + 1))
    else
        echo "ok   $name ($outcome): $(grep -v '^warning' "$dir.stderr" | tail -1 | cut -c1-160)"
    fi
done <"$table"
echo "$count pydicom files, $failures failed"
[ "$failures" -eq 0 ] && rm -rf "$work"
[ "$failures" -eq 0 ]
