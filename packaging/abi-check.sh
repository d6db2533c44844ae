#!/bin/sh
# The patched OSG packages keep Debian's ABI, proven with type information:
# abidiff (abigail-tools) on DWARF of the libraries the series can reach,
# stock against patched, both built from the same Debian tree with Debian's
# own configuration and flags (debian/rules' dh_auto_configure, dpkg-buildflags).
#
# - patched: the .debs of packaging/build-osg-debs.sh and their -dbgsym .debs;
# - stock: Debian's source with Debian's series only, configured by its
#   debian/rules and built here for just those libraries
#   (packaging/build-osg-stock-libs.sh, cached);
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
command -v abidiff >/dev/null || { echo "abi-check: abidiff is missing (tools/install-deps.sh installs abigail-tools)" >&2; exit 1; }
# The stock side first: it needs only Debian's source, so it can be built while
# build-osg-debs.sh is still building.
stock=$(sh "$repo/packaging/build-osg-stock-libs.sh" | tail -n 1)
libraries=$(cat "$stock/libraries")
src="$stock/openscenegraph"
obj=$(ls -d "$src"/obj-*)

debs=$(sh "$repo/packaging/build-osg-debs.sh" | tail -n 1)
. "$debs/build-info"

rm -rf "$results"
mkdir -p "$results/patched"
for package in libopenthreads21 libopenscenegraph161 libopenthreads-dev libopenscenegraph-dev; do
  for deb in "$debs/${package}_"*.deb "$debs/${package}-dbgsym_"*.deb; do
    [ -f "$deb" ] && dpkg-deb -x "$deb" "$results/patched"
  done
done
patched_lib=$(ls -d "$results"/patched/usr/lib/*-linux-gnu)
# dh_dwz moved the DWARF shared by the libraries into one multifile, which each
# .debug file names by its absolute installed path (.gnu_debugaltlink,
# /usr/lib/debug/.dwz/...): not where the packages are unpacked here. libabigail
# also finds it by its build ID under --d2, so link it there. Without it abidiff
# reads no types of the patched side and reports no change at all.
for multifile in "$results"/patched/usr/lib/debug/.dwz/*/*.debug; do
  [ -f "$multifile" ] || continue
  id=$(readelf -n "$multifile" | sed -n 's/^ *Build ID: *//p')
  [ -n "$id" ] || { echo "abi-check: no build ID in $multifile" >&2; exit 1; }
  mkdir -p "$results/patched/usr/lib/debug/.build-id/$(echo "$id" | cut -c1-2)"
  ln -sf "$(realpath "$multifile")" \
    "$results/patched/usr/lib/debug/.build-id/$(echo "$id" | cut -c1-2)/$(echo "$id" | cut -c3-).debug"
done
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
  # --fail-no-debug-info: without DWARF on either side abidiff would silently
  # compare ELF symbols only.
  raw="$results/abidiff-$library-unsuppressed.txt"
  abidiff_options="--fail-no-debug-info --d2 $results/patched/usr/lib/debug
    --hd1 $src/include --hd1 $obj/include --hd2 $results/patched/usr/include"
  # shellcheck disable=SC2086
  abidiff $abidiff_options "$stock_so" "$patched_so" >"$raw" 2>&1 && raw_code=0 || raw_code=$?
  if [ "$raw_code" -eq 0 ]; then
    # No change at all: the suppressions cannot alter the verdict.
    cp "$raw" "$out"
    code=0
  else
    # shellcheck disable=SC2086
    abidiff --suppressions "$repo/packaging/abi-suppressions.txt" $abidiff_options \
      "$stock_so" "$patched_so" >"$out" 2>&1 && code=0 || code=$?
  fi
  # The suppressions' guard: a virtual member function abidiff saw inserted must
  # take a vtable slot that a function of the same name has in the stock library
  # (an override), never a new one.
  overrides=""
  new_slots=""
  inserted=$(sed -n "s/.*'method virtual [^']*::\([A-Za-z_][A-Za-z0-9_]*\)(.*, virtual at voffset \([0-9]*\)\/.*/\1 \2/p" "$raw" | sort -u)
  if [ -n "$inserted" ]; then
    abidw "$stock_so" >"$results/stock-$library.abixml" 2>/dev/null
    while read -r name slot; do
      if grep -A1 "vtable-offset='$slot'" "$results/stock-$library.abixml" | grep -q "function-decl name='$name'"; then
        overrides="$overrides $name@$slot"
      else
        new_slots="$new_slots $name@$slot"
      fi
    done <<EOF_INSERTED
$inserted
EOF_INSERTED
  fi
  # abidiff's exit status is a bit field: 1 tool error, 2 usage, 4 ABI change,
  # 8 incompatible change. Additions alone set 4; removals and changes are read
  # from its summary lines.
  summary=$(grep -E 'Functions changes summary|Variables changes summary|Function symbols changes summary|Variable symbols changes summary' "$out" || true)
  bad=$(echo "$summary" | awk '{ for (i = 1; i < NF; i++) if (($(i + 1) == "Removed" || $(i + 1) == "Changed" || $(i + 1) ~ /^Changed/) && $i != "0") print }')
  types=$(grep -c 'type.*changed\|size of .* changed\|offset changed' "$out" || true)
  verdict=PASS
  if [ $((code & 3)) -ne 0 ] || [ $((code & 8)) -ne 0 ] || [ -n "$bad" ] || [ "$types" -ne 0 ] ||
    [ -n "$new_slots" ]; then
    verdict=FAIL
    status=1
  fi
  {
    echo "$library ($soname): abidiff exit $code: $verdict"
    echo "$summary" | sed 's/^ */  /'
    if [ -n "$overrides$new_slots" ]; then
      echo "  unsuppressed:"
      grep -E 'changes summary' "$raw" | sed 's/^ */    /'
      [ -z "$overrides" ] || echo "  virtual functions inserted in a slot stock has (overrides):$overrides"
      [ -z "$new_slots" ] || echo "  virtual functions inserted in a NEW vtable slot:$new_slots"
    fi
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
