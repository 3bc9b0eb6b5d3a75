#!/usr/bin/env bash
# output_safety_test.sh CLI WORK_DIR DEMO_DIR CASE: "nothing lost, nothing read that should not be" for the
# CLI's outputs. DEMO_DIR is the small demo flight (cli.demo-data-small); each case works on its own copy.
#   disk-full      every output of process, classify, evaluate --csv and library under a 1 KiB file size
#                  limit (EFBIG, SIGXFSZ not trapped: the CLI ignores it itself) and, where a mount namespace
#                  can be made, a full tmpfs (ENOSPC): exit 1, a message naming the file, the old file kept
#                  byte for byte, no partial file
#   all-or-nothing process whose GeoJSON step fails after the GeoPackage was written: both old files kept
#   no-extension   process --out mymap and classify --out labels: the files under exactly those names
#   input-output   an output that is an input (flight file, cube, header, library, truth, a hard link): refused
#                  naming both, before any work, the input unchanged
#   kill           kill -9 at random points of each command's write: the old file or the complete new one,
#                  never a broken one; the next run leaves no partial file
#   process-signals INT, TERM and HUP during process: it ends by the signal, no partial file, old outputs kept
#                  (or, when the signal came too late, the complete new ones)
#   live-signals   INT, TERM, HUP and a closed pipe end live with the map written
set -euo pipefail
cli="$1"; work="$2"; demo="$3"; case="$4"
root="$work/output-safety-$case"
rm -rf "$root" && mkdir -p "$root"
flight="$root/flight"
cp -r "$demo" "$flight"
old='a good file from an earlier run'
# GeoPackage stamps its tables with the time: a fixed one makes two runs byte-equal.
export OGR_CURRENT_DATE=2024-04-18T16:30:00Z
seconds() { printf '%d.%03d' $(($1 / 1000)) $(($1 % 1000)); }
fail() { echo "FAIL: $*"; exit 1; }
partials() { find "$1" -name '.*partial*' 2>/dev/null; }
no_partials() { local left; left="$(partials "$1")"; [ -z "$left" ] || fail "$2: partial files left: $left"; }
same() { cmp -s "$1" "$2" || fail "$3: $1 changed"; }
cube="$flight/frames/frame_000.img"
library="$flight/library.json"
truth="$flight/truth.tif"

# Each output of the commands, as NAME|FILE|COMMAND (FILE relative to $out, the folder the command writes in).
commands() {
  local out="$1"
  echo "gpkg|map.gpkg|process --flight $flight --out $out/map.gpkg"
  echo "shapefile|shp/features.shp|process --flight $flight --out $out/s.gpkg --shapefile $out/shp"
  echo "geojson|map.geojson|process --flight $flight --out $out/g.gpkg --geojson $out/map.geojson"
  echo "kml|map.kml|process --flight $flight --out $out/k.gpkg --kml $out/map.kml"
  echo "mosaic|mosaic.tif|process --flight $flight --out $out/m.gpkg --mosaic $out/mosaic.tif"
  echo "turtle|map.ttl|process --flight $flight --out $out/t.gpkg --ontology $out/map.ttl"
  echo "labels-tif|labels.tif|classify --cube $cube --library $library --out $out/labels.tif"
  echo "labels-envi|labels.img|classify --cube $cube --library $library --out $out/labels.img"
  echo "scores-envi|scores.img|classify --cube $cube --library $library --out $out/l.tif --scores $out/scores.img"
  echo "csv|sweep.csv|evaluate --cube $cube --truth $flight/frame_truth.tif --sweep 0:20deg:0.2deg --csv $out/sweep.csv"
  echo "library-json|lib.json|library import $library --out $out/lib.json"
  echo "library-sli|lib.sli|library export --library $library --out $out/lib.sli"
}
# evaluate --cube needs a truth of the cube's size: the labels of the frame itself.
"$cli" classify --cube "$cube" --library "$library" --out "$flight/frame_truth.tif" > /dev/null

