#!/bin/sh
# lintian on the patched OSG packages against lintian on Debian's own build of
# the same source (the binary packages the archive publishes, apt-get
# download): the series may add no tag. Every tag of the new package
# openscenegraph-plugin-exr counts as added, since stock has no such package.
# Debug-symbol packages are left out on both sides (the archive's are not
# reachable here).
# Usage: packaging/lintian-compare.sh [RESULTS_DIR]   (default build/lintian)
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
sh "$repo/packaging/install-packaging-deps.sh"
results=${1:-$repo/build/lintian}
command -v lintian >/dev/null || { echo "lintian-compare: lintian is missing (tools/install-deps.sh)" >&2; exit 1; }
debs=$(sh "$repo/packaging/build-osg-debs.sh" | tail -n 1)
. "$debs/build-info"

rm -rf "$results"
mkdir -p "$results/stock"
patched=""
packages=""
for deb in "$debs"/*.deb; do
  case $deb in *-dbgsym_*) continue ;; esac
  patched="$patched $deb"
  packages="$packages $(dpkg-deb -f "$deb" Package)"
done
for package in $packages; do
  version=$(apt-cache madison "$package" | awk -F'|' '{ gsub(/ /, "", $2); print $2 }' | grep -v osgrt | head -n 1)
  [ -n "$version" ] || continue # a package stock does not have
  (cd "$results/stock" && apt-get download "$package=$version" >/dev/null 2>&1) ||
    { echo "lintian-compare: cannot download $package=$version" >&2; exit 1; }
done

# One tag per line: "E: package: tag detail". Versions are not part of a tag's
# identity: a relation's version in a detail ("Depends: libopenthreads21 (=
# 3.6.5+dfsg1-8+osgrt1)") and the package versions themselves become VERSION,
# so that only the tag and its object are compared.
escape() { printf '%s\n' "$1" | sed 's/[.]/\\&/g'; }
version_pattern="$(escape "$deb_version")\|$(escape "$debian_version")\(+b[0-9]*\)\{0,1\}"
normalise() {
  sed -n 's/^\([EWIPX]\): \([^ :]*\)\( [^:]*\)\{0,1\}: \(.*\)$/\1: \2: \4/p' |
    sed "s/($version_pattern)/(VERSION)/g; s/([<>=]* [^)]*)/(VERSION)/g; s/$version_pattern/VERSION/g" | sort -u
}
# shellcheck disable=SC2086
lintian --tag-display-limit 0 $patched 2>&1 | tee "$results/patched.txt" | normalise >"$results/patched.tags" || true
# shellcheck disable=SC2086
lintian --tag-display-limit 0 "$results"/stock/*.deb 2>&1 | tee "$results/stock.txt" | normalise >"$results/stock.tags" || true
comm -13 "$results/stock.tags" "$results/patched.tags" >"$results/added.tags"
comm -23 "$results/stock.tags" "$results/patched.tags" >"$results/gone.tags"

{
  echo "lintian $(lintian --version | awk '{ print $2 }'), patched $deb_version against stock:"
  echo "  stock packages: $(ls "$results"/stock | tr '\n' ' ')"
  echo "  tags on stock: $(wc -l <"$results/stock.tags"), on patched: $(wc -l <"$results/patched.tags")"
  echo "  stock's tags:"; sed 's/^/    /' "$results/stock.tags"
  echo "  added by the series: $(wc -l <"$results/added.tags")"; sed 's/^/    /' "$results/added.tags"
  echo "  gone with the series: $(wc -l <"$results/gone.tags")"; sed 's/^/    /' "$results/gone.tags"
} >"$results/report.txt"
if [ -s "$results/added.tags" ]; then verdict=FAIL; else verdict=PASS; fi
echo "lintian-compare: $verdict" >>"$results/report.txt"
cat "$results/report.txt"
[ "$verdict" = PASS ]
