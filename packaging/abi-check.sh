#!/bin/sh
# The patched OSG packages keep Debian's ABI, proven with type information:
# abidiff (abigail-tools) on DWARF of the libraries the series can reach,
# stock against patched, both built from the same Debian tree with Debian's
# own configuration and flags (debian/rules' dh_auto_configure, dpkg-buildflags).
#
# - patched: the .debs of packaging/build-osg-debs.sh and their -dbgsym .debs;
# - stock: Debian's source with Debian's series only, configured by its
#   debian/rules and built here for just those libraries (Debian's own debug
#   symbols live in an archive these machines cannot reach), cached by the
#   Debian version and this script;
# - plus abipkgdiff of Debian's published binary packages (apt-get download)
#   against the patched ones: ELF symbols only, since no debug package of
#   Debian's build is at hand, but against the very files distributions ship.
#
# A report is printed and written to RESULTS_DIR (default build/abi-check).
# Exit 0 only if no function or variable is removed or changed and no type
# changes, in any of the libraries; functions the series adds are listed.
# Usage: packaging/abi-check.sh [RESULTS_DIR]
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
sh "$repo/packaging/install-packaging-deps.sh"
results=${1:-$repo/build/abi-check}
cache=${OSGRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/osgraytrace}
jobs=${OSGRT_JOBS:-$(nproc)}
# The libraries of the series' reach: patch 0001 changes a public header of
# libosg (included by all of them), 0004 libosgViewer; osgDB loads the exr
# plugin; the rest are osgViewer's dependencies.
libraries="OpenThreads osg osgDB osgUtil osgGA osgText osgViewer"

command -v abidiff >/dev/null || { echo "abi-check: abidiff is missing (tools/install-deps.sh installs abigail-tools)" >&2; exit 1; }
debs=$(sh "$repo/packaging/build-osg-debs.sh" | tail -n 1)
. "$debs/build-info"

key=$( (echo "$debian_version"; cat "$0") | sha256sum | cut -c1-16)
stock="$cache/osg-abi-stock-$key"
if [ ! -f "$stock/.osgrt-complete" ]; then
  exec 9>"$cache/.debs.lock"
  flock 9
  dsc="$cache/downloads/openscenegraph_$(echo "$debian_version" | sed 's/^[0-9]*://').dsc"
  rm -rf "$stock"
  mkdir -p "$stock"
  src="$stock/openscenegraph"
  echo "abi-check: building stock $debian_version's $libraries with Debian's configuration" >&2
  dpkg-source --no-check -x "$dsc" "$src" >&2
  # dpkg-buildpackage exports dpkg-buildflags' flags; debian/rules adds CPPFLAGS
  # to them; dh_auto_configure passes Debian's CMake options.
  eval "$(dpkg-buildflags --export=sh)"
  ccache_path=""
  if command -v ccache >/dev/null 2>&1; then
    export CCACHE_DIR="$cache/ccache-debs"
    ccache_path="/usr/lib/ccache:"
  fi
  (cd "$src" && PATH="$ccache_path$PATH" DEB_BUILD_OPTIONS="parallel=$jobs nocheck" \
     debian/rules override_dh_auto_configure) >"$stock/configure.log" 2>&1 ||
    { tail -n 40 "$stock/configure.log" >&2; exit 1; }
  obj=$(ls -d "$src"/obj-*)
  # shellcheck disable=SC2086
  (cd "$src" && PATH="$ccache_path$PATH" cmake --build "$obj" --parallel "$jobs" --target $libraries) \
    >"$stock/build.log" 2>&1 || { tail -n 40 "$stock/build.log" >&2; exit 1; }
  echo "$debian_version" >"$stock/.osgrt-complete"
fi
src="$stock/openscenegraph"
obj=$(ls -d "$src"/obj-*)

