#!/bin/bash
# On-demand dependencies of the Cycles peer benchmark (not part of scripts/install-deps.sh,
# which CI runs): Blender (Cycles and the glTF importer) and the system python's numpy and
# OpenImageIO for compare.py.
set -euo pipefail
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends blender python3-numpy python3-openimageio
blender --version | head -1
