#!/usr/bin/env bash
# teammap_postgis.sh TESTS WORK: the workstation's team map against a real PostgreSQL + PostGIS, in the
# throw-away cluster pg_virtualenv starts (as tests/store/postgis_tests.sh does); exit 77 (skip) where none
# can start. The cluster's random password must appear in none of the test's output.
set -u
tests="$1"; work="$2"
skip() { echo "SKIP: $*"; exit 77; }
command -v pg_virtualenv >/dev/null || skip "pg_virtualenv not installed (apt install postgresql postgresql-common)"
ls /usr/share/postgresql/*/extension/postgis.control >/dev/null 2>&1 ||
  skip "PostGIS not installed (apt install postgresql-15-postgis-3)"
rm -rf "$work"; mkdir -p "$work"; chmod 755 "$work"
cat >"$work/inner.sh" <<INNER
touch '$work/started'
psql -qc 'CREATE EXTENSION postgis' || exit 1
SPECTRAMAP_TEST_POSTGIS=1 '$tests' publishesAndShowsAPostGisStore >'$work/test.log' 2>&1
rc=\$?
cat '$work/test.log'
if grep -qF -- "\$PGPASSWORD" '$work/test.log'; then echo "FAIL: the cluster's password in the output"; exit 1; fi
exit \$rc
INNER
pg_virtualenv -t bash "$work/inner.sh" >"$work/virtualenv.log" 2>&1
rc=$?
cat "$work/virtualenv.log"
[ -e "$work/started" ] || skip "the throw-away PostgreSQL cluster did not start (log above)"
exit "$rc"
