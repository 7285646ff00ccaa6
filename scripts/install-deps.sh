#!/usr/bin/env bash
# Installs every Debian package Lucent needs to build, run and test, if any is missing.
# Safe to run repeatedly: it does nothing when all packages (and the npm validator) are present.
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
  clang libclang-rt-14-dev
  nodejs
)
# Debian ships npm as its own package; NodeSource's nodejs bundles it. Ask for it only when missing.
if ! command -v npm >/dev/null 2>&1; then PACKAGES+=(npm); fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "lucent: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The Khronos glTF-Validator for test_gltf_validator, at the version package-lock.json pins.
# Without it (offline) the build goes on; the test then skips, or fails where CI is set.
validator="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tools/validator"
if [ ! -f "$validator/node_modules/gltf-validator/package.json" ]; then
  echo "lucent: installing the glTF-Validator into tools/validator/node_modules"
  npm ci --prefix "$validator" --no-audit --no-fund ||
    echo "lucent: warning: npm could not install the glTF-Validator; test_gltf_validator will not run"
fi
