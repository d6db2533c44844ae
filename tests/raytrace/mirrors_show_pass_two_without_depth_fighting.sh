#!/bin/sh
# Pass 2 must produce exactly pass 1's depth, or Depth LEQUAL lets pass-1 pixels show through
# the mirrors (z-fighting). With raytrace.frag.glsl replaced (OSGRT_SHADER_DIR) by one writing
# opaque magenta, every mirror pixel must be magenta and every other pixel the plain model's.
# usage: mirrors_show_pass_two_without_depth_fighting.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 masked=$4 scene=$5 shaders=$6
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
mkdir "$work/shaders" && cp "$shaders"/*.glsl "$work/shaders/" || exit 1
cat >"$work/shaders/raytrace.frag.glsl" <<'GLSL'
#version 330 compatibility
void main() { gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0); }
GLSL
size=320x240
"$render" "$scene" -o "$work/plain.exr" --size $size --strict || exit 1
OSGRT_SHADER_DIR="$work/shaders" "$render" "$scene.raytrace" -o "$work/solid.exr" --size $size \
    --strict || exit 1
"$reference" "$scene" -o "$work/ref.exr" --mask "$work/mask.exr" --size $size --depth 1 || exit 1
status=0
echo "mirror pixels against magenta:"
"$masked" "$work/solid.exr" --solid 1,0,1 --mask "$work/mask.exr" --erode 1 --threshold 0.001 \
    --inside-at-most 0 || status=1
echo "against the plain model:"
"$masked" "$work/solid.exr" "$work/plain.exr" --mask "$work/mask.exr" --erode 1 \
    --threshold 0.001 --outside-at-most 0 || status=1
exit $status
