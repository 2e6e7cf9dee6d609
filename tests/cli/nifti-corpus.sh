#!/bin/sh
# vesalius-render on every NIfTI and Analyze test file nibabel ships (python3-nibabel), each alone
# in a folder, as a user would run it: none may end by a signal or run past the timeout; volumes
# render (exit 0; 4D series with their warning on stderr), a header shipped without its image
# renders once a .img of zeros is beside it, every other file exits 1 with a message that says what
# it is. The expectations are tests/corpus/nibabel-nifti.tsv, shared with NiftiCorpusTest.cpp.
# Usage: nifti-corpus.sh VESALIUS_RENDER CORPUS_DIR TABLE WORK_DIR
# Exit 0: all passed; 1: a failure; 77: the corpus is absent (ctest counts it as skipped).
render=$1
corpus=$2
table=$3
work=$4
limit=${VES_CORPUS_TIMEOUT_S:-120}
if [ ! -d "$corpus" ]; then
    echo "skipped: nibabel's test files are not at $corpus (scripts/install-deps.sh installs python3-nibabel)"
    exit 77
fi
rm -rf "$work"
mkdir -p "$work"
tab=$(printf '\t')
failures=0
count=0
while IFS="$tab" read -r name outcome detail warning; do
    case $name in '' | '#'*) continue ;; esac
    count=$((count + 1))
    dir="$work/$count"
    mkdir -p "$dir"
    cp "$corpus/$name" "$dir/" || { failures=$((failures + 1)); continue; }
    if [ "$outcome" = pair ]; then
        # int16 voxels of the size DETAIL gives (COLUMNSxROWSxSLICES), and 4 KiB for a vox_offset.
        bytes=$(echo "$detail" | awk -Fx '{ print $1 * $2 * $3 * 2 + 4096 }')
        head -c "$bytes" /dev/zero >"$dir/${name%.hdr}.img"
    fi
    timeout -s KILL "$limit" "$render" --ct "$dir/$name" --size 32x32 --out "$dir.png" >"$dir.stdout" 2>"$dir.stderr"
    rc=$?
    problem=
    if [ "$rc" -eq 137 ]; then
        problem="still running after $limit s (killed)"
    elif [ "$rc" -gt 128 ]; then
        problem="ended by signal $((rc - 128))"
    elif [ "$outcome" = refused ]; then
        if [ "$rc" -ne 1 ]; then
            problem="exited $rc; a refused file must exit 1"
        elif ! grep -qF -- "$detail" "$dir.stderr"; then
            problem="stderr lacks \"$detail\""
        elif ! grep -qF -- "$name" "$dir.stderr"; then
            problem="stderr does not name the file"
        fi
    elif [ "$rc" -ne 0 ]; then
        problem="exited $rc for a volume that must render"
    elif [ ! -s "$dir.png" ]; then
        problem="exited 0 without writing the image"
    elif [ "$outcome" = warn ] && ! grep -qF -- "$warning" "$dir.stderr"; then
        problem="stderr lacks the warning \"$warning\""
    fi
    if [ -n "$problem" ]; then
        echo "FAIL: $name ($outcome): $problem"
        sed 's/^/    stderr: /' "$dir.stderr" | tail -3
        failures=$((failures + 1))
    else
        echo "ok   $name ($outcome): $(tail -1 "$dir.stderr" | cut -c1-160)"
    fi
done <"$table"
echo "$count nibabel files, $failures failed"
[ "$failures" -eq 0 ] && rm -rf "$work"
[ "$failures" -eq 0 ]
