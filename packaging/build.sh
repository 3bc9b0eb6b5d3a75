#!/usr/bin/env bash
# Configures (once) and builds Spectramap into build/ (override with SPECTRAMAP_BUILD_DIR).
# With target names (e.g. spectramap_programs, what quickstart.sh needs) it builds only those; without, everything
# including the tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SPECTRAMAP_BUILD_DIR:-$root/build}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  # ccache (installed by install-deps.sh) makes a second build tree or a rebuilt one cheap.
  launcher=()
  if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
fi
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