case "$case" in
disk-full)
  commands "$root/out" | while IFS='|' read -r name file command; do
    dir="$root/out"; rm -rf "$dir"; mkdir -p "$dir/$(dirname "$file")"
    printf '%s\n' "$old" > "$dir/$file"; cp "$dir/$file" "$root/expected"
    set +e
    # shellcheck disable=SC2086
    output="$(bash -c 'ulimit -f 1; exec "$@"' limit "$cli" $command 2>&1 > /dev/null)"; code=$?
    set -e
    [ "$code" -eq 1 ] || fail "$name under a 1 KiB file size limit: exit $code, not 1: $output"
    echo "$output" | grep -Eq "(File too large|No space left)" || fail "$name: no clear message: $output"
    same "$dir/$file" "$root/expected" "$name (file size limit)"
    no_partials "$dir" "$name (file size limit)"
    echo "$name, file size limit: exit 1, old file kept: ${output##*spectramap-cli: }"
  done
  if unshare -m true 2>/dev/null; then
    commands "$root/tmpfs" | while IFS='|' read -r name file command; do
      dir="$root/tmpfs"; rm -rf "$dir"; mkdir -p "$dir"
      set +e
      output="$(unshare -m bash -c '
        set -e; dir="$1"; file="$2"; old="$3"; shift 3
        mount --make-rprivate / && mount -t tmpfs -o size=512k tmpfs "$dir"
        mkdir -p "$dir/$(dirname "$file")"; printf "%s\n" "$old" > "$dir/$file"; cp "$dir/$file" "$dir/../expected-tmpfs"
        head -c 10M /dev/zero > "$dir/filler" 2>/dev/null || true
        set +e; "$@" 2>&1 > /dev/null; code=$?; set -e
        cmp -s "$dir/$file" "$dir/../expected-tmpfs" || { echo "OLD FILE CHANGED"; exit 3; }
        [ -z "$(find "$dir" -name ".*partial*")" ] || { echo "PARTIAL LEFT: $(find "$dir" -name ".*partial*")"; exit 4; }
        exit $code' tmpfs "$dir" "$file" "$old" "$cli" $command 2>&1)"; code=$?
      set -e
      [ "$code" -eq 1 ] || fail "$name on a full tmpfs: exit $code, not 1: $output"
      echo "$output" | grep -q "No space left" || fail "$name on a full tmpfs: no clear message: $output"
      echo "$name, full tmpfs: exit 1, old file kept: ${output##*spectramap-cli: }"
    done
  else
    echo "no mount namespace here: the full tmpfs half is skipped (the file size limit covers the same writes)"
  fi
  ;;
all-or-nothing)
  dir="$root/out"; mkdir -p "$dir/map.geojson"  # a folder where the GeoJSON file should go: that step fails
  printf '%s\n' "$old" > "$dir/map.gpkg"; printf '%s\n' "$old" > "$dir/map.kml"; printf '%s\n' "$old" > "$root/expected"
  set +e
  output="$("$cli" process --flight "$flight" --out "$dir/map.gpkg" --kml "$dir/map.kml" --geojson "$dir/map.geojson" 2>&1)"; code=$?
  set -e
  [ "$code" -eq 1 ] || fail "exit $code, not 1: $output"
  echo "$output" | grep -q "map.geojson: is a folder" || fail "no clear message: $output"
  same "$dir/map.gpkg" "$root/expected" "the GeoPackage written before the failing GeoJSON step"
  same "$dir/map.kml" "$root/expected" "the KML written before the failing GeoJSON step"
  no_partials "$root" "all-or-nothing"
  echo "a failing GeoJSON step: exit 1, the GeoPackage and KML of the earlier run kept"
  ;;
no-extension)
  dir="$root/out"; mkdir -p "$dir"
  "$cli" process --flight "$flight" --out "$dir/mymap" | grep -q "wrote $dir/mymap" || fail "process did not say it wrote mymap"
  ogrinfo -ro -so "$dir/mymap" features | grep -q "Feature Count: [1-9]" || fail "mymap is not a GeoPackage with features"
  "$cli" classify --cube "$cube" --library "$library" --out "$dir/labels" > /dev/null
  [ -f "$dir/labels" ] && [ -f "$dir/labels.hdr" ] || fail "labels or labels.hdr missing: $(ls -A "$dir")"
  "$cli" evaluate --labels "$dir/labels" --truth "$flight/frame_truth.tif" | grep -q "overall accuracy 1.000" \
    || fail "the labels written without an extension do not read back"
  no_partials "$dir" "no-extension"
  echo "process --out mymap and classify --out labels: written under those names, readable, nothing partial"
  ;;
