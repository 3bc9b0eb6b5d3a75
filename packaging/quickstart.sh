#!/usr/bin/env bash
# The main job on the bundled demo flight: installs what is missing, builds, generates the demo flight and
# processes it. With a display it opens the workstation on the flight; headless it writes the outputs to
# build/demo-output/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SPECTRAMAP_BUILD_DIR:-$root/build}"
"$root/packaging/install-deps.sh"
"$root/packaging/build.sh" spectramap_programs

flight="$build/demo-flight"
out="$build/demo-output"
if [ ! -f "$flight/flight.json" ]; then
  "$build/bin/spectramap-cli" demo-data --out "$flight"
fi
mkdir -p "$out"

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${SPECTRAMAP_HEADLESS:-}" ]; then
  exec "$build/bin/spectramap" --flight "$flight"
fi
# The whole pipeline over the flight into one stitched, georeferenced map, then its agreement with the truth.
"$build/bin/spectramap-cli" process --flight "$flight" --measure sam --min-area-m2 0.1 \
  --out "$out/map.gpkg" --geojson "$out/map.geojson" --mosaic "$out/classes.tif"
"$build/bin/spectramap-cli" evaluate-map --map "$out/map.gpkg" --truth "$flight/truth.tif"
echo "quickstart: outputs in $out"
