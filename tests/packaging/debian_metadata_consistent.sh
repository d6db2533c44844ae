#!/bin/sh
# debian/ read the way dpkg and debhelper read it, without building: the changelog parses and its
# version is the project's (a native package: no Debian revision); every relation on the patched
# OSG (libopenscenegraph161, openscenegraph-plugin-exr, libopenscenegraph-dev) is a >= that
# Debian's stock 3.6.5+dfsg1-8 and its binNMU +b2 do not satisfy and the patched build
# (version: packaging/build-osg-debs.sh's defaults, today 3.6.5+dfsg1-8+osgrt1) does, and the plugin and the tools have
# one; the control file has the fields the brief fixes and no address of any host; every tool the
# tools package installs has a manual page that debian/rules generates.
#
# Usage: debian_metadata_consistent.sh SOURCE_DIR
set -eu
src=$1
debian=$src/debian
fail() { echo "FAIL: $*"; exit 1; }
stock_versions="3.6.5+dfsg1-8 3.6.5+dfsg1-8+b2"
# The patched build's version has one definition: packaging/build-osg-debs.sh's defaults.
builder=$src/packaging/build-osg-debs.sh
debian_default=$(sed -n 's/^debian_version=${OSGRT_OSG_DEBIAN_VERSION:-\([^}]*\)}$/\1/p' "$builder")
suffix_default=$(sed -n 's/^local_suffix=${OSGRT_DEB_LOCAL_SUFFIX:-\([^}]*\)}$/\1/p' "$builder")
[ -n "$debian_default" ] && [ -n "$suffix_default" ] ||
  fail "cannot read the default debian_version and local_suffix of $builder"
patched_version=$debian_default$suffix_default

# The changelog, as dpkg-buildpackage reads it.
# dpkg-parsechangelog only warns about a malformed entry: a warning fails here.
complaints=$(dpkg-parsechangelog -l "$debian/changelog" 2>&1 >/dev/null) ||
  fail "debian/changelog does not parse: $complaints"
[ -z "$complaints" ] || fail "debian/changelog: $complaints"
version=$(dpkg-parsechangelog -l "$debian/changelog" -S Version)
source=$(dpkg-parsechangelog -l "$debian/changelog" -S Source)
project_version=$(sed -n 's/^project(osgRaytrace VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
[ -n "$project_version" ] || fail "no project(osgRaytrace VERSION ...) in CMakeLists.txt"
[ "$version" = "$project_version" ] ||
  fail "debian/changelog's version $version is not the project's $project_version (CMakeLists.txt)"
format=$(cat "$debian/source/format")
[ "$format" = "3.0 (native)" ] || fail "debian/source/format is '$format', expected '3.0 (native)'"
case $version in *-*) fail "native package with a Debian revision: $version" ;; esac
grep -q "^Source: $source\$" "$debian/control" ||
  fail "debian/control's Source is not the changelog's '$source'"

# Fields.
grep -qx 'Standards-Version: 4.6.2' "$debian/control" || fail "Standards-Version is not 4.6.2"
grep -q 'debhelper-compat (= 13)' "$debian/control" || fail "no debhelper-compat (= 13) in Build-Depends"
if grep -Eq '^(Homepage|Vcs-[A-Za-z]+):' "$debian/control"; then
  fail "debian/control has a Homepage or Vcs field: $(grep -E '^(Homepage|Vcs-)' "$debian/control")"
fi
if grep -Eq '://|@[A-Za-z0-9-]+\.(com|org|net|io)\b' "$debian/control" "$debian/changelog"; then
  fail "an address of a host in debian/control or debian/changelog"
fi
[ -x "$debian/rules" ] || fail "debian/rules is not executable"
head -n1 "$debian/rules" | grep -qx '#!/usr/bin/make -f' || fail "debian/rules is not a make file"
grep -q 'dh $@ --buildsystem=cmake' "$debian/rules" || fail "debian/rules does not run dh with cmake"

# Relations on the patched OSG, one paragraph of debian/control at a time.
for package in openscenegraph-plugin-raytrace osgraytrace-tools; do
  awk -v p="$package" '/^Package:/ { on = ($2 == p) } on' "$debian/control" |
    grep -q 'libopenscenegraph161 (>=' || fail "$package does not depend on a versioned libopenscenegraph161"
done
relations=$(awk '/^[A-Z][A-Za-z-]*:/ { field = $1 } field ~ /^(Depends|Build-Depends|Pre-Depends):$/' \
              "$debian/control" | grep -oE '(libopenscenegraph161|libopenscenegraph-dev|openscenegraph-plugin-exr) \([^)]*\)')
[ -n "$relations" ] || fail "no relation on the patched OSG packages in debian/control"
while IFS= read -r relation; do
  name=${relation%% *}
  op=$(echo "$relation" | sed 's/.*(\([<>=]*\) .*/\1/')
  min=$(echo "$relation" | sed 's/.*([<>=]* \(.*\))/\1/')
  [ "$op" = ">=" ] || fail "$relation: expected '>='"
  for stock in $stock_versions; do
    if dpkg --compare-versions "$stock" ge "$min"; then
      fail "$relation is satisfied by Debian's stock $stock"
    fi
  done
  dpkg --compare-versions "$patched_version" ge "$min" ||
    fail "$relation is not satisfied by the patched build $patched_version"
  echo "ok: $relation: stock ($stock_versions) no, patched $patched_version yes"
done <<EOF
$relations
EOF
checked=$(echo "$relations" | wc -l)

# Manual pages: every tool installed has one, and debian/rules makes each one listed.
# A backend osgrt-render runs (osgrt-render-egl, -osmesa) may share its page by a link.
for tool in $(sed -n 's|^usr/bin/||p' "$debian/osgraytrace-tools.install"); do
  grep -q "/$tool.1\$" "$debian/osgraytrace-tools.manpages" ||
    grep -Eq "^usr/share/man/man1/[a-z-]+\.1\.gz usr/share/man/man1/$tool\.1\.gz\$" \
      "$debian/osgraytrace-tools.links" 2>/dev/null ||
    fail "usr/bin/$tool has no manual page in debian/osgraytrace-tools.manpages or .links"
done
for page in $(cat "$debian/osgraytrace-tools.manpages"); do
  name=$(basename "$page")
  grep -q -- "--output=\$(MANDIR)/$name " "$debian/rules" || fail "debian/rules does not generate $page"
done
echo "ok: changelog $source $version, $checked relations on the patched OSG, manual pages for every tool"
