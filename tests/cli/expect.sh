#!/usr/bin/env bash
# expect.sh EXIT_CODE REGEX -- COMMAND...: runs COMMAND, passes when it exits with EXIT_CODE and its combined
# output matches REGEX (extended grep). For CLI tests that check both the exit code and the message.
set -u
expected="$1"; regex="$2"; shift 3
output="$("$@" 2>&1)"; code=$?
if [ "$code" -ne "$expected" ]; then
  printf 'expected exit %s, got %s\n%s\n' "$expected" "$code" "$output"; exit 1
fi
if ! printf '%s' "$output" | grep -Eq -- "$regex"; then
  printf 'output does not match /%s/:\n%s\n' "$regex" "$output"; exit 1
fi
# A command that asks its parser for an option it never declared (Qt prints a warning and reads it as unset):
# a renamed or removed option still read somewhere. It also writes to stderr before the run is set up, where a
# closed terminal ends the program.
if printf '%s' "$output" | grep -q -- "QCommandLineParser: option not defined"; then
  printf 'the command reads an option it does not declare:\n%s\n' "$output"; exit 1
fi
exit 0
