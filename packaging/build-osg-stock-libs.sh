#!/bin/sh
# Builds the OSG libraries packaging/abi-check.sh compares, from Debian's
# openscenegraph source with Debian's series only (no osgRaytrace patch), with
# Debian's own configuration and flags (debian/rules' dh_auto_configure,
# dpkg-buildflags), so that they differ from the patched packages by the series
# alone. Debian's debug symbols of its published build live in an archive these
# machines cannot reach; these libraries keep their DWARF in the .so files.
# Cached under $OSGRT_CACHE_DIR by the Debian version and this script; prints
# the folder on the last line (its file `libraries` lists the CMake targets).
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${OSGRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/osgraytrace}
jobs=${OSGRT_JOBS:-$(nproc)}
debian_version=${OSGRT_OSG_DEBIAN_VERSION:-3.6.5+dfsg1-8}
# The libraries of the series' reach: patch 0001 changes a public header of
# libosg (included by all of them), 0004 libosgViewer; osgDB loads the exr
# plugin; the rest are osgViewer's dependencies.
libraries="OpenThreads osg osgDB osgUtil osgGA osgText osgViewer"

key=$( (echo "$debian_version"; echo "$libraries"; cat "$0") | sha256sum | cut -c1-16)
stock="$cache/osg-stock-libs-$key"
if [ -f "$stock/.osgrt-complete" ]; then
  echo "$stock"
  exit 0
fi
mkdir -p "$cache/downloads"
exec 9>"$cache/.stock-libs.lock"
flock 9
if [ -f "$stock/.osgrt-complete" ]; then echo "$stock"; exit 0; fi

dsc="$cache/downloads/openscenegraph_$(echo "$debian_version" | sed 's/^[0-9]*://').dsc"
if [ ! -f "$dsc" ]; then
  sh "$repo/tools/enable-deb-src.sh" >&2
  (cd "$cache/downloads" && apt-get source --download-only "openscenegraph=$debian_version") >&2
fi
echo "build-osg-stock-libs: installing Build-Depends of openscenegraph" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get build-dep -y "$dsc" >&2
rm -rf "$stock"
mkdir -p "$stock"
src="$stock/openscenegraph"
echo "build-osg-stock-libs: building stock $debian_version's $libraries with Debian's configuration" >&2
dpkg-source --no-check -x "$dsc" "$src" >&2
# dpkg-buildpackage exports dpkg-buildflags' flags; debian/rules adds CPPFLAGS
# to them; dh_auto_configure passes Debian's CMake options.
eval "$(dpkg-buildflags --export=sh)"
ccache_path=""
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_DIR="$cache/ccache-debs"
  ccache_path="/usr/lib/ccache:"
fi
# dpkg-architecture -c: the DEB_HOST_* variables dpkg-buildpackage would set
# (LIB_POSTFIX is /$DEB_HOST_MULTIARCH).
(cd "$src" && PATH="$ccache_path$PATH" DEB_BUILD_OPTIONS="parallel=$jobs nocheck" \
   dpkg-architecture -c debian/rules override_dh_auto_configure) >"$stock/configure.log" 2>&1 ||
  { tail -n 40 "$stock/configure.log" >&2; exit 1; }
obj=$(ls -d "$src"/obj-*)
# shellcheck disable=SC2086
(cd "$src" && PATH="$ccache_path$PATH" cmake --build "$obj" --parallel "$jobs" --target $libraries) \
  >"$stock/build.log" 2>&1 || { tail -n 40 "$stock/build.log" >&2; exit 1; }
echo "$libraries" >"$stock/libraries"
echo "$debian_version" >"$stock/.osgrt-complete"
echo "$stock"
