#!/bin/sh
# Writes the packaging report into docs/packaging.md, between its
# "packaging-report" markers: the versions, the series hash, the packages
# built and the build time (from packaging/build-osg-debs.sh's cache), and the
# results of packaging/lintian-compare.sh, packaging/abi-check.sh and
# packaging/clean-system-test.sh from their results folders.
# packaging_report_matches_series fails when the series changes afterwards.
# Usage: packaging/write-report.sh [BUILD_DIR]   (default build: where the
#        three commands above wrote build/lintian, build/abi-check, build/clean-system)
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$repo/build}
doc="$repo/docs/packaging.md"
debs=$(sh "$repo/packaging/build-osg-debs.sh" | tail -n 1)
. "$debs/build-info"
[ "$series_hash" = "$(sh "$repo/packaging/series-hash.sh")" ] ||
  { echo "write-report: $debs was built from another series" >&2; exit 1; }
for part in lintian/report.txt abi-check/report.txt clean-system/summary.txt; do
  [ -f "$build/$part" ] || { echo "write-report: $build/$part is missing: run its command first" >&2; exit 1; }
done

section=$(mktemp)
trap 'rm -f "$section"' EXIT
fence='```'
{
  echo "<!-- packaging-report:begin (packaging/write-report.sh writes this section; do not edit) -->"
  echo "## Report of the last packaging run"
  echo
  echo "- Debian source: openscenegraph $debian_version; built as **$deb_version**"
  echo "- Series hash: \`$series_hash\` (packaging/series-hash.sh)"
  echo "- \`dpkg-buildpackage -B\` with $jobs jobs: $((build_seconds / 60)) min $((build_seconds % 60)) s, finished $built_on"
  echo
  echo "| package | version | size (KiB) |"
  echo "|---|---|---:|"
  for deb in "$debs"/*.deb; do
    echo "| $(dpkg-deb -f "$deb" Package) | $(dpkg-deb -f "$deb" Version) | $(( $(stat -c %s "$deb") / 1024 )) |"
  done
  echo
  echo "### lintian (packaging/lintian-compare.sh)"
  echo
  echo "$fence"; cat "$build/lintian/report.txt"; echo "$fence"
  echo
  echo "### ABI (packaging/abi-check.sh)"
  echo
  echo "$fence"; cat "$build/abi-check/report.txt"; echo "$fence"
  echo
  echo "### Clean system (packaging/clean-system-test.sh)"
  echo
  echo "$fence"; cat "$build/clean-system/summary.txt"; echo "$fence"
  echo "<!-- packaging-report:end -->"
} >"$section"

if [ -f "$doc" ] && grep -q '^<!-- packaging-report:begin' "$doc"; then
  awk -v section="$section" '
    /^<!-- packaging-report:begin/ { while ((getline line < section) > 0) print line; skip = 1; next }
    /^<!-- packaging-report:end/ { skip = 0; next }
    !skip { print }' "$doc" >"$doc.new"
  mv "$doc.new" "$doc"
else
  { [ -f "$doc" ] && cat "$doc" && echo; cat "$section"; } >"$doc.new"
  mv "$doc.new" "$doc"
fi
echo "write-report: updated $doc"
