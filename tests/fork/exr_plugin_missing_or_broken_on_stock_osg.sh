#!/bin/sh
# exr_plugin_missing_or_broken_on_stock_osg: Debian's stock OpenSceneGraph cannot save an
# 8-bit image (what screen captures are) as .exr: its build has no osgdb_exr plugin (it
# would need osg-patches/0002-exr-build-with-OpenEXR-3.patch), and a stock plugin, where one
# exists, rejects 8-bit data (osg-patches/0003-exr-writer-8-bit-rows-and-errors.patch).
# The same probe, run against the fork when the build has one, must succeed, which shows
# the probe tells a working writer from a broken one.
# Usage: exr_plugin_missing_or_broken_on_stock_osg.sh EXR_8BIT_WRITE_PROBE
set -eu

probe=$1
here=$(cd "$(dirname "$0")" && pwd)
debian_libdir=$(sh "$here/debian-osg-libdir.sh") || exit $?
plugins="$debian_libdir/osgPlugins-3.6.5"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-stock-exr.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM HUP

if [ -e "$plugins/osgdb_exr.so" ]; then
  echo "Debian's $plugins has osgdb_exr.so: checking that it rejects 8-bit images"
else
  echo "Debian's $plugins has no osgdb_exr.so ($(ls "$plugins" | wc -l) plugins there)"
fi

# run_probe LIBDIR NAME: runs the probe on the OSG in LIBDIR and its plugins only; prints
# the probe's output, sets probe_rc, and fails unless the probe loaded LIBDIR's libosgDB.
run_probe() {
  probe_rc=0
  LD_LIBRARY_PATH="$1" OSG_LIBRARY_PATH="$1" OSG_NOTIFY_LEVEL=FATAL \
    "$probe" "$tmp/$2.exr" >"$tmp/$2.log" 2>&1 || probe_rc=$?
  sed 's/^/  /' "$tmp/$2.log"
  loaded=$(sed -n 's/^libosgDB: *//p' "$tmp/$2.log")
  if [ -z "$loaded" ] || [ "$(cd "$(dirname "$loaded")" && pwd -P)" != "$(cd "$1" && pwd -P)" ]; then
    echo "FAIL: the probe did not run on $1's libosgDB"
    exit 1
  fi
}

echo "8-bit RGB write with Debian's OpenSceneGraph ($debian_libdir):"
run_probe "$debian_libdir" stock
case $probe_rc in
  1) echo "ok:   stock OpenSceneGraph cannot write an 8-bit .exr" ;;
  0) echo "FAIL: stock OpenSceneGraph wrote an 8-bit .exr: the stock limitation the fork fixes is not there"; exit 1 ;;
  *) echo "FAIL: the probe failed with status $probe_rc"; exit 1 ;;
esac

if [ "${OSGRT_HAVE_FORK:-OFF}" = ON ]; then
  echo "the same write with the fork ($OSGRT_OSG_PREFIX/lib):"
  run_probe "$OSGRT_OSG_PREFIX/lib" fork
  if [ $probe_rc -ne 0 ]; then
    echo "FAIL: the fork cannot write an 8-bit .exr either (status $probe_rc)"
    exit 1
  fi
  echo "ok:   the fork writes it, so the probe tells the two apart"
else
  echo "note: not a fork build, so the probe's success case is not exercised here"
fi
