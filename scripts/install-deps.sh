#!/usr/bin/env bash
# Installs every Debian package Lucent needs to build, run and test, if any is missing.
# Safe to run repeatedly: it does nothing when all packages are present.
set -euo pipefail

PACKAGES=(
  g++ cmake ninja-build pkg-config ccache git
  qt6-base-dev libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-charts-dev
  qt6-translations-l10n
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libopenimageio-dev openimageio-tools libimgui-dev
  libassimp-dev zlib1g-dev libembree-dev libdraco-dev libmeshoptimizer-dev gltfpack
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  python3-glad glslang-tools libegl-dev libgl-dev libgl1-mesa-dri libegl-mesa0 libgles-dev
  xvfb xauth x11-utils imagemagick assimp-testmodels
  fonts-dejavu-core
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "lucent: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
