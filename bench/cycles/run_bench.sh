#!/bin/bash
# Lucent against Blender Cycles on cornell-box and flight-helmet (on demand, not CI; needs
# bench/cycles/install.sh first). Prints the tables and writes JSON.
#   bench/cycles/run_bench.sh [--lucent BIN] [--work DIR] [--json FILE] [run_bench.py options]
# run_bench.py options: --only SCENE..., --width/--height (192), --bounces (8), --spp (16 64 256),
# --seconds (2 6 18), --ref-spp (512), --ref-seeds (2).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
lucent="$root/build/bin/lucent"
work="${TMPDIR:-/tmp}/lucent-cycles-bench"
json=""
args=()
while [ $# -gt 0 ]; do
    case "$1" in
        --lucent) lucent="$2"; shift 2 ;;
        --work) work="$2"; shift 2 ;;
        --json) json="$2"; shift 2 ;;
        *) args+=("$1"); shift ;;
    esac
done
command -v blender >/dev/null || { echo "blender is not installed: run bench/cycles/install.sh" >&2; exit 1; }
[ -x "$lucent" ] || { echo "no Lucent binary at $lucent (build it, or pass --lucent)" >&2; exit 1; }
mkdir -p "$work"
[ -n "$json" ] || json="$work/results.json"
# Debian's numpy and OpenImageIO bindings live with the system python, which another python3
# on PATH may hide.
exec /usr/bin/python3 "$here/run_bench.py" --lucent "$lucent" --scenes "$root/../shared/scenes" \
    --work "$work" --json "$json" "${args[@]}"
