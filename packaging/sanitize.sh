#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and runs the whole
# test suite there (unit, plugin, CLI, GUI on the offscreen platform). Any sanitizer report fails its test:
# ASan aborts, UBSan is built with -fno-sanitize-recover=all. Leak reports from third-party one-time
# initialisation would be suppressed in tests/sanitizer-suppressions/lsan.supp (none is needed today).
#   SPECTRAMAP_ASAN_BUILD_DIR  build tree (default build-asan/)
#   CXX                        compiler (default clang++ when present, which also builds the fuzz targets into
#                              the same tree so packaging/fuzz.sh can reuse it; else g++)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SPECTRAMAP_ASAN_BUILD_DIR:-$root/build-asan}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  compiler="${CXX:-}"
  if [ -z "$compiler" ]; then compiler="$(command -v clang++ || command -v g++)"; fi
  extra=(-DSPECTRAMAP_SANITIZE=address,undefined)
  if "$compiler" --version | grep -q clang; then extra+=(-DSPECTRAMAP_FUZZ=ON); fi
  if command -v ccache >/dev/null; then extra+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_COMPILER="$compiler" "${extra[@]}"
fi
cmake --build "$build" -j"$(nproc)"

export QT_QPA_PLATFORM=offscreen
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/sanitizer-suppressions/lsan.supp:print_suppressions=0}"
# Instrumented code runs several times slower; the per-test limit grows with it.
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 1800
