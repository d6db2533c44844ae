#!/bin/sh
# home_view_matches_osgviewer.sh OSGVIEWER VIEWER_CAPTURE OSGRT_RENDER DIFFERENCE_CHECK SCENE WORKDIR
#
# Proves that osgrt-render's default (--home) render is what osgviewer shows: osgviewer draws
# SCENE in a 320x240 window on Xvfb and saves a screenshot (VIEWER_CAPTURE, i.e.
# tests/fork/viewer-capture.sh, with the fork's OSG_SCREEN_CAPTURE_FILE); osgrt-render renders
# SCENE at 320x240; every pixel must agree to within the window's 8-bit quantisation plus
# EXR's half-float rounding (0.5/255 + 5e-4 = 0.0025). Same camera, projection, clear colour
# and headlight, or the images part far beyond that.
set -u
viewer=$1 capture=$2 render=$3 difference_check=$4 scene=$5 work=$6

if [ ! -f "$capture" ]; then
    echo "skipped: $capture is missing"
    exit 77
fi
scene_path=$scene
[ -f "$scene_path" ] || scene_path=$(
    IFS=:
    for dir in ${OSG_FILE_PATH:-}; do [ -f "$dir/$scene" ] && echo "$dir/$scene" && break; done
)
if [ -z "$scene_path" ]; then
    echo "skipped: scene $scene is not available (not found in OSG_FILE_PATH)"
    exit 77
fi

rm -rf "$work"
mkdir -p "$work" || exit 1
sh "$capture" "$viewer" "$scene_path" "$work/viewer" 'shot_*.exr'
code=$?
[ "$code" -eq 0 ] || { echo "osgviewer capture exited with $code"; exit "$code"; }
screenshot=$(ls "$work"/viewer/shot_*.exr | head -n 1)

"$render" "$scene_path" -o "$work/osgrt-render.exr" --size 320x240 --home || {
    echo "FAIL: osgrt-render failed"
    exit 1
}
exec "$difference_check" "$screenshot" "$work/osgrt-render.exr" 0.0025
