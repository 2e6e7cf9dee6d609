#!/bin/sh
# vesalius-render --list-lessons, --lesson and --step as a teacher uses them: the built-in lessons
# listed one per line (id, tab, title); a built-in step rendered with its title, text and question
# printed and its structures in the ID map (the liver of "The liver" covers the most pixels among
# the organs); a lesson file whose step hides the liver renders without it; and each wrong use
# refused with a message that says what to do.
# Usage: lessons.sh VESALIUS_RENDER OUT_DIR
set -eu
render=$1
out=$2
mkdir -p "$out"
fail() { echo "lessons: $*" >&2; exit 1; }

"$render" --list-lessons > "$out/list.txt"
[ "$(wc -l < "$out/list.txt")" -ge 4 ] || fail "fewer than 4 built-in lessons: $(cat "$out/list.txt")"
grep -q "^upper-abdomen	The organs of the upper abdomen$" "$out/list.txt" || fail "no upper-abdomen line"
# Every line is an id of a-z, 0-9 and '-', a tab and a title.
if grep -v -E '^[a-z0-9-]+	[^	]+$' "$out/list.txt"; then fail "a line is not 'id<TAB>title'"; fi

common="--phantom --phantom-voxel-mm 4 --size 160x120"
"$render" $common --lesson upper-abdomen --step 2 --idmap-out "$out/step2.json" --out "$out/step2.png" > "$out/step2.txt"
grep -q "^lesson: upper-abdomen, step 2 of 6: The liver$" "$out/step2.txt" || fail "step 2's title: $(cat "$out/step2.txt")"
grep -q "^The liver is the largest internal organ" "$out/step2.txt" || fail "step 2's text without markup"
grep -q "^question: Click the organ that stores and concentrates bile.$" "$out/step2.txt" || fail "step 2's question"

cat > "$out/no-liver.json" <<'JSON'
{"format": "vesalius-lesson", "version": 1, "title": "Without the liver",
 "steps": [{"title": "Gone", "text": "The [[Liver]] is hidden.", "hidden": ["Liver", "Spleen of Mars"], "from": "front"}]}
JSON
"$render" $common --lesson "$out/no-liver.json" --idmap-out "$out/no-liver-id.json" --out "$out/no-liver.png" \
    > "$out/no-liver.txt" 2> "$out/no-liver.err"
grep -q "^lesson: without-the-liver, step 1 of 1: Gone$" "$out/no-liver.txt" || fail "the file's step: $(cat "$out/no-liver.txt")"
grep -q 'structure "Spleen of Mars" is not in the loaded data; skipped' "$out/no-liver.err" ||
    fail "no warning for a name the data lacks: $(cat "$out/no-liver.err")"
python3 - "$out/step2.json" "$out/no-liver-id.json" <<'PY'
import json, sys
liver = 38  # the phantom's liver (anatomy/phantom.xml)
step2 = json.load(open(sys.argv[1]))["label"]
hidden = json.load(open(sys.argv[2]))["label"]
organs = {v: step2.count(v) for v in set(step2) if v >= 30}
assert organs and max(organs, key=organs.get) == liver, f"step 2: the liver is not the largest organ shown: {organs}"
assert hidden.count(liver) == 0, f"the hidden liver covers {hidden.count(liver)} pixels"
PY

expect() { # EXPECTED ARGS...: fails cleanly (status 1 or 2) saying EXPECTED
    expected=$1
    shift
    if "$render" "$@" > "$out/err.txt" 2>&1; then fail "'$*' succeeded"; fi
    grep -q -F -e "$expected" "$out/err.txt" || fail "'$*' said: $(cat "$out/err.txt")"
}
expect "unknown lesson 'nope': the built-in lessons are upper-abdomen" --lesson nope
expect "lesson 'upper-abdomen' has 6 steps; give --step 1 to 6" --phantom-voxel-mm 8 --lesson upper-abdomen --step 7
expect "--step chooses a step of a lesson; add --lesson ID" --step 2
expect "--step must be in 1..500" --lesson chest --step 0
echo '{"format": "vesalius-lesson", "version": 1, "title": "T", "steps": [{"text": "x", "from": "sideways"}]}' > "$out/bad.json"
expect "bad.json: \"steps[0].from\" is \"sideways\"" --phantom-voxel-mm 8 --lesson "$out/bad.json"
expect "missing.json: cannot open the lesson file" --phantom-voxel-mm 8 --lesson "$out/missing.json"
echo "lessons: ok"
