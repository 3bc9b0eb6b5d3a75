#!/usr/bin/env bash
# postgis_tests.sh STORE_TESTS CLI WORK: the team map against a real PostgreSQL + PostGIS. pg_virtualenv
# (postgresql-common) creates a throw-away cluster in a temporary folder on a free port (as root the server
# runs as the postgres user), sets PGHOST/PGPORT/PGUSER/PGDATABASE and a random PGPASSWORD, runs
# postgis_inner.sh and drops the cluster. Exit 77 (CTest's skip) where no server can start here.
set -u
tests="$1"; cli="$2"; work="$3"
here="$(cd "$(dirname "$0")" && pwd)"
skip() { echo "SKIP: $*"; exit 77; }
command -v pg_virtualenv >/dev/null || skip "pg_virtualenv not installed (apt install postgresql postgresql-common)"
ls /usr/share/postgresql/*/extension/postgis.control >/dev/null 2>&1 ||
  skip "PostGIS not installed (apt install postgresql-15-postgis-3)"
command -v ogrinfo >/dev/null || skip "ogrinfo not installed (apt install gdal-bin)"
rm -rf "$work"; mkdir -p "$work"
chmod 755 "$work"
pg_virtualenv -t bash "$here/postgis_inner.sh" "$tests" "$cli" "$work" >"$work/virtualenv.log" 2>&1
rc=$?
cat "$work/virtualenv.log"
[ -e "$work/started" ] || skip "the throw-away PostgreSQL cluster did not start (log above)"
exit "$rc"
