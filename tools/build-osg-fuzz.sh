#!/bin/sh
# Builds the OpenSceneGraph libraries that osgDB's native readers run through (OpenThreads, osg,
# osgDB, the osgdb_osg plugin with the .osgt/.osgb ReaderWriter, the osg serializers and the
# deprecated .osg wrappers) instrumented for the reader fuzz campaign: clang with
# -fsanitize=address,fuzzer-no-link, so libFuzzer sees coverage inside OSG and ASan sees
# overflows there. The normal fork (tools/build-osg-fork.sh) stays uninstrumented; this build is
# used only by tools/run-osg-fuzz-campaign.sh, which puts its lib/ first on LD_LIBRARY_PATH (the
# fork's libraries carry a RUNPATH, which LD_LIBRARY_PATH overrides; the SONAMEs are the same).
#
# Source: the same Debian source package, Debian's series, osg-patches/series and then
# osg-patches/pending/series (reader hardening patches not yet in the packaged series). Cached
# under $OSGRT_CACHE_DIR (default ~/.cache/osgraytrace) by a hash of all of those and this
# script; prints the build's lib/ folder on the last line.
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${OSGRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/osgraytrace}
debian_version=${OSGRT_OSG_DEBIAN_VERSION:-3.6.5+dfsg1-8}
jobs=${OSGRT_JOBS:-$(nproc)}
patches=$repo/osg-patches

# "DIR/PATCH" per line: the packaged series, then the pending one.
patch_list() {
  sed -e 's/#.*//' "$patches/series" | awk 'NF { print "'"$patches"'/" $1 }'
  if [ -f "$patches/pending/series" ]; then
    sed -e 's/#.*//' "$patches/pending/series" | awk 'NF { print "'"$patches/pending"'/" $1 }'
  fi
}

key=$( (echo "$debian_version"; cat "$0"; patch_list | while read -r p; do cat "$p"; done) |
      sha256sum | cut -c1-16)
build="$cache/osg-fuzz-$key"

if [ -f "$build/.osgrt-complete" ]; then
  echo "$build/lib"
  exit 0
fi

mkdir -p "$cache"
exec 9>"$cache/.fuzz-build.lock"
echo "build-osg-fuzz: waiting for the lock $cache/.fuzz-build.lock" >&2
flock 9
if [ -f "$build/.osgrt-complete" ]; then echo "$build/lib"; exit 0; fi

downloads="$cache/downloads"
# A source folder of its own (the fork's build may unpack its own at the same time) at a fixed
# path, so ccache hits survive a change of the series.
src="$cache/fuzz-work/src"
mkdir -p "$downloads" "$cache/fuzz-work"

dsc="$downloads/openscenegraph_$(echo "$debian_version" | sed 's/^[0-9]*://').dsc"
if [ ! -f "$dsc" ]; then
  echo "build-osg-fuzz: fetching Debian source openscenegraph=$debian_version" >&2
  (cd "$downloads" && apt-get source --download-only "openscenegraph=$debian_version") >&2
fi

echo "build-osg-fuzz: unpacking, applying Debian's series, osg-patches/series and pending/series" >&2
rm -rf "$src"
dpkg-source --no-check -x "$dsc" "$src" >&2
patch_list | while read -r p; do
  patch -d "$src" -p1 --fuzz=0 --forward --batch <"$p" >&2
done

launcher=""
if command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
  export CCACHE_DIR="${CCACHE_DIR:-$cache/ccache-fuzz}" CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-2G}"
  # Each series gets its own build folder: without this, -g puts that folder into every
  # object's hash and a changed series would miss the cache for every file.
  export CCACHE_NOHASHDIR=true
fi
generator=""
command -v ninja >/dev/null 2>&1 && generator="-G Ninja"

# -O1 and frame pointers: ASan's usual setting, readable stacks for the crash-site dedup.
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,fuzzer-no-link"
rm -rf "$build"
# shellcheck disable=SC2086
cmake $generator -S "$src" -B "$build" $launcher \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DBUILD_OSG_APPLICATIONS=OFF -DBUILD_OSG_EXAMPLES=OFF -DBUILD_DOCUMENTATION=OFF \
  -DBUILD_OSG_PLUGINS_BY_DEFAULT=OFF -DBUILD_OSG_PLUGIN_OSG=ON >&2
# Only what the readers run through: the other libraries and wrappers are not loaded by the
# campaign (a class of theirs in a file is an unknown wrapper, which the reader refuses).
cmake --build "$build" --parallel "$jobs" --target \
  OpenThreads osg osgDB osgdb_osg osgdb_serializers_osg osgdb_deprecated_osg >&2

{
  echo "debian_version=$debian_version"
  echo "key=$key"
  echo "flags=$flags"
  echo "patches:"; patch_list
} >"$build/.osgrt-complete"
echo "$build/lib"
