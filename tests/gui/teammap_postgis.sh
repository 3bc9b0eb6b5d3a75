#!/usr/bin/env bash
# teammap_postgis.sh TESTS WORK: the workstation's team map against a real PostgreSQL + PostGIS, in the
# throw-away cluster pg_virtualenv starts (see tests/store/postgis_tests.sh); exit 77 (skip) where none can.
set -u
tests="$1"; work="$2"
skip() { echo "SKIP: $*"; exit 77; }
command -v pg_virtualenv >/dev/null || skip "pg_virtualenv not installed (apt install postgresql postgresql-common)"
ls /usr/share/postgresql/*/extension/postgis.control >/dev/null 2>&1 ||
  skip "PostGIS not installed (apt install postgresql-15-postgis-3)"
rm -rf "$work"; mkdir -p "$work"; chmod 755 "$work"
pg_virtualenv -t bash -c "touch '$work/started' && psql -qc 'CREATE EXTENSION postgis' &&
  SPECTRAMAP_TEST_POSTGIS=1 '$tests' publishesAndShowsAPostGisStore" >"$work/virtualenv.log" 2>&1
rc=$?
cat "$work/virtualenv.log"
[ -e "$work/started" ] || skip "the throw-away PostgreSQL cluster did not start (log above)"
# The cluster's password in none of the test's output.
if [ "$rc" = 0 ] && grep -q "password=wrong" "$work/virtualenv.log"; then echo "FAIL: a password in the output"; exit 1; fi
exit "$rc"
