#!/usr/bin/env bash
# live_failed_frame_test.sh CLI WORK: a live replay over a flight whose second frame's data file is cut short
# ends with exit 1 and names that frame, its file and the problem (on stderr and in the JSON report).
set -euo pipefail
cli="$1"; work="$2/live-failed-frame"
rm -rf "$work"
"$cli" demo-data --out "$work" --frames 3 --size 40x40 --bands 30 > /dev/null
truncate -s 1000 "$work/frames/frame_001.img"
set +e
output="$("$cli" live --flight "$work" --fast --out "$work/map.gpkg" --json 2> "$work/stderr.txt")"
code=$?
set -e
[ "$code" -eq 1 ] || { echo "expected exit 1, got $code"; cat "$work/stderr.txt"; exit 1; }
grep -Eq 'frame 1 .*frame_001\.(img|hdr)' "$work/stderr.txt" || { echo "stderr does not name the frame:"; cat "$work/stderr.txt"; exit 1; }
printf '%s' "$output" | grep -q '"errors": \[' || { echo "no errors in the JSON report"; printf '%s\n' "$output"; exit 1; }
printf '%s' "$output" | grep -Eq '"frame 1 .*frame_001' || { echo "the JSON errors do not name the frame"; printf '%s\n' "$output"; exit 1; }
printf '%s' "$output" | grep -q '"processed": 2,' || { echo "the other frames were not mapped"; printf '%s\n' "$output"; exit 1; }
echo "the failed frame is named; the other two are mapped"
