#!/bin/sh
# Builds the patched OpenSceneGraph 3.6.5 fork into a cached prefix and prints
# the prefix on the last line of its output.
#
# Source: Debian's openscenegraph source package (apt-get source), with
# Debian's patch series applied by dpkg-source, then osg-patches/series.
# The prefix lives outside the clone, under $OSGRT_CACHE_DIR (default
# ~/.cache/osgraytrace), named by a hash of the patch series, the build
# options and this script, so every clone on the machine shares one build.
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${OSGRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/osgraytrace}
debian_version=${OSGRT_OSG_DEBIAN_VERSION:-3.6.5+dfsg1-8}
jobs=${OSGRT_JOBS:-$(nproc)}

key=$( (echo "$debian_version"; cat "$0" "$repo/tools/osg-fork-options.cmake" "$repo/osg-patches/series";
        while read -r p; do [ -n "$p" ] && cat "$repo/osg-patches/$p"; done <"$repo/osg-patches/series") |
      sha256sum | cut -c1-16)
prefix="$cache/osg-3.6.5-$key"

if [ -f "$prefix/.osgrt-complete" ]; then
  echo "$prefix"
  exit 0
fi

mkdir -p "$cache"
exec 9>"$cache/.build.lock"
echo "build-osg-fork: waiting for the build lock $cache/.build.lock" >&2
flock 9
if [ -f "$prefix/.osgrt-complete" ]; then echo "$prefix"; exit 0; fi

# Fixed source and build paths keep ccache hits across patch-series changes.
work="$cache/work"
downloads="$cache/downloads"
mkdir -p "$downloads" "$work"

dsc="$downloads/openscenegraph_$(echo "$debian_version" | sed 's/^[0-9]*://').dsc"
if [ ! -f "$dsc" ]; then
  echo "build-osg-fork: fetching Debian source openscenegraph=$debian_version" >&2
  (cd "$downloads" && apt-get source --download-only "openscenegraph=$debian_version") >&2
fi

echo "build-osg-fork: unpacking and applying Debian's series, then osg-patches/series" >&2
rm -rf "$work/src"
dpkg-source --no-check -x "$dsc" "$work/src" >&2
while read -r p; do
  [ -n "$p" ] || continue
  patch -d "$work/src" -p1 --fuzz=0 --forward --batch <"$repo/osg-patches/$p" >&2
done <"$repo/osg-patches/series"

launcher=""
if command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
  export CCACHE_DIR="${CCACHE_DIR:-$cache/ccache}"
  export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-4G}"
fi
generator=""
command -v ninja >/dev/null 2>&1 && generator="-G Ninja"

rm -rf "$prefix"
# Installed binaries and plugins must find the fork, not a distribution OSG
# that may be installed beside it: hence the absolute install RPATH.
# shellcheck disable=SC2086
cmake $generator -S "$work/src" -B "$work/build" -C "$repo/tools/osg-fork-options.cmake" \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_RPATH="$prefix/lib" $launcher >&2
cmake --build "$work/build" --parallel "$jobs" >&2
cmake --install "$work/build" >&2

{
  echo "debian_version=$debian_version"
  echo "key=$key"
  echo "series:"; cat "$repo/osg-patches/series"
} >"$prefix/.osgrt-complete"
command -v ccache >/dev/null 2>&1 && ccache -s >&2 || true
echo "$prefix"