input-output)
  ln "$library" "$root/library-link.json"
  expect_refused() {  # WHAT REGEX INPUT COMMAND...
    local what="$1" regex="$2" input="$3"; shift 3
    cp "$input" "$root/before"
    set +e; output="$("$cli" "$@" 2>&1)"; code=$?; set -e
    [ "$code" -eq 1 ] || fail "$what: exit $code, not 1: $output"
    echo "$output" | grep -Eq -- "$regex" || fail "$what: message /$regex/ not in: $output"
    same "$input" "$root/before" "$what"
    echo "$what: refused: ${output##*spectramap-cli: }"
  }
  expect_refused "process --out the flight file" "flight.json: the output [(]--out[)] is the input .*flight.json [(]the flight file[)]" \
    "$flight/flight.json" process --flight "$flight" --out "$flight/flight.json"
  expect_refused "process --geojson a cube of the flight" "frame_001.img: the output [(]--geojson[)] is the input .*[(]the cube of frame 1[)]" \
    "$flight/frames/frame_001.img" process --flight "$flight" --out "$root/m.gpkg" --geojson "$flight/frames/frame_001.img"
  expect_refused "process --kml the library" "library.json: the output [(]--kml[)] is the input" \
    "$library" process --flight "$flight" --out "$root/m.gpkg" --kml "$library"
  expect_refused "classify --out the cube's header" "frame_000.hdr: the output [(]--out[)] is the input .*frame_000.hdr [(]--cube[)]" \
    "$flight/frames/frame_000.hdr" classify --cube "$cube" --library "$library" --out "$flight/frames/frame_000.hdr"
  expect_refused "classify --out a hard link to the library" "library.json: the output [(]--out[)] is the input .*library-link.json [(]--library[)]" \
    "$library" classify --cube "$cube" --library "$root/library-link.json" --out "$library"
  expect_refused "evaluate --csv the truth" "frame_truth.tif: the output [(]--csv[)] is the input" \
    "$flight/frame_truth.tif" evaluate --cube "$cube" --truth "$flight/frame_truth.tif" --csv "$flight/frame_truth.tif"
  expect_refused "library import --out an imported file" "library.json: the output [(]--out[)] is the input" \
    "$library" library import "$library" --out "$library"
  expect_refused "live --out the flight file" "flight.json: the output [(]--out[)] is the input" \
    "$flight/flight.json" live --flight "$flight" --fast --out "$flight/flight.json"
  expect_refused "vectorize --out its labels" "frame_truth.tif: the output [(]--out[)] is the input" \
    "$flight/frame_truth.tif" vectorize --labels "$flight/frame_truth.tif" --height-agl 40 --fov-deg 35 --out "$flight/frame_truth.tif"
  ;;
kill)
  commands "$root/kill" | while IFS='|' read -r name file command; do
    dir="$root/kill"; rm -rf "$dir"; mkdir -p "$dir/$(dirname "$file")"
    # shellcheck disable=SC2086
    "$cli" $command > /dev/null 2>&1 || fail "$name: the reference run failed"
    cp "$dir/$file" "$root/complete"
    printf '%s\n' "$old" > "$dir/$file"; cp "$dir/$file" "$root/expected"
    start=$(date +%s%N)
    # shellcheck disable=SC2086
    "$cli" $command > /dev/null 2>&1
    run_ms=$(( ($(date +%s%N) - start) / 1000000 ))
    printf '%s\n' "$old" > "$dir/$file"
    mid_write=0
    for i in 1 2 3 4 5 6; do
      delay_ms=$(( RANDOM % (run_ms + 1) ))
      # shellcheck disable=SC2086
      "$cli" $command > /dev/null 2>&1 &
      pid=$!
      sleep "$(seconds "$delay_ms")"
      kill -9 "$pid" 2>/dev/null || true
      wait "$pid" 2>/dev/null || true
      [ -z "$(find "$dir" -name ".*.partial-$pid-*")" ] || mid_write=$((mid_write + 1))
      if cmp -s "$dir/$file" "$root/complete"; then
        printf '%s\n' "$old" > "$dir/$file"  # the kill came after the rename: start again from the old file
      else
        same "$dir/$file" "$root/expected" "$name killed after $delay_ms of $run_ms ms"
      fi
    done
    # The next run in the folder removes what the killed ones left.
    # shellcheck disable=SC2086
    "$cli" $command > /dev/null 2>&1 || fail "$name: the run after the kills failed"
    no_partials "$dir" "$name, after the next run"
    echo "$name: 6 kills within $run_ms ms ($mid_write of them while files were staged), the old file or the complete new one each time; the next run leaves no partial file"
  done
  ;;
