#!/bin/sh
# The fixed-lighting modes keep pass 1's Gouraud colour and blend the traced reflection over it
# with alpha k: inside the mirrors the image is (1 - A) pass1 + A RGB of osgrt-reference's
# --reflection image (docs/shading-model.md §8), pass1 being the plain model's render; outside
# it is the plain model. fixed-all runs the shader on every object but adds nothing to the
# non-reflective ones, so it must equal fixed-reflective exactly.
# Measured on llvmpipe (inside view, 320x240, depth 3): 0.78% of the mirror pixels bad, all on
# the floor checker's edges and the block's silhouette seen in the mirror.
# usage: fixed_lighting_blends_reflection_over_pass_one.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 compare=$3 masked=$4 scene=$5
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
size=320x240
depth=3
camera=0.85,-0.95,1.3,-0.3,0.98,0.9,0,0,1
"$reference" "$scene" -o "$work/ref.exr" --mask "$work/mask.exr" --reflection "$work/refl.exr" \
    --size $size --camera $camera --depth $depth || exit 1
"$render" "$scene" -o "$work/plain.exr" --size $size --camera $camera || exit 1
for mode in fixed-reflective fixed-all; do
    "$render" "$scene.raytrace" -O "mode=$mode depth=$depth" -o "$work/$mode.exr" --size $size \
        --camera $camera --strict || exit 1
done
status=0
echo "fixed-reflective against the blend of the reference reflection over pass 1:"
"$masked" "$work/fixed-reflective.exr" --blend "$work/plain.exr" "$work/refl.exr" \
    --mask "$work/mask.exr" --erode 1 --threshold 0.01 --inside-at-most 0.015 \
    --outside-at-most 0 || status=1
echo "fixed-all against fixed-reflective:"
"$compare" "$work/fixed-all.exr" "$work/fixed-reflective.exr" --max-abs 0 || status=1
exit $status
