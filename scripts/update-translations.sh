#!/usr/bin/env bash
# Updates the interface translations (resources/translations/vesalius_*.ts) from the sources with
# Qt's lupdate: every tr() text of src/app and the texts core marks with QT_TRANSLATE_NOOP (the render
# settings, src/core/model/RenderSettingsSchema.cpp; the samples' titles, src/core/io/Samples.cpp). New texts come in "unfinished": translate them (Qt
# Linguist, or by hand) before committing; the test translations.* fails while any is left.
# Usage: scripts/update-translations.sh [TS_FILE...]   (default: every .ts of resources/translations)
set -euo pipefail
cd "$(dirname "$0")/.."
LUPDATE=${LUPDATE:-$(command -v lupdate || echo /usr/lib/qt6/bin/lupdate)}
QT_INCLUDE=$(dirname "$(find /usr/include -maxdepth 3 -type d -name QtCore -path '*qt6*' | head -1)")
ts=("$@")
[ ${#ts[@]} -eq 0 ] && ts=(resources/translations/vesalius_*.ts)
for file in "${ts[@]}"; do
  lang=$(basename "$file" .ts)
  lang=${lang#vesalius_}
  "$LUPDATE" -silent -no-obsolete -locations none -source-language en -target-language "$lang" \
    -I src -I "$QT_INCLUDE" -I "$QT_INCLUDE/QtCore" -I "$QT_INCLUDE/QtWidgets" -I "$QT_INCLUDE/QtGui" \
    src/app src/core/model/RenderSettingsSchema.cpp src/core/io/Samples.cpp -ts "$file"
done
