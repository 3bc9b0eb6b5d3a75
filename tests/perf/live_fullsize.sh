#!/usr/bin/env bash
# live_fullsize.sh BUILD_DIR [WORK_DIR] [RATES...]: live mapping of full-size camera frames (1886 x 1886 x 164
# uint8, 583 MB each) replayed at fixed rates, 48 frames per rate (the 6-frame flight looped), queue of 2, SAM.
# One line per rate: received / processed / dropped, latency median and p95, sustained rate, and the mean
# per-frame stage times. Needs about 3.5 GB of disk for the flight and 2.5 GB of memory; the flight's files
# should sit in the page cache (the script reads them once first), as a camera's frames sit in memory.
set -euo pipefail
build="$1"; work="${2:-/tmp/spectramap-live-fullsize}"; shift $(( $# >= 2 ? 2 : 1 ))
rates=("$@"); [ ${#rates[@]} -gt 0 ] || rates=(4 5 6)
cli="$build/bin/spectramap-cli"
[ -f "$work/flight.json" ] || "$cli" demo-data --out "$work" --size 1886x1886 --frames 6 >/dev/null
cat "$work"/frames/*.img >/dev/null
for rate in "${rates[@]}"; do
    "$cli" live --source replay --flight "$work" --library "$work/library.json" --measure sam --rate "$rate" \
        --loop --max-frames 48 --queue 2 --min-area-m2 0.1 --heading-north grid --out "$work/live.gpkg" \
        --json 2>/dev/null |
        python3 -c "
import json, sys
d = json.load(sys.stdin); s = d['stage_ms_mean']
print('rate %s Hz: received %d processed %d dropped %d, latency median %.0f p95 %.0f ms, sustained %.2f Hz'
      ' | read %.0f, classification %.0f, contours %.1f, filter %.1f, approximation %.1f, georeferencing %.1f,'
      ' stitching %.1f ms' % ('$rate', d['received'], d['processed'], d['dropped'], d['latency_ms_median'],
      d['latency_ms_p95'], d['rate_hz'], s['read'], s['classification'], s['contour_extraction'],
      s['size_filtering'], s['polygon_approximation'], s['georeferencing'], s['stitching']))"
done
