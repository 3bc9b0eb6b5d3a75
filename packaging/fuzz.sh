#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into build-fuzz/ and runs each for a bounded time from its
# seed corpus in tests/fuzz/corpus/<target>/. A crash, leak, UB or timeout fails the script; the input that
# caused it is kept as build-fuzz/fuzz/artifacts/<target>/crash-*.
#   SPECTRAMAP_FUZZ_SECONDS    seconds per target (default 60)
#   SPECTRAMAP_FUZZ_TARGETS    space-separated subset, e.g. "csv_library flight_json" (default: all)
#   SPECTRAMAP_FUZZ_BUILD_DIR  build tree (default build-fuzz/); a tree configured with SPECTRAMAP_FUZZ=ON
#                              already (packaging/sanitize.sh makes one with clang) is reused as it is
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SPECTRAMAP_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${SPECTRAMAP_FUZZ_SECONDS:-60}"
targets="${SPECTRAMAP_FUZZ_TARGETS:-envi_header envi_speclib library_json usgs_record ecostress csv_library flight_json plugin_metadata ulog dataflash csv_flight_log}"

if ! grep -qs '^SPECTRAMAP_FUZZ:BOOL=ON' "$build/CMakeCache.txt"; then
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_COMPILER=clang++ -DSPECTRAMAP_FUZZ=ON -DSPECTRAMAP_BUILD_GUI=OFF -DSPECTRAMAP_BUILD_TESTS=OFF \
    "${launcher[@]}"
fi
cmake --build "$build" -j"$(nproc)" --target fuzz_all

# Third-party leak suppressions, if ever needed, live in tests/sanitizer-suppressions/lsan.supp (none today).
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/sanitizer-suppressions/lsan.supp:print_suppressions=0}"
export CPL_DEBUG=OFF GDAL_PAM_ENABLED=NO QT_LOGGING_RULES="*=false"

failed=()
for target in $targets; do
  work="$build/fuzz/work/$target"
  artifacts="$build/fuzz/artifacts/$target"
  rm -rf "$work"; mkdir -p "$work" "$artifacts"
  echo "fuzz: $target for ${seconds}s"
  # The seeds are read from the repository and never written; new inputs go to the scratch corpus.
  if ! "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" "$root/tests/fuzz/corpus/$target" \
       > "$build/fuzz/$target.log" 2>&1; then
    tail -n 60 "$build/fuzz/$target.log"
    failed+=("$target")
  else
    grep -E '^stat::(number_of_executed_units|new_units_added)' "$build/fuzz/$target.log" | tr '\n' ' '; echo
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $build/fuzz/artifacts/)" >&2
  exit 1
fi
echo "fuzz: all targets ran ${seconds}s without a finding"
