#!/bin/sh
# Prints the directory that holds Debian's openscenegraph source package (.dsc, .orig.tar.gz,
# .debian.tar.xz): tools/build-osg-fork.sh's download cache when it has it, otherwise
# FETCH_DIR after fetching it there with apt-get source. Exits 77 (skip) when neither works.
# Usage: find-osg-source-package.sh FETCH_DIR
set -eu

fetch_dir=$1
cache=${OSGRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/osgraytrace}
debian_version=${OSGRT_OSG_DEBIAN_VERSION:-3.6.5+dfsg1-8}
version=$(echo "$debian_version" | sed 's/^[0-9]*://')
upstream=${version%-*}

has_package() {
  [ -f "$1/openscenegraph_$upstream.orig.tar.gz" ] && [ -f "$1/openscenegraph_$version.debian.tar.xz" ]
}

if has_package "$cache/downloads"; then
  echo "$cache/downloads"
  exit 0
fi
echo "find-osg-source-package: not in $cache/downloads; trying apt-get source openscenegraph=$debian_version" >&2
mkdir -p "$fetch_dir"
if (cd "$fetch_dir" && apt-get source --download-only "openscenegraph=$debian_version") >&2 &&
   has_package "$fetch_dir"; then
  echo "$fetch_dir"
  exit 0
fi
echo "skipped: Debian's openscenegraph $debian_version source package is neither in $cache/downloads nor fetchable with apt-get source (run tools/enable-deb-src.sh and apt-get update)" >&2
exit 77
