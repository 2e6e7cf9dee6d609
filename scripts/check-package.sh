#!/usr/bin/env bash
# Checks a built Debian package (make package runs it): the runtime files are in it under /usr,
# nothing of the tests or the benchmarks is, and the control fields shlibdeps filled in are there.
# Usage: check-package.sh vesalius_<version>_amd64.deb
set -euo pipefail
deb=$1
contents=$(dpkg-deb -c "$deb" | awk '{print $NF}')
failures=0
for path in ./usr/bin/vesalius ./usr/bin/vesalius-render ./usr/libexec/vesalius/vesalius-probe \
    ./usr/share/applications/org.vesalius.Vesalius.desktop ./usr/share/metainfo/org.vesalius.Vesalius.metainfo.xml \
    ./usr/share/mime/packages/org.vesalius.Vesalius.xml \
    ./usr/share/icons/hicolor/scalable/apps/org.vesalius.Vesalius.svg \
    ./usr/share/icons/hicolor/256x256/apps/org.vesalius.Vesalius.png; do
    grep -qx -- "$path" <<<"$contents" || { echo "check-package: $deb lacks $path"; failures=$((failures + 1)); }
done
if grep -E 'bench|test|\.a$|/include/' <<<"$contents"; then
    echo "check-package: $deb holds files that are not for running Vesalius (above)"
    failures=$((failures + 1))
fi
depends=$(dpkg-deb -f "$deb" Depends)
for library in libqt6widgets6 libvtk9 libgdcm; do
    grep -q "$library" <<<"$depends" || { echo "check-package: Depends lacks $library: $depends"; failures=$((failures + 1)); }
done
[ "$failures" -eq 0 ] || exit 1
echo "check-package: $deb holds the runtime files; Depends: $depends"
