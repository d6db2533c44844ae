#!/bin/sh
# packaging_report_matches_series: docs/packaging.md holds the report of a
# packaging run (packaging/write-report.sh) for the current osg-patches/series,
# and that run passed: lintian-compare, abi-check and clean-system-test each
# recorded PASS. A changed series without a new packaging run fails here.
# Usage: packaging_report_matches_series.sh [PATCHES_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
doc="$source_dir/docs/packaging.md"
current=$(sh "$source_dir/packaging/series-hash.sh" ${1:+"$1"})

[ -f "$doc" ] || { echo "FAIL: $doc is missing"; exit 1; }
report=$(sed -n '/^<!-- packaging-report:begin/,/^<!-- packaging-report:end/p' "$doc")
[ -n "$report" ] || { echo "FAIL: $doc has no packaging report (run packaging/write-report.sh)"; exit 1; }
recorded=$(echo "$report" | sed -n 's/^- Series hash: `\([0-9a-f]*\)`.*/\1/p')
echo "series hash: current $current, recorded in $doc: ${recorded:-none}"
status=0
if [ "$recorded" != "$current" ]; then
  echo "FAIL: the packaging report is of another series: rerun the packaging commands (docs/packaging.md, 'Reproduce')"
  status=1
fi
for verdict in lintian-compare abi-check clean-system-test; do
  line=$(echo "$report" | grep "^$verdict: " || true)
  echo "${line:-$verdict: no verdict}"
  [ "$line" = "$verdict: PASS" ] || { echo "FAIL: the report's $verdict did not pass"; status=1; }
done
exit "$status"
