#!/usr/bin/env bash
# sdk_example.sh CMAKE BUILD_DIR WORK EXAMPLE_DIR HEADERS_PROJECT CXX GENERATOR (see CMakeLists.txt).
set -euo pipefail
cmake="$1" build="$2" work="$3" example="$4" headers="$5" cxx="$6" generator="$7"
prefix="$work/prefix"
rm -rf "$work" && mkdir -p "$work"
step() { printf '\n== %s\n' "$*"; }
fail() { printf 'FAIL: %s\n' "$*"; exit 1; }
# expect REGEX... -- COMMAND...: runs COMMAND, prints its output, fails unless it exits 0 and every extended
# regex matches some line of the output.
expect() {
  local regexes=()
  while [ "$1" != "--" ]; do regexes+=("$1"); shift; done
  shift
  local output
  output="$("$@" 2>&1)" || { printf '%s\n' "$output"; fail "exit $? from: $*"; }
  printf '%s\n' "$output"
  for regex in "${regexes[@]}"; do
    printf '%s' "$output" | grep -Eq -- "$regex" || fail "output does not match /$regex/: $*"
  done
}
# Runs a command that must fail with exit code $1 and output matching $2.
expect_exit() {
  local code="$1" regex="$2"; shift 2
  local output status=0
  output="$("$@" 2>&1)" || status=$?
  printf '%s\n' "$output"
  [ "$status" -eq "$code" ] || fail "expected exit $code, got $status: $*"
  printf '%s' "$output" | grep -Eq -- "$regex" || fail "output does not match /$regex/: $*"
}
# No plugins but the prefix's own and the example's: nothing from the build tree.
unset SPECTRAMAP_PLUGIN_PATH

step "install the build to $prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail install; }
config="$(find "$prefix" -name SpectramapConfig.cmake | head -1)"
[ -n "$config" ] || fail "no SpectramapConfig.cmake installed"
echo "package: ${config#$prefix/}"
grep -rq "/tests/\|$build" "$(dirname "$config")"/SpectramapTargets*.cmake &&
  fail "the installed package names build-tree paths"

step "every SDK header compiles on its own"
"$cmake" -S "$headers" -B "$work/headers" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_PREFIX_PATH="$prefix" > "$work/headers.log" 2>&1 || { cat "$work/headers.log"; fail "headers configure"; }
grep "SDK headers" "$work/headers.log"
"$cmake" --build "$work/headers" > "$work/headers-build.log" 2>&1 ||
  { cat "$work/headers-build.log"; fail "an SDK header does not compile on its own"; }

step "build examples/classifier-plugin out of tree"
"$cmake" -S "$example" -B "$work/example" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" > "$work/example.log" 2>&1 ||
  { cat "$work/example.log"; fail "example configure"; }
"$cmake" --build "$work/example" > "$work/example-build.log" 2>&1 ||
  { cat "$work/example-build.log"; fail "example build"; }
plugin="$(find "$work/example" -maxdepth 1 -name '*chebyshev*.so')"
[ -n "$plugin" ] || fail "the example built no plugin"

cli="$prefix/bin/spectramap-cli"
export SPECTRAMAP_PLUGIN_PATH="$work/example"
step "the registry loads it"
expect "classifiers.chebyshev +1.0.0 +classifier +loaded" -- "$cli" plugins
expect "\"unit\": \"% of mean\"" -- "$cli" plugins --json

step "demo data"
expect "flight.json" -- "$cli" demo-data --out "$work/demo" --frames 3 --size 64x64 --bands 40
frame="$work/demo/frames/frame_000.img"

step "classify"
expect "^chebyshev, threshold 40 % of mean: 64 x 64 px" "(crop|grass|bare soil|water) +[1-9][0-9]* px" -- "$cli" classify --cube "$frame" \
  --library "$work/demo/library.json" --classifier classifiers.chebyshev --out "$work/chebyshev.tif"
[ -s "$work/chebyshev.tif" ] || fail "classify wrote no labels"
# The short alias names it too, and its threshold is read in its own unit.
expect "^chebyshev, threshold 12.5 % of mean" -- "$cli" classify --cube "$frame" \
  --library "$work/demo/library.json" --measure chebyshev --threshold 12.5 --out "$work/chebyshev_12.tif"
expect_exit 2 "wants a non-negative number in % of mean" "$cli" classify --cube "$frame" \
  --library "$work/demo/library.json" --measure chebyshev --threshold 14deg --out "$work/x.tif"

step "evaluate (against SAM's labels as the truth)"
expect "crop" -- "$cli" classify --cube "$frame" --library "$work/demo/library.json" --measure sam \
  --out "$work/sam.tif"
expect "overall accuracy [01]\.[0-9]{3} +kappa" -- \
  "$cli" evaluate --cube "$frame" --truth "$work/sam.tif" --classifier classifiers.chebyshev
expect "\"classifier\": \"classifiers.chebyshev\"" -- "$cli" evaluate --cube "$frame" --truth "$work/sam.tif" \
  --classifier classifiers.chebyshev --references one-pixel --draws 3 --json

step "bench"
expect "classification +chebyshev .*median" -- "$cli" bench --size 48x48x40 --classes 2 --repeat 1 \
  --classifiers classifiers.chebyshev,classifiers.sam
expect "\"classifier\": \"classifiers.chebyshev\"" -- "$cli" bench --size 48x48x40 --classes 2 --repeat 1 \
  --no-stages --classifiers classifiers.chebyshev --json

step "process"
expect "3 of 3 frames, chebyshev threshold 40 % of mean" -- "$cli" process --flight "$work/demo" \
  --library "$work/demo/library.json" --classifier classifiers.chebyshev --heading-north grid \
  --out "$work/map.gpkg"
[ -s "$work/map.gpkg" ] || fail "process wrote no map"

step "ok"
