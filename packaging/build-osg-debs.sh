#!/bin/sh
# Builds Debian's openscenegraph source package with osg-patches/series added,
# the exr plugin enabled and shipped in a package of its own, and prints the
# folder holding the .debs (and their -dbgsym .debs) on the last line.
#
# Its own command, never part of .ci/run: on a 2-core machine the build takes
# over an hour (Debian's configuration builds every plugin, the examples and
# debug symbols). The result is cached like the fork, under $OSGRT_CACHE_DIR
# (default ~/.cache/osgraytrace), by a hash of the Debian version, this script
# and the series.
#
# What it changes in Debian's source, and why:
# - debian/patches: the series appended after Debian's 7 patches (they touch no
#   common file and apply with --fuzz=0).
# - Build-Depends: libopenexr-dev, so CMake finds OpenEXR 3 (patch 0002) and
#   builds osgdb_exr.
# - a binary package openscenegraph-plugin-exr for osgdb_exr.so, as Fedora's
#   OpenSceneGraph-OpenEXR: in libopenscenegraph161 it would add the OpenEXR 3
#   and Imath libraries to the dependencies of every OSG user (flightgear,
#   openmw, ...), who never asked for EXR.
# - a changelog entry with the local version $deb_version, above stock's
#   3.6.5+dfsg1-8 and its binNMUs (+b2), so packages built against these can
#   depend on them.
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${OSGRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/osgraytrace}
debian_version=${OSGRT_OSG_DEBIAN_VERSION:-3.6.5+dfsg1-8}
local_suffix=${OSGRT_DEB_LOCAL_SUFFIX:-+osgrt1}
deb_version="$debian_version$local_suffix"
jobs=${OSGRT_JOBS:-$(nproc)}
maintainer=${DEBFULLNAME:-osgRaytrace maintainers}
maintainer_email=${DEBEMAIL:-maintainers@osgraytrace.invalid}

series_hash=$( (cat "$repo/osg-patches/series"
                while read -r p; do [ -n "$p" ] && cat "$repo/osg-patches/$p"; done <"$repo/osg-patches/series") |
              sha256sum | cut -c1-16)
key=$( (echo "$deb_version"; echo "$series_hash"; cat "$0") | sha256sum | cut -c1-16)
out="$cache/osg-debs-$key"

if [ -f "$out/.osgrt-complete" ]; then
  echo "$out"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

mkdir -p "$cache"
exec 9>"$cache/.debs.lock"
echo "build-osg-debs: waiting for the lock $cache/.debs.lock" >&2
flock 9
if [ -f "$out/.osgrt-complete" ]; then echo "$out"; exit 0; fi

downloads="$cache/downloads"
mkdir -p "$downloads"
dsc="$downloads/openscenegraph_$(echo "$debian_version" | sed 's/^[0-9]*://').dsc"
if [ ! -f "$dsc" ]; then
  echo "build-osg-debs: fetching Debian source openscenegraph=$debian_version" >&2
  sh "$repo/tools/enable-deb-src.sh" >&2
  (cd "$downloads" && apt-get source --download-only "openscenegraph=$debian_version") >&2
fi

# A fixed source path keeps ccache hits from one run to the next (Debian's
# flags map the build path away with -ffile-prefix-map, the cwd still counts).
work="$cache/deb-work"
src="$work/openscenegraph-$(echo "$debian_version" | sed 's/^[0-9]*://; s/-[^-]*$//')"
rm -rf "$work"
mkdir -p "$work"
dpkg-source --no-check -x "$dsc" "$src" >&2

echo "build-osg-debs: adding osg-patches/series to debian/patches" >&2
# dpkg-source -x applied Debian's series; dpkg-buildpackage's
# dpkg-source --before-build applies these after them, with fuzz 0.
while read -r p; do
  [ -n "$p" ] || continue
  cp "$repo/osg-patches/$p" "$src/debian/patches/osgrt-$p"
  echo "osgrt-$p" >>"$src/debian/patches/series"
done <"$repo/osg-patches/series"

