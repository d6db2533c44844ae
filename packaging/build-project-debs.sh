#!/bin/sh
# Builds osgRaytrace's own Debian packages (debian/) from the committed tree and runs lintian on
# them. The tree is exported with `git archive` into the output folder, so dpkg-buildpackage
# writes its .debs, .changes and .buildinfo there and the clone stays clean.
#
#   sh packaging/build-project-debs.sh [--uncommitted] [OUTDIR]
#
# OUTDIR defaults to ~/.cache/osgraytrace/project-debs. --uncommitted builds the working tree's
# changes to tracked files as well (git stash create), for iterating on debian/.
#
# Build-Depends names the OSG with osgRaytrace's series (libopenscenegraph-dev >=
# 3.6.5+dfsg1-8+osgrt1, packaging/build-osg-debs.sh). Where that is not installed and the only
# unmet build dependency is Debian's stock libopenscenegraph-dev (a development machine, whose
# stock OSG the *_stock_osg_* tests need), the build runs with `dpkg-buildpackage -d` and says so:
# the packages then build and pass lintian but are for checking the packaging, not for running.
# In a clean root with the patched -dev installed, the build-dependency check runs as usual.
#
# Fails when the build fails, when lintian reports an error or a warning on these packages, when
# an installed ELF file carries an RPATH/RUNPATH, or when find_package(osgRaytrace) does not find
# the unpacked packages' tools and scenes. Prints the package list, file lists and
# timings; the lintian output is in OUTDIR/lintian.txt, the build's in OUTDIR/build.log.
# OSGRT_DEB_KEEP_TREE=1 keeps the exported tree with its obj-*/ build folder.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
ref=HEAD
if [ "${1:-}" = "--uncommitted" ]; then
  ref=$(git -C "$repo" stash create)
  ref=${ref:-HEAD}
  shift
fi
out=${1:-$HOME/.cache/osgraytrace/project-debs}

for tool in dpkg-buildpackage dh lintian help2man cmake; do
  command -v "$tool" >/dev/null 2>&1 ||
    { echo "build-project-debs: $tool is missing (apt-get install dpkg-dev debhelper lintian help2man cmake)" >&2; exit 1; }
done

version=$(dpkg-parsechangelog -l "$repo/debian/changelog" -S Version)
source=$(dpkg-parsechangelog -l "$repo/debian/changelog" -S Source)
commit=$(git -C "$repo" rev-parse --short "$ref")
rm -rf "$out"
mkdir -p "$out"
tree="$out/$source-$version"
mkdir "$tree"
git -C "$repo" archive "$ref" | tar -x -C "$tree"
echo "build-project-debs: $source $version from $commit in $tree"
# The source package too (3.0 native: one tarball of the tree), so lintian checks debian/ as a
# source package as well; from the pristine export, before the build adds obj-*/.
(cd "$out" && dpkg-source -b "$source-$version") >"$out/source.log" 2>&1 ||
  { cat "$out/source.log" >&2; exit 1; }

no_check=""
if ! unmet=$(cd "$tree" && dpkg-checkbuilddeps 2>&1); then
  missing=$(printf '%s\n' "$unmet" | sed -n 's/.*Unmet build dependencies: //p')
  if [ "$(printf '%s\n' "$missing" | sed 's/ ([^)]*)//g; s/^ *//; s/ *$//')" = "libopenscenegraph-dev" ]; then
    no_check="-d"
    echo "build-project-debs: NOTE: building with -d against the installed stock" \
         "libopenscenegraph-dev $(dpkg-query -W -f='${Version}' libopenscenegraph-dev):" \
         "unmet: $missing. The packages are for checking the packaging only." >&2
  else
    printf '%s\n' "$unmet" >&2
    exit 1
  fi
fi

jobs=$(nproc 2>/dev/null || echo 2)
start=$(date +%s)
if ! (cd "$tree" && DEB_BUILD_OPTIONS="parallel=$jobs ${DEB_BUILD_OPTIONS:-}" \
        nice dpkg-buildpackage -b -uc -us $no_check) >"$out/build.log" 2>&1; then
  tail -40 "$out/build.log" >&2
  echo "build-project-debs: dpkg-buildpackage failed (log: $out/build.log)" >&2
  exit 1
