#!/usr/bin/env bash
# disk_full_test.sh CLI WORK_DIR CUBE LIBRARY: a write that runs out of space (simulated with a 1 KiB file size
# limit, which makes write() fail with EFBIG as a full disk makes it fail with ENOSPC) must fail with a message
# and exit 1, leave the good file that was there untouched, and leave no partial file behind.
set -euo pipefail
cli="$1"; work="$2"; cube="$3"; library="$4"
dir="$work/disk-full"
rm -rf "$dir" && mkdir -p "$dir"
printf 'a good file from an earlier run\n' > "$dir/labels.tif"
set +e
output="$(bash -c 'trap "" XFSZ; ulimit -f 1; exec "$@"' limit "$cli" classify --cube "$cube" --library "$library" \
          --out "$dir/labels.tif" 2>&1)"
code=$?
set -e
echo "$output"
[ "$code" -eq 1 ] || { echo "expected exit 1, got $code"; exit 1; }
echo "$output" | grep -Eq "labels.*(File too large|No space left)" || { echo "no clear message"; exit 1; }
[ "$(cat "$dir/labels.tif")" = "a good file from an earlier run" ] || { echo "the good file was replaced"; exit 1; }
if ls -A "$dir" | grep -q partial; then echo "a partial file was left behind: $(ls -A "$dir")"; exit 1; fi
echo "disk full: exit 1, old file kept, no partial file"
