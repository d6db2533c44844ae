#!/bin/sh
# The barycentric and the geometric ray/triangle tests find the same hits: the two images agree
# (measured: identical at the half-float precision of the EXR). And the method switch is live:
# with intersectGeometric replaced (OSGRT_SHADER_DIR) by one that never hits, method=geometric
# must change the mirrors while method=barycentric does not.
# usage: intersection_methods_agree.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 compare=$3 masked=$4 scene=$5 shaders=$6
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
size=240x180
camera=0.85,-0.95,1.3,-0.3,0.98,0.9,0,0,1
for method in barycentric geometric; do
    "$render" "$scene.raytrace" -O "method=$method depth=3 mode=shader-all" \
        -o "$work/$method.exr" --size $size --camera $camera --strict || exit 1
done
status=0
echo "geometric against barycentric:"
"$compare" "$work/geometric.exr" "$work/barycentric.exr" --bad-threshold 0.01 \
    --max-bad-fraction 0.001 --max-abs-p99 0.001 || status=1

mkdir "$work/shaders" && cp "$shaders"/*.glsl "$work/shaders/" || exit 1
# Insert "return false" as the first statement of intersectGeometric.
sed -i '/^bool intersectGeometric(/,/^{/ s/^{/{\n    st = vec2(0.0);\n    l = 0.0;\n    return false;/' \
    "$work/shaders/intersection.glsl"
grep -q "return false;" "$work/shaders/intersection.glsl" || { echo "FAIL: sed"; exit 1; }
"$reference" "$scene" -o "$work/ref.exr" --mask "$work/mask.exr" --size $size --camera $camera \
    --depth 1 || exit 1
for method in barycentric geometric; do
    OSGRT_SHADER_DIR="$work/shaders" "$render" "$scene.raytrace" \
        -O "method=$method depth=3 mode=shader-all" -o "$work/broken-$method.exr" --size $size \
        --camera $camera --strict || exit 1
done
echo "broken geometric test, method=barycentric (unaffected):"
"$masked" "$work/broken-barycentric.exr" "$work/barycentric.exr" --mask "$work/mask.exr" \
    --inside-at-most 0 || status=1
# Measured 76% of the mirror pixels: the rest already reflect the open front of the box, i.e.
# the background.
echo "broken geometric test, method=geometric (every mirror shows the background):"
"$masked" "$work/broken-geometric.exr" "$work/barycentric.exr" --mask "$work/mask.exr" \
    --erode 1 --inside-at-least 0.5 || status=1
exit $status