sed -i 's/^Build-Depends: debhelper-compat (= 12),$/&\n               libopenexr-dev,/' "$src/debian/control"
grep -q '^               libopenexr-dev,$' "$src/debian/control"
cat >>"$src/debian/control" <<'EOF'

Package: openscenegraph-plugin-exr
Section: libs
Architecture: any
Multi-Arch: same
Depends: ${misc:Depends},
         ${shlibs:Depends},
         libopenscenegraph161 (= ${binary:Version})
Description: 3D scene graph, OpenEXR image plugin
 A portable, high level graphics toolkit for the development of high performance
 graphics applications such as flight simulators, games, virtual reality or
 scientific visualization.  Providing an object orientated framework on top of
 OpenGL, it frees the developer from implementing and optimizing low level
 graphics calls, and provide many additional utilities for rapid development of
 graphics applications.
 .
 This package contains the osgDB plugin that reads and writes OpenEXR (.exr)
 images, built against OpenEXR 3.
EOF
echo 'usr/lib/*/osgPlugins-*/osgdb_exr.so' >"$src/debian/openscenegraph-plugin-exr.install"
cat >>"$src/debian/rules" <<'EOF'

# libopenscenegraph161.install takes every plugin; osgdb_exr.so goes to
# openscenegraph-plugin-exr alone.
override_dh_install-arch:
	dh_install -a -Nlibopenscenegraph161
	dh_install -plibopenscenegraph161 -Xosgdb_exr.so
EOF

{
  echo "openscenegraph ($deb_version) bookworm; urgency=medium"
  echo
  echo "  * Add the osgRaytrace patch series (series hash $series_hash):"
  while read -r p; do
    [ -n "$p" ] || continue
    echo "    - $p"
  done <"$repo/osg-patches/series"
  echo "  * Build-Depend on libopenexr-dev and ship osgdb_exr.so in the new"
  echo "    package openscenegraph-plugin-exr."
  echo
  echo " -- $maintainer <$maintainer_email>  $(date -R)"
  echo
  cat "$src/debian/changelog"
} >"$src/debian/changelog.new"
mv "$src/debian/changelog.new" "$src/debian/changelog"
dpkg-parsechangelog -l "$src/debian/changelog" -S Version | grep -qx "$deb_version"

echo "build-osg-debs: installing Build-Depends" >&2
$SUDO apt-get build-dep -y "$src" >&2

ccache_path=""
if command -v ccache >/dev/null 2>&1; then
  # A ccache of its own: this build's objects carry full debug information and
  # would evict the fork's and the project's entries from the shared one.
  export CCACHE_DIR="$cache/ccache-debs"
  export CCACHE_MAXSIZE="${OSGRT_DEBS_CCACHE_MAXSIZE:-8G}"
  ccache_path="/usr/lib/ccache:"
fi

log="$work/build.log"
echo "build-osg-debs: dpkg-buildpackage -B with $jobs jobs, log $log" >&2
start=$(date +%s)
if ! (cd "$src" && PATH="$ccache_path$PATH" DEB_BUILD_OPTIONS="parallel=$jobs nocheck" \
      dpkg-buildpackage -B -uc -us) >"$log" 2>&1; then
  tail -n 60 "$log" >&2
  echo "build-osg-debs: dpkg-buildpackage failed; full log: $log" >&2
  exit 1
fi
seconds=$(( $(date +%s) - start ))

rm -rf "$out"
mkdir -p "$out"
cp "$work"/*.deb "$work"/*.changes "$work"/*.buildinfo "$out/"
cp "$log" "$out/build.log"
{
  echo "debian_version=$debian_version"
  echo "deb_version=$deb_version"
  echo "series_hash=$series_hash"
  echo "key=$key"
  echo "build_seconds=$seconds"
  echo "jobs=$jobs"
  echo "built_on=$(date -u +%Y-%m-%dT%H:%M:%SZ)"
} >"$out/build-info"
cp "$out/build-info" "$out/.osgrt-complete"
echo "build-osg-debs: built in $seconds s:" >&2
ls "$out" >&2
echo "$out"
