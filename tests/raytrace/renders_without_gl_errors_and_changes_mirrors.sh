#!/bin/sh
# default.osgt.raytrace renders with no OpenGL error (--strict), its mirror pixels differ from
# the plain model's and every other pixel is the plain model's (pass 1 is the model unchanged).
# usage: renders_without_gl_errors_and_changes_mirrors.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 masked=$4 scene=$5
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
size=240x180
"$render" "$scene" -o "$work/plain.exr" --size $size --strict || exit 1
"$render" "$scene.raytrace" -o "$work/raytrace.exr" --size $size --strict || exit 1
"$reference" "$scene" -o "$work/ref.exr" --mask "$work/mask.exr" --size $size --depth 1 || exit 1
# Mirrors: nearly every pixel changes (a reflection can match the mirror's own colour only by
# chance); elsewhere nothing may change. One pixel of the mask's border is left out on both
# sides: the mask is ray traced, the image rasterized.
"$masked" "$work/raytrace.exr" "$work/plain.exr" --mask "$work/mask.exr" --erode 1 \
    --inside-at-least 0.9 --outside-at-most 0
