#!/usr/bin/env bash
# Sets everything up, builds, and runs the whole test suite (renderer tests on headless EGL,
# widget tests under Xvfb). Extra arguments go to ctest (e.g. -R commands).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
start=$(date +%s)
ctest --test-dir "$root/build" --output-on-failure -j"$(nproc)" "$@"
echo "test suite time: $(( $(date +%s) - start )) s"
