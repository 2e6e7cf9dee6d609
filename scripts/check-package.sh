#!/usr/bin/env bash
# Checks a built Debian package (make package runs it): the runtime files are in it under /usr,
# with the man pages; the abdominal CT sample is there whole or not at all (the build takes it from
# VES_SAMPLE_DATA_DIR when present); nothing of the tests or the benchmarks is; and the control
# fields shlibdeps filled in are there.
# Usage: check-package.sh vesalius_<version>_amd64.deb
set -euo pipefail
deb=$1
contents=$(dpkg-deb -c "$deb" | awk '{print $NF}')
failures=0
for path in ./usr/bin/vesalius ./usr/bin/vesalius-render ./usr/libexec/vesalius/vesalius-probe \
    ./usr/share/applications/org.vesalius.Vesalius.desktop ./usr/share/metainfo/org.vesalius.Vesalius.metainfo.xml \
    ./usr/share/mime/packages/org.vesalius.Vesalius.xml \
    ./usr/share/icons/hicolor/scalable/apps/org.vesalius.Vesalius.svg \
    ./usr/share/icons/hicolor/256x256/apps/org.vesalius.Vesalius.png \
    ./usr/share/man/man1/vesalius.1.gz ./usr/share/man/man1/vesalius-render.1.gz; do
    grep -qx -- "$path" <<<"$contents" || { echo "check-package: $deb lacks $path"; failures=$((failures + 1)); }
done
samples=./usr/share/vesalius/samples/abdomen-ct
sample="without the abdominal CT sample"
if grep -q "^$samples/" <<<"$contents"; then
    sample="with the abdominal CT sample"
    for file in ct.nii.gz labels.nii.gz classes.tsv ATTRIBUTION; do
        grep -qx -- "$samples/$file" <<<"$contents" || { echo "check-package: $deb lacks $samples/$file"; failures=$((failures + 1)); }
    done
fi
if grep -E 'bench|test|\.a$|/include/' <<<"$contents"; then
    echo "check-package: $deb holds files that are not for running Vesalius (above)"
    failures=$((failures + 1))
fi
depends=$(dpkg-deb -f "$deb" Depends)
for library in libqt6widgets6 libvtk9 libgdcm; do
    grep -q "$library" <<<"$depends" || { echo "check-package: Depends lacks $library: $depends"; failures=$((failures + 1)); }
done
[ "$failures" -eq 0 ] || exit 1
echo "check-package: $deb holds the runtime files, $sample; Depends: $depends"
