#!/usr/bin/env bash
# Installs the Debian 12 packages Vesalius needs to build, run and test.
# The one place where the package list lives; `make` calls it before configuring.
set -euo pipefail

PACKAGES=(
  cmake ninja-build g++ pkg-config make
  qt6-base-dev libqt6opengl6-dev
  qt6-tools-dev qt6-l10n-tools qt6-translations-l10n # lrelease for the interface's .ts files; Qt's own translations
  libglm-dev libfreetype-dev libfontconfig-dev fonts-dejavu-core libpugixml-dev nlohmann-json3-dev
  libvtk9-dev libgdcm-dev
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev
  libpng-dev zlib1g-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  xvfb xauth libxkbcommon-x11-0 libxcb-cursor0 libxcb-icccm4 libxcb-keysyms1 libxcb-render-util0 libxcb-image0 libxcb-shape0 libxcb-xkb1
  clang libclang-rt-14-dev
  locales
  desktop-file-utils appstream shared-mime-info librsvg2-bin lintian # validate the desktop files and the package; render the icon PNGs
  dpkg-dev # dpkg-shlibdeps, for the package's dependencies (make package)
  help2man # the man pages, from --help (cmake/ManPages.cmake)
  python3-pydicom python3-nibabel # their DICOM and NIfTI test files are corpora of the tests (tests/corpus/)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# A comma-decimal locale, so the tests can prove numbers parse the same under it.
if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
  echo "install-deps: generating the de_DE.UTF-8 locale"
  $SUDO sed -i 's/^# *de_DE.UTF-8 UTF-8/de_DE.UTF-8 UTF-8/' /etc/locale.gen
  grep -q '^de_DE.UTF-8 UTF-8' /etc/locale.gen || echo 'de_DE.UTF-8 UTF-8' | $SUDO tee -a /etc/locale.gen >/dev/null
  $SUDO locale-gen >/dev/null
fi
