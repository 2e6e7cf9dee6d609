#!/bin/sh
# The interface translations (resources/translations/vesalius_*.ts) are complete and current: lupdate
# run again on copies finds no text of the sources they lack and none they hold in vain (the
# sources' texts and the files' are the same), and every message has a finished translation that
# keeps the source's placeholders (%1 ...), its one mnemonic '&' (or none) and its shortcut
# unchanged. A checker: the same check is shown a file with an unfinished message and one with a
# lost placeholder, and must refuse both.
# Usage: translations-complete.sh SOURCE_DIR OUT_DIR
set -eu
src=$1
out=$2
rm -rf "$out"
mkdir -p "$out"
cp "$src"/resources/translations/vesalius_*.ts "$out"/
(cd "$src" && scripts/update-translations.sh "$out"/vesalius_*.ts)
python3 - "$src" "$out" <<'PY'
import glob, os, re, sys, xml.etree.ElementTree as ET
src, out = sys.argv[1], sys.argv[2]

def messages(path):
    root = ET.parse(path).getroot()
    for context in root.iter("context"):
        name = context.findtext("name")
        for m in context.iter("message"):
            yield name, m.findtext("source"), m.find("translation")

def mnemonics(text):
    return len(re.findall(r"&(?!&)", text.replace("&&", "")))

def problems(path):
    found = []
    for context, source, tr in messages(path):
        where = f"{os.path.basename(path)} {context} {source!r}"
        text = tr.text or "" if tr is not None else ""
        if tr is None or tr.get("type") in ("unfinished", "vanished", "obsolete") or not text.strip():
            found.append(f"{where}: not translated")
            continue
        for p in set(re.findall(r"%\d", source)):
            if p not in text:
                found.append(f"{where}: {p} missing in {text!r}")
        if mnemonics(source) != mnemonics(text):
            found.append(f"{where}: {mnemonics(text)} mnemonics, the source has {mnemonics(source)}")
        if re.fullmatch(r"(Ctrl|Alt|Shift|Home|F\d|Delete)[A-Za-z0-9+]*", source) and text != source:
            found.append(f"{where}: the shortcut became {text!r}")
    return found

# The checker refuses bad files.
bad = os.path.join(out, "bad.ts")
with open(bad, "w") as f:
    f.write('<?xml version="1.0" encoding="utf-8"?><TS version="2.1" language="sv"><context><name>c</name>'
            '<message><source>&amp;Open %1</source><translation type="unfinished"></translation></message>'
            '<message><source>Step %1 of %2</source><translation>Steg %1</translation></message>'
            '</context></TS>')
assert len(problems(bad)) == 2, problems(bad)
os.remove(bad)

failures = []
for original in sorted(glob.glob(os.path.join(src, "resources/translations/vesalius_*.ts"))):
    updated = os.path.join(out, os.path.basename(original))
    before = {(c, s) for c, s, _ in messages(original)}
    after = {(c, s) for c, s, _ in messages(updated)}
    for c, s in sorted(after - before):
        failures.append(f"{os.path.basename(original)}: new text in {c}: {s!r} (run scripts/update-translations.sh and translate it)")
    for c, s in sorted(before - after):
        failures.append(f"{os.path.basename(original)}: {c}: {s!r} is no longer in the sources (run scripts/update-translations.sh)")
    failures += problems(updated)
    print(f"{os.path.basename(original)}: {len(after)} messages")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("translations: ok")
PY
