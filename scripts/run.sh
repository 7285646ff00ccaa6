#!/usr/bin/env bash
# Sets everything up, then opens the editor on the built-in default scene (or the scene given).
# With no display it renders the default scene headless to an image and prints where.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$root/build/bin/lucent" "$@"
fi
mkdir -p "$root/out"
image="$root/out/default-scene.png"
echo "No display found: rendering the default scene headless instead."
"$root/build/bin/lucent" render "$@" -o "$image" --width 1280 --height 720
echo "Image written to $image"
