#!/usr/bin/env bash
# name_not_utf8_test.sh CLI BAD_DIR: `info` and `classify --cube` on a cube whose file name is not UTF-8
# (Latin-1 "café.hdr", written by make_bad_inputs.sh) read it: the name reaches the reader as its bytes.
set -u
cli="$1"; bad="$2"; expect="$(dirname "$0")/expect.sh"
name="$bad/caf"$'\xe9'".hdr"
"$expect" 0 '"bands": 4' -- "$cli" info --json "$name" || exit 1
"$expect" 0 'grass +1 px +100.0 %' -- "$cli" classify --cube="$name" --library "$bad/good.json" --out "$bad/cafe.tif"
