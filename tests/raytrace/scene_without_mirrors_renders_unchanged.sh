#!/bin/sh
# A model without reflective objects loads through .raytrace with a notice and comes back
# unchanged: the image equals the plain model's exactly.
# usage: scene_without_mirrors_renders_unchanged.sh OSGRT_RENDER IMAGE_DIFFERENCE_CHECK SCENE
set -u
render=$1 difference=$2 scene=$3
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
"$render" "$scene" -o "$work/plain.exr" --size 160x120 --strict || exit 1
OSG_NOTIFY_LEVEL=NOTICE "$render" "$scene.raytrace" -o "$work/raytrace.exr" --size 160x120 \
    --strict >"$work/log" 2>&1 || { cat "$work/log"; exit 1; }
cat "$work/log"
grep -q "osgdb_raytrace: .*lit-quad.osgt: collect: no reflective object.*returning the model unchanged" \
    "$work/log" || { echo "FAIL: no notice"; exit 1; }
"$difference" "$work/raytrace.exr" "$work/plain.exr" 0