fi
built=$(date +%s)
changes="$out/${source}_${version}_$(dpkg-architecture -qDEB_HOST_ARCH).changes"

status=0
# Errors and warnings fail; info tags are shown too, for the record.
lintian --info --display-info --fail-on error,warning "$changes" "$out/${source}_$version.dsc" \
  >"$out/lintian.txt" 2>&1 || status=1
linted=$(date +%s)

echo "build-project-debs: packages:"
for deb in "$out"/*.deb; do
  echo "== $(basename "$deb")"
  dpkg-deb -f "$deb" Depends Recommends | sed 's/^/   /'
  dpkg-deb -c "$deb" | awk '{ $1 = $2 = $3 = $4 = $5 = ""; sub(/^ +/, ""); print "   " $0 }' |
    grep -v '/$'
  x="$out/extract-$(basename "$deb" .deb)"
  dpkg-deb -x "$deb" "$x"
  for f in $(find "$x" -type f); do
    if readelf -h "$f" >/dev/null 2>&1 && readelf -d "$f" 2>/dev/null | grep -E 'RPATH|RUNPATH'; then
      echo "build-project-debs: $(basename "$deb"): ${f#$x} carries an RPATH/RUNPATH" >&2
      status=1
    fi
  done
  rm -rf "$x"
done

# The -dev package's CMake package, found the way a downstream project finds it, from the three
# packages unpacked into a root of their own: the config computes its prefix from its own
# location in lib/<multiarch>/cmake/, so it must name that root's tools and plugin.
root="$out/unpacked"
for deb in "$out"/*.deb; do
  case $deb in *-dbgsym_*) ;; *) dpkg-deb -x "$deb" "$root" ;; esac
done
mkdir -p "$out/consumer"
cat >"$out/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(consumer LANGUAGES C)  # a language: find_package then searches lib/<multiarch>/
find_package(osgRaytrace 0.1 CONFIG REQUIRED)
get_target_property(render osgRaytrace::osgrt-render IMPORTED_LOCATION)
get_target_property(diff osgRaytrace::osgrt-diff IMPORTED_LOCATION)
if(NOT COMMAND osgrt_add_render_test)
  message(FATAL_ERROR "osgrt_add_render_test is not defined")
endif()
message(STATUS "consumer: ${osgRaytrace_DIR} ${render} ${diff} ${osgRaytrace_SCENES_DIR}")
CMAKE
if cmake -S "$out/consumer" -B "$out/consumer/build" -DCMAKE_PREFIX_PATH="$root/usr" \
     >"$out/consumer.log" 2>&1 &&
   grep -qF "consumer: $root/usr/lib/$(dpkg-architecture -qDEB_HOST_MULTIARCH)/cmake/osgRaytrace $root/usr/bin/osgrt-render $root/usr/bin/osgrt-diff $root/usr/share/osgRaytrace/scenes" \
     "$out/consumer.log"; then
  echo "build-project-debs: find_package(osgRaytrace) from the unpacked packages: $(grep -o 'consumer: .*' "$out/consumer.log")"
else
  cat "$out/consumer.log" >&2
  echo "build-project-debs: find_package(osgRaytrace) from the unpacked packages failed or named other paths" >&2
  status=1
fi
rm -rf "$root" "$out/consumer"

echo "build-project-debs: lintian ($out/lintian.txt):"
sed 's/^/   /' "$out/lintian.txt"
[ -s "$out/lintian.txt" ] || echo "   (no tags)"
echo "build-project-debs: dpkg-buildpackage $((built - start)) s, lintian $((linted - built)) s ($jobs jobs)"
# The exported tree and its build folder (some 300 MB); the .dsc and .tar.xz keep the source.
[ -n "${OSGRT_DEB_KEEP_TREE:-}" ] || rm -rf "$tree"
[ "$status" -eq 0 ] || echo "build-project-debs: FAILED (lintian errors/warnings or an RPATH above)" >&2
exit "$status"
