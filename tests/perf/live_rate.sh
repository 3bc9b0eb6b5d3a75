#!/usr/bin/env bash
# live_rate.sh BUILD_DIR [WORK_DIR]: the sustained live-mapping rate on the default demo flight (6 frames of
# 200 x 200 px x 164 bands) replayed as fast as possible with room to queue every frame, and the frames dropped
# when the replay is forced far above that rate into a one-frame queue. Prints the live reports as JSON.
set -euo pipefail
build="$1"; work="${2:-$(mktemp -d)}"
cli="$build/bin/spectramap-cli"
[ -f "$work/demo/flight.json" ] || "$cli" demo-data --out "$work/demo" >/dev/null
echo "# sustained: --fast --queue 64, 10 loops of the 6 frames"
"$cli" live --flight "$work/demo" --fast --loop --max-frames 60 --queue 64 --min-area-m2 0.1 \
    --out "$work/live_fast.gpkg" --json 2>/dev/null
echo "# recorded times (the demo flight's own pace)"
"$cli" live --flight "$work/demo" --min-area-m2 0.1 --out "$work/live_recorded.gpkg" --json 2>/dev/null
echo "# forced: --rate 200 --queue 1, 60 frames"
"$cli" live --flight "$work/demo" --rate 200 --loop --max-frames 60 --queue 1 --min-area-m2 0.1 \
    --out "$work/live_forced.gpkg" --json 2>/dev/null
