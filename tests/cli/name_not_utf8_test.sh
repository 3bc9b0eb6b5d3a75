#!/usr/bin/env bash
# name_not_utf8_test.sh CLI BAD_DIR: `info` and `classify --cube` on a cube whose file name is not UTF-8
# (Latin-1 "café.hdr", written by make_bad_inputs.sh) read it: the name reaches the reader as its bytes; and
# every output option writes under such a name.
set -u
cli="$1"; bad="$2"; expect="$(dirname "$0")/expect.sh"
name="$bad/caf"$'\xe9'".hdr"
"$expect" 0 '"bands": 4' -- "$cli" info --json "$name" || exit 1
"$expect" 0 'grass +1 px +100.0 %' -- "$cli" classify --cube="$name" --library "$bad/good.json" --out "$bad/cafe.tif"
[ $? -eq 0 ] || exit 1
# Outputs with such names: each file lands under exactly its bytes (staged writer, GDAL and OGR), and the
# "wrote" line names it as given.
e=$'\xe9'
rm -rf "$bad/out$e" && mkdir "$bad/out$e" || exit 1
o="$bad/out$e"
"$expect" 0 'grass +1 px' -- "$cli" classify --cube "$bad/one.hdr" --library "$bad/good.json" --out "$o/labels$e.tif" \
  --scores "$o/scores$e.img" || exit 1
"$expect" 0 "wrote $o/map$e.gpkg" -- "$cli" process --flight "$bad/flight" --out "$o/map$e.gpkg" \
  --shapefile "$o/shp$e" --geojson "$o/map$e.geojson" --kml "$o/map$e.kml" --mosaic "$o/mosaic$e.tif" \
  --ontology "$o/map$e.ttl" || exit 1
"$expect" 0 "wrote $o/rgb$e.png" -- "$cli" render --cube "$bad/flight/frames/frame_000.img" --out "$o/rgb$e.png" || exit 1
"$expect" 0 "class .tarp." -- "$cli" library pick --cube "$bad/flight/frames/frame_000.img" --pixel 1,1 --name tarp \
  --library "$o/lib$e.json" || exit 1
"$expect" 0 "" -- "$cli" evaluate --labels "$o/labels$e.tif" --truth "$o/labels$e.tif" --csv "$o/acc$e.csv" || exit 1
"$expect" 0 "" -- "$cli" evaluate-map --map "$o/map$e.gpkg" --truth "$bad/flight/truth.tif" || exit 1
for f in "labels$e.tif" "scores$e.img" "scores$e.hdr" "map$e.gpkg" "shp$e" "map$e.geojson" "map$e.kml" \
         "mosaic$e.tif" "map$e.ttl" "rgb$e.png" "acc$e.csv" "lib$e.json"; do
  [ -e "$o/$f" ] || { echo "missing output $f"; ls "$o"; exit 1; }
done
# Nothing else: no file under a decoded (U+FFFD) name, no leftover partial file.
extra="$(ls -A "$o" | grep -v $'\xe9' || true)"; [ -z "$extra" ] || { echo "unexpected files: $extra"; exit 1; }
leftover="$(ls -A "$o" | grep partial || true)"; [ -z "$leftover" ] || { echo "partial files left: $leftover"; exit 1; }
exit 0
