#!/usr/bin/env bash
# Installs the Debian 12 packages the Python benchmark scripts (scripts/bench/*.py) need:
# VTK's Python bindings (the peer renderer of vtk_peer.py, a benchmark tool only, never linked
# into the app), matplotlib and numpy (images and plots), nibabel and scipy (the full-size CT of
# bench/make-full-size-ct.py and the load section's reference), and xvfb (Debian's VTK 9.1 renders
# through GLX, so off screen it needs a virtual X display). apt-get only, never pip; sudo when
# not root. Run the scripts with Debian's interpreter, /usr/bin/python3.
set -euo pipefail

PACKAGES=(python3-vtk9 python3-matplotlib python3-numpy python3-nibabel python3-scipy xvfb xauth)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "bench requirements: all installed (${PACKAGES[*]})"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "bench requirements: not root and no sudo; install ${missing[*]} as root" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
echo "bench requirements: installing ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