process-signals)
  set -m  # background jobs keep SIGINT (a shell without job control would start them with it ignored)
  # A flight long enough to be interrupted: 6 frames of 120 x 120 pixels.
  "$cli" demo-data --out "$root/long" --frames 6 --size 120x120 --bands 40 > /dev/null
  dir="$root/out"; mkdir -p "$dir"
  outputs=(--out "$dir/map.gpkg" --geojson "$dir/map.geojson" --kml "$dir/map.kml" --mosaic "$dir/mosaic.tif")
  start=$(date +%s%N)
  "$cli" process --flight "$root/long" "${outputs[@]}" > /dev/null 2>&1
  run_ms=$(( ($(date +%s%N) - start) / 1000000 ))
  mkdir -p "$root/complete"; cp "$dir"/map.geojson "$dir"/map.kml "$root/complete/"
  for sig in INT TERM HUP INT TERM HUP INT TERM HUP; do
    for f in map.gpkg map.geojson map.kml mosaic.tif; do printf '%s\n' "$old" > "$dir/$f"; done
    delay_ms=$(( RANDOM % (run_ms + 1) ))
    "$cli" process --flight "$root/long" "${outputs[@]}" > /dev/null 2>&1 &
    pid=$!
    sleep "$(seconds "$delay_ms")"
    kill -s "$sig" "$pid" 2>/dev/null || true
    set +e; wait "$pid"; code=$?; set -e
    no_partials "$dir" "process after SIG$sig at $delay_ms of $run_ms ms"
    if [ "$code" -eq 0 ]; then
      cmp -s "$dir/map.geojson" "$root/complete/map.geojson" || fail "SIG$sig came late, but map.geojson is not the new one"
      echo "SIG$sig at $delay_ms ms: too late, the run had finished: the complete new outputs"
    else
      [ "$code" -gt 128 ] || fail "SIG$sig at $delay_ms ms: exit $code, not ended by the signal"
      kept=0
      for f in map.gpkg map.geojson map.kml mosaic.tif; do grep -qx "$old" "$dir/$f" && kept=$((kept + 1)); done
      if [ "$kept" -eq 4 ]; then
        echo "SIG$sig at $delay_ms of $run_ms ms: exit $code, every old output kept, no partial file"
      elif [ "$kept" -eq 0 ] && cmp -s "$dir/map.geojson" "$root/complete/map.geojson" \
           && cmp -s "$dir/map.kml" "$root/complete/map.kml"; then
        echo "SIG$sig at $delay_ms of $run_ms ms: exit $code after the outputs were in place: all new, complete"
      else
        fail "SIG$sig at $delay_ms ms: $kept of 4 old outputs kept: a mix of old and new"
      fi
    fi
  done
  ;;
live-signals)
  set -m
  for sig in INT TERM HUP; do
    out="$root/live-$sig.gpkg"
    # Files of this run only: with one shared log, the wait below could see the previous run's "frame" line
    # before this run's redirection had emptied it, and signal a program not yet set up (a false failure).
    log="$root/live-$sig.out"; err="$root/live-$sig.err"
    rm -f "$log" "$err"
    "$cli" live --flight "$flight" --rate 20 --loop --library "$library" --out "$out" > "$log" 2> "$err" &
    pid=$!
    for _ in $(seq 1 200); do grep -q "^frame " "$err" 2>/dev/null && break; sleep 0.05; done
    grep -q "^frame " "$err" || fail "live printed no frame: $(cat "$err")"
    kill -s "$sig" "$pid"
    set +e; wait "$pid"; code=$?; set -e
    [ "$code" -eq 0 ] || fail "live after SIG$sig: exit $code: $(cat "$err")"
    grep -q "^wrote $out" "$log" || fail "live after SIG$sig did not report the map: $(cat "$log")"
    "$cli" evaluate-map --map "$out" --truth "$truth" > /dev/null || fail "the map written after SIG$sig does not read"
    echo "live, SIG$sig: exit 0, map written: $(grep -o 'received [0-9]*, processed [0-9]*' "$log")"
  done
  # The terminal goes: stderr is a pipe whose reader ends after the first frame line.
  out="$root/live-PIPE.gpkg"
  set +e
  "$cli" live --flight "$flight" --rate 20 --loop --library "$library" --out "$out" 2>&1 > "$root/live.out" | head -n 1 > /dev/null
  set -e
  for _ in $(seq 1 100); do [ -f "$out" ] && break; sleep 0.05; done
  "$cli" evaluate-map --map "$out" --truth "$truth" > /dev/null || fail "no map after the pipe closed"
  grep -q "^wrote $out" "$root/live.out" || fail "live after SIGPIPE did not report the map"
  echo "live, closed pipe (SIGPIPE): map written"
  no_partials "$root" "live"
  ;;
*) fail "unknown case $case" ;;
esac
echo "$case: passed"
