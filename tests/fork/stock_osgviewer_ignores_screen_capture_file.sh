#!/bin/sh
# stock_osgviewer_ignores_screen_capture_file: Debian's /usr/bin/osgviewer, run exactly like
# the fork's in osgviewer_xvfb_screenshot_exr, ignores OSG_SCREEN_CAPTURE_FILE: its 'c' key
# writes ./screen_shot_0_0.jpg (which also shows the key press arrived) and no shot*.* file.
# This is the behaviour osg-patches/0004-ScreenCaptureHandler-capture-file-from-environment.patch
# changes, so it shows the patch is needed.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
viewer=/usr/bin/osgviewer
scene="$source_dir/scenes/capture-triangle.obj"

[ -x "$viewer" ] || { echo "skipped: $viewer is absent (Debian package openscenegraph)"; exit 77; }
# Run on Debian's libraries and plugins only, whatever the test environment points at.
unset LD_LIBRARY_PATH
lib=$(ldd "$viewer" | awk '$1 ~ /^libosgViewer\.so/ { print $3 }')
[ -n "$lib" ] || { echo "FAIL: cannot tell which libosgViewer $viewer loads"; exit 1; }
OSG_LIBRARY_PATH=$(dirname "$lib")
export OSG_LIBRARY_PATH
echo "osgviewer: $viewer, libosgViewer: $lib, OSG_LIBRARY_PATH=$OSG_LIBRARY_PATH"
case $lib in "${OSGRT_OSG_PREFIX:-/nonexistent}"/*) echo "FAIL: $viewer loads the fork's libraries"; exit 1 ;; esac

tmp=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-stock-viewer.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM HUP

sh "$here/viewer-capture.sh" "$viewer" "$scene" "$tmp" 'shot*' 'cwd/screen_shot_*'

status=0
if [ -f "$tmp/cwd/screen_shot_0_0.jpg" ]; then
  echo "ok:   stock osgviewer wrote its default ./screen_shot_0_0.jpg"
else
  echo "FAIL: no ./screen_shot_0_0.jpg: $(ls -A "$tmp/cwd")"
  status=1
fi
written=$(cd "$tmp" && ls -d shot* 2>/dev/null || true)
if [ -z "$written" ]; then
  echo "ok:   and nothing at OSG_SCREEN_CAPTURE_FILE=$tmp/shot.exr: stock OSG ignores the variable"
else
  echo "FAIL: stock osgviewer wrote $written: it honours OSG_SCREEN_CAPTURE_FILE, so patch 0004's test proves nothing"
  status=1
fi
exit $status
