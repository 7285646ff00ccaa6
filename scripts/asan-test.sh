#!/usr/bin/env bash
# Runs the io and document tests under AddressSanitizer and UndefinedBehaviorSanitizer (gcc,
# RelWithDebInfo) in build-asan/, and fails on any report: a sanitizer error aborts its test, and
# a leak fails it at exit. Extra arguments go to ctest; the tests run are those matching
#   gltf|hostile|malformed|assimp|tangent|image|commands
# Not part of scripts/test.sh (it takes several times as long); run it after io changes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-asan"
tests='gltf|hostile|malformed|assimp|tangent|image|commands'

"$root/scripts/install-deps.sh"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
start=$(date +%s)
if [ ! -f "$build/build.ninja" ]; then
  sanitize="-fsanitize=address,undefined -fno-omit-frame-pointer"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
    -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_C_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS="$sanitize" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
fi
# Only the test programs that will run (and what they link), not the editor.
mapfile -t targets < <(ctest --test-dir "$build" -N -R "$tests" | sed -n 's/^ *Test *#[0-9]*: *//p')
if [ ${#targets[@]} -eq 0 ]; then
  echo "asan-test: no test matches $tests" >&2
  exit 1
fi
cmake --build "$build" --parallel "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}" --target "${targets[@]}"
built=$(date +%s)

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -R "$tests" "$@" || status=$?
# A report that did not stop its test (a sanitizer run with other options) still counts.
if grep -lE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$build/Testing/Temporary/LastTest.log" >/dev/null 2>&1; then
  echo "asan-test: sanitizer reports in $build/Testing/Temporary/LastTest.log" >&2
  status=1
fi
end=$(date +%s)
echo "asan-test: build $(( built - start )) s, tests $(( end - built )) s, total $(( end - start )) s"
exit $status
