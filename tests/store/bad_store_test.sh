#!/usr/bin/env bash
# bad_store_test.sh CLI WORK: bad store strings are clear errors (exit 1, the store named, the problem
# said), and a password given in the string appears in no output. No server needed.
set -u
cli="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
fail=0
expect() {  # expect EXIT REGEX COMMAND...
  local code="$1" regex="$2"; shift 2
  local out; out="$("$@" 2>&1)"; local rc=$?
  if [ "$rc" -ne "$code" ] || ! printf '%s' "$out" | grep -Eq -- "$regex"; then
    printf 'FAIL (exit %s, wanted %s /%s/): %s\n%s\n' "$rc" "$code" "$regex" "$*" "$out"; fail=1
  elif printf '%s' "$out" | grep -q "hunter2"; then
    printf 'FAIL the password is in the output: %s\n%s\n' "$*" "$out"; fail=1
  else
    printf 'ok   %s\n' "$*"
  fi
}
printf 'not a database\n' >"$work/notes.gpkg"
expect 1 "/nonexistent/folder/team.gpkg: the folder /nonexistent/folder does not exist" \
  "$cli" flights --store /nonexistent/folder/team.gpkg
expect 1 "/nonexistent/folder/team.gpkg: the folder /nonexistent/folder does not exist" \
  "$cli" publish --map "$work/missing.gpkg" --to /nonexistent/folder/team.gpkg
expect 1 "notes.gpkg: not a GeoPackage" "$cli" flights --store "$work/notes.gpkg"
expect 1 "team.gpkg: no such map store" "$cli" flights --store "$work/team.gpkg"
expect 1 "team.txt: a new GeoPackage store wants the extension .gpkg" \
  "$cli" publish --map "$work/missing.gpkg" --to "$work/team.txt"
# Nothing listens on port 1: refused at once, the password hidden.
expect 1 "PG:host=127.0.0.1 port=1 dbname=maps user=u password=\*\*\*: PQconnectdb failed" \
  "$cli" flights --store "PG:host=127.0.0.1 port=1 dbname=maps user=u password=hunter2"
expect 1 "password=\*\*\*: PQconnectdb failed" \
  "$cli" publish --map "$work/missing.gpkg" --to "PG:host=127.0.0.1 port=1 dbname=maps password='hunter2'"
expect 1 "flight id \"a b\": use 1 to 64 letters" \
  "$cli" publish --map "$work/missing.gpkg" --to "$work/team.gpkg" --flight-id "a b"
expect 2 "give --remove or --changes, not both" "$cli" flights --store x.gpkg --remove a --changes a,b
exit "$fail"
