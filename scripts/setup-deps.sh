#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian 12 packages MocapCut needs to build, test and run.
# Idempotent: only missing packages are installed. Run as root (or via sudo).
set -e
PKGS="cmake g++ ninja-build ccache lld pkg-config python3 python3-numpy \
 qt6-base-dev qt6-base-dev-tools qt6-charts-dev libqt6opengl6-dev \
 qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n \
 libgl-dev libegl-dev libglx-mesa0 libgl1-mesa-dri libxkbcommon-dev \
 qt6-svg-dev libqt6svg6 libeigen3-dev libbenchmark-dev libssl-dev libassimp-dev assimp-utils \
 xvfb xauth imagemagick fonts-noto-cjk desktop-file-utils libxml2-utils dpkg-dev file"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  echo "Installing:$missing"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
fi
