#!/usr/bin/env bash
# antimeridian_test.sh CLI FLIGHT OUT_DIR: a flight whose footprints cross 180 degrees of longitude maps in one
# UTM zone (the first frame's, 60), and its GeoJSON and KML are split at the antimeridian (RFC 7946): every
# polygon part lies on one side, none spans the globe the other way round.
set -u
cli="$1"; flight="$2"; out="$3"; expect="$(dirname "$0")/expect.sh"
rm -f "$out"/am.gpkg "$out"/am.geojson "$out"/am.kml
"$expect" 0 "2 of 2 frames, .*EPSG:32660" -- "$cli" process --flight "$flight" --out "$out/am.gpkg" \
  --geojson "$out/am.geojson" --kml "$out/am.kml" || exit 1
python3 - "$out/am.geojson" "$out/am.kml" <<'PY' || exit 1
import json, re, sys
def parts(geometry):
    if geometry["type"] == "Polygon": return [geometry["coordinates"]]
    return geometry["coordinates"]
east = west = 0
for feature in json.load(open(sys.argv[1]))["features"]:
    for polygon in parts(feature["geometry"]):
        lons = [p[0] for ring in polygon for p in ring]
        if max(lons) - min(lons) > 1: sys.exit(f"a polygon part spans {min(lons)}..{max(lons)} degrees")
        east += min(lons) > 0; west += max(lons) < 0
if not (east and west): sys.exit(f"the GeoJSON is not split at 180 degrees ({east} parts east, {west} west)")
kml = open(sys.argv[2]).read()
east = west = 0
for polygon in re.findall(r"<Polygon>.*?</Polygon>", kml, re.S):
    lons = [float(x) for x in re.findall(r"(-?[0-9.]+),-?[0-9.]+(?:,[-0-9.]+)?", polygon)]
    if max(lons) - min(lons) > 1: sys.exit(f"a KML polygon spans {min(lons)}..{max(lons)} degrees")
    east += min(lons) > 0; west += max(lons) < 0
if not (east and west): sys.exit(f"the KML is not split at 180 degrees ({east} polygons east, {west} west)")
PY
