#!/bin/sh
# osgviewer_xvfb_screenshot_exr: the fork's osgviewer, told OSG_SCREEN_CAPTURE_FILE=.../shot.exr,
# saves its 'c' screenshot as .../shot_0_0.exr (context 0, first capture) and nothing in its
# working directory, and the file is a real upright frame of the window's size. Proves
# osg-patches/0004-ScreenCaptureHandler-capture-file-from-environment.patch and, for the
# 8-bit capture and its row order, osg-patches/0003-exr-writer-8-bit-rows-and-errors.patch.
# Usage: osgviewer_xvfb_screenshot_exr.sh EXR_SCREENSHOT_CHECK
set -eu

checker=$1
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
prefix=${OSGRT_OSG_PREFIX:?OSGRT_OSG_PREFIX must name the fork}
viewer="$prefix/bin/osgviewer"
scene="$source_dir/scenes/capture-triangle.obj"

[ -x "$viewer" ] || { echo "FAIL: the fork has no $viewer"; exit 1; }
# The viewer must run on the fork's libraries and, via OSG_LIBRARY_PATH, its plugins.
lib=$(ldd "$viewer" | awk '$1 ~ /^libosgViewer\.so/ { print $3 }')
echo "osgviewer: $viewer, libosgViewer: $lib, OSG_LIBRARY_PATH=${OSG_LIBRARY_PATH:-}"
case $lib in "$prefix"/*) ;; *) echo "FAIL: $viewer does not load the fork's libosgViewer"; exit 1 ;; esac

tmp=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-viewer-exr.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM HUP

sh "$here/viewer-capture.sh" "$viewer" "$scene" "$tmp" 'shot_*.exr' 'cwd/screen_shot_*'

status=0
if [ -n "$(ls -A "$tmp/cwd")" ]; then
  echo "FAIL: the viewer wrote into its working directory: $(ls -A "$tmp/cwd")"
  status=1
fi
shot="$tmp/shot_0_0.exr"
if [ ! -f "$shot" ]; then
  echo "FAIL: no $shot: OSG_SCREEN_CAPTURE_FILE was not honoured"
  exit 1
fi
"$checker" "$shot" 320 240 top-left || status=1
exit $status
