#!/usr/bin/env bash
# Fuzzes the glTF importer with libFuzzer under ASan and UBSan for a bounded time.
#   scripts/fuzz.sh [SECONDS] [libFuzzer options...]     (default 300 s)
# Configures a clang build with LUCENT_FUZZ=ON in build-fuzz/, builds gltf_importer_fuzzer, seeds
# a corpus from tests/data/malformed/ and small valid scenes, runs, then prints the number of
# executions and any crash, leak, timeout or out-of-memory input (exit 1 when there is one).
# The grown corpus stays in build-fuzz/fuzz-corpus/ for the next run. Not part of scripts/test.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-300}"
shift || true
build="$root/build-fuzz"

"$root/scripts/install-deps.sh"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DLUCENT_FUZZ=ON
fi
cmake --build "$build" --parallel "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}" --target gltf_importer_fuzzer

# Seeds: the malformed corpus plus small valid scenes (self-contained ones reach the most code).
seeds="$build/fuzz-seeds"
corpus="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts"
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$artifacts"
limit_kib=64
add_seeds() {
  [ -d "$1" ] || return 0
  find "$1" -type f \( -name '*.gltf' -o -name '*.glb' \) -size -"${limit_kib}"k -print0 |
    while IFS= read -r -d '' f; do
      cp "$f" "$seeds/$(echo "$f" | md5sum | cut -c1-12)-$(basename "$f")"
    done
}
add_seeds "$root/tests/data/malformed"
add_seeds /usr/share/assimp/models/glTF2
add_seeds "$root/../shared/scenes"
echo "fuzz: $(ls "$seeds" | wc -l) seed files, $(ls "$corpus" | wc -l) inputs kept from earlier runs"

log="$build/fuzz.log"
start=$(date +%s)
set +e
# ASan's default allocator limit equals the RSS limit: one allocation above 2 GiB counts as a
# finding (a small file that asks for gigabytes is a hostile file the importer must refuse).
# UBSan stops at its first report (a finding); tests/lsan.supp names the third-party leaks accepted.
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}" \
  "$build/bin/gltf_importer_fuzzer" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2560 \
  -max_len=65536 -dict="$root/tests/fuzz/gltf.dict" -artifact_prefix="$artifacts/" \
  -print_final_stats=1 "$@" "$corpus" "$seeds" >"$log" 2>&1
rc=$?
set -e
tail -n 25 "$log"
executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -n 1)
echo "fuzz: ${executions:-?} executions in $(( $(date +%s) - start )) s (exit code $rc), log in $log"
found=$(find "$artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) \
  -newer "$seeds" 2>/dev/null || true)
if [ -n "$found" ] || [ "$rc" -ne 0 ]; then
  echo "fuzz: findings:"
  echo "${found:-(none written; see the log)}"
  exit 1
fi
echo "fuzz: no crash"
