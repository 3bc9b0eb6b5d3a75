#!/usr/bin/env bash
# Runs inside pg_virtualenv (see postgis_tests.sh): the PostGIS cases of the store tests, the CLI against
# the server, the published layers read by OGR's PostgreSQL driver alone (what QGIS does), and no password
# in any output or log.
set -u
tests="$1"; cli="$2"; work="$3"
touch "$work/started"
fail=0
check() {  # check NAME COMMAND...: runs, logs to $work/NAME.log, counts a failure
  local name="$1"; shift
  if "$@" >"$work/$name.log" 2>&1; then echo "ok   $name"; else echo "FAIL $name"; cat "$work/$name.log"; fail=1; fi
}
psql -qc 'CREATE EXTENSION postgis' >"$work/extension.log" 2>&1 || { cat "$work/extension.log"; exit 1; }
pg="PG:dbname=$PGDATABASE"
export SPECTRAMAP_TEST_POSTGIS=1
check gtest "$tests" --gtest_filter='*PostGis*:StoreAcrossBackEnds.*'
check demo-data "$cli" demo-data --out "$work/demo" --frames 6 --size 64x64 --bands 40
check process-publish "$cli" process --flight "$work/demo" --measure sam --out "$work/monday.gpkg" \
  --publish "$pg" --flight-id monday
# The libpq service file pg_virtualenv wrote (PGSYSCONFDIR/pg_service.conf): service = the server version.
check publish-service "$cli" publish --map "$work/monday.gpkg" --to "PG:service=$PGVERSION dbname=$PGDATABASE" \
  --flight-id tuesday --name "Tuesday"
check flights-json bash -c "'$cli' flights --store '$pg' --json | grep -q '\"flight_id\": \"tuesday\"'"
check flights-text bash -c "'$cli' flights --store '$pg' | grep -Eq '^  monday .*6 frames'"
# No Spectramap code: GDAL's own tool over the PostgreSQL driver sees every layer with its flight_id.
for layer in flights features footprints latest changes; do
  check "ogrinfo-$layer" bash -c "ogrinfo -ro -so '$pg' $layer | grep -q 'flight_id: String'"
done
check ogrinfo-filter bash -c "ogrinfo -ro -q '$pg' -sql \"SELECT count(*) AS n FROM features WHERE flight_id = 'tuesday'\" | grep -Eq 'n \\(Integer[0-9]*\\) = [1-9]'"
check remove bash -c "'$cli' flights --store '$pg' --remove tuesday && '$cli' flights --store '$pg' | grep -q '^1 flights'"
# A wrong password given in the string: refused by the server, the string shown redacted.
"$cli" flights --store "$pg password=wrong$PGPASSWORD" >"$work/wrong-password.log" 2>&1
check wrong-password-refused bash -c "grep -q 'PG:dbname=$PGDATABASE password=\*\*\*: ' '$work/wrong-password.log' &&
  grep -q 'password authentication failed' '$work/wrong-password.log'"
logs="$(dirname "${PG_CLUSTER_CONF_ROOT:-/nonexistent}")/log"
# The kill -9 test's children died inside their transactions (the server saw them go, and rolled back).
check killed-in-transaction bash -c "grep -h 'unexpected EOF on client connection with an open transaction' '$logs'/*.log | wc -l | grep -qv '^0$'"
# A database without PostGIS is refused, not filled with bytea geometries.
createdb plain
check no-postgis bash -c "'$cli' flights --store PG:dbname=plain 2>&1 | grep -q 'PG:dbname=plain: the database has no PostGIS'"
# The cluster's password in no output of ours and no server log.
if grep -rlF -- "$PGPASSWORD" "$work" "$logs" 2>/dev/null; then
  echo "FAIL the password appears in the files above"; fail=1
else
  echo "ok   no password in $(find "$work" "$logs" -type f 2>/dev/null | wc -l) output and log files"
fi
exit "$fail"
