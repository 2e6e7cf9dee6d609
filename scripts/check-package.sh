#!/usr/bin/env bash
# Checks a built Debian package (make package runs it): the runtime files are in it under /usr,
# with the man pages; the abdominal CT sample is there whole or not at all (the build takes it from
# VES_SAMPLE_DATA_DIR when present); nothing of the tests or the benchmarks is; and the control
# fields shlibdeps filled in are there; and lintian (Debian's package checker) reports no error and
# no warning beyond packaging/vesalius.lintian-overrides (skipped, saying so, where lintian is not
# installed: scripts/install-deps.sh installs it).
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
    ./usr/share/man/man1/vesalius.1.gz ./usr/share/man/man1/vesalius-render.1.gz \
    ./usr/share/doc/vesalius/copyright ./usr/share/doc/vesalius/changelog.gz ./usr/share/doc/vesalius/CHANGELOG.md.gz \
    ./usr/share/lintian/overrides/vesalius; do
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
lintian_result="lintian not installed, not run"
if command -v lintian >/dev/null; then
    # --fail-on error,warning: a warning fails too; overridden tags are neither.
    if report=$(lintian --fail-on error,warning --tag-display-limit 0 "$deb" 2>&1); then
        lintian_result="lintian clean"
    else
        echo "check-package: lintian finds problems in $deb:"
        grep -E '^[EW]: ' <<<"$report" || echo "$report"
        failures=$((failures + 1))
    fi
fi
[ "$failures" -eq 0 ] || exit 1
echo "check-package: $deb holds the runtime files, $sample; $lintian_result; Depends: $depends"