rm -rf "$results"
mkdir -p "$results/patched"
for package in libopenthreads21 libopenscenegraph161 libopenthreads-dev libopenscenegraph-dev; do
  for deb in "$debs/${package}_"*.deb "$debs/${package}-dbgsym_"*.deb; do
    [ -f "$deb" ] && dpkg-deb -x "$deb" "$results/patched"
  done
done
patched_lib=$(ls -d "$results"/patched/usr/lib/*-linux-gnu)
report="$results/report.txt"
: >"$report"
status=0
for library in $libraries; do
  stock_so=$(ls "$obj"/lib/lib"$library".so.*.*.* 2>/dev/null | head -n 1)
  soname=$(readelf -d "$stock_so" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
  patched_so="$patched_lib/$soname"
  [ -e "$patched_so" ] || { echo "FAIL: no $soname in the patched packages" >>"$report"; status=1; continue; }
  out="$results/abidiff-$library.txt"
  # --hd: only the types of the installed public headers count, as for users.
  abidiff --d2 "$results/patched/usr/lib/debug" \
    --hd1 "$src/include" --hd1 "$obj/include" --hd2 "$results/patched/usr/include" \
    "$stock_so" "$patched_so" >"$out" 2>&1 && code=0 || code=$?
  # abidiff's exit status is a bit field: 1 tool error, 2 usage, 4 ABI change,
  # 8 incompatible change. Additions alone set 4; removals and changes are read
  # from its summary lines.
  summary=$(grep -E 'Functions changes summary|Variables changes summary|Function symbols changes summary|Variable symbols changes summary' "$out" || true)
  bad=$(echo "$summary" | awk '{ for (i = 1; i < NF; i++) if (($(i + 1) == "Removed" || $(i + 1) == "Changed" || $(i + 1) ~ /^Changed/) && $i != "0") print }')
  types=$(grep -c 'type.*changed\|size of .* changed\|offset changed' "$out" || true)
  verdict=PASS
  if [ $((code & 3)) -ne 0 ] || [ $((code & 8)) -ne 0 ] || [ -n "$bad" ] || [ "$types" -ne 0 ]; then
    verdict=FAIL
    status=1
  fi
  {
    echo "$library ($soname): abidiff exit $code: $verdict"
    echo "$summary" | sed 's/^ */  /'
    [ "$verdict" = PASS ] || sed 's/^/    /' "$out"
    grep -A3 'Added function' "$out" | sed 's/^/    /' || true
  } >>"$report"
done

# Debian's published packages against the patched ones (ELF symbols).
mkdir -p "$results/stock-debs"
stock_version=$(apt-cache madison libopenscenegraph161 | awk -F'|' '{ gsub(/ /, "", $2); print $2 }' |
  grep -v osgrt | head -n 1)
(cd "$results/stock-debs" && apt-get download "libopenscenegraph161=$stock_version" >/dev/null 2>&1) || true
stock_deb=$(ls "$results"/stock-debs/libopenscenegraph161_*.deb 2>/dev/null | head -n 1)
patched_deb=$(ls "$debs"/libopenscenegraph161_*.deb | head -n 1)
if [ -n "$stock_deb" ]; then
  abipkgdiff --no-default-suppression "$stock_deb" "$patched_deb" >"$results/abipkgdiff.txt" 2>&1 && code=0 || code=$?
  verdict=PASS
  [ $((code & 11)) -eq 0 ] || { verdict=FAIL; status=1; }
  echo "abipkgdiff $(basename "$stock_deb") $(basename "$patched_deb"): exit $code: $verdict" >>"$report"
  grep -E 'changes summary|ELF SONAME' "$results/abipkgdiff.txt" | sed 's/^ */  /' >>"$report" || true
else
  echo "FAIL: could not download Debian's libopenscenegraph161 for abipkgdiff" >>"$report"
  status=1
fi
if [ "$status" -eq 0 ]; then echo "abi-check: PASS" >>"$report"; else echo "abi-check: FAIL" >>"$report"; fi
cat "$report"
exit "$status"
