#!/bin/sh
# Real models nobody here wrote ($OSGRT_SHARED_DATA, the OpenSceneGraph-Data samples) load through
# .raytrace with a reflect= rule, render at 160x120 with no OpenGL error (--strict) and no NaN or
# infinite pixel, are not black (at least 5% of the pixels differ from the clear colour and their
# mean (R+G+B)/3 exceeds 0.1; measured 14-16% and 0.26-0.40), their mirror pixels (osgrt-
# reference's mask) differ from the plain model's and nothing else does, and inside the mirrors
# the image is osgrt-reference's reflection blended over the plain render with k (the default
# mode, fixed-reflective; tests/raytrace/fixed_lighting_blends_reflection_over_pass_one.sh).
# The sample models name no parts: their root Group/Geode carries the file's name ("cow.osg"),
# so a rule marks the whole model (or "*" does).
# Tolerance inside the mirrors: a pixel is bad above 0.01, and MAX_BAD of the mirror pixels
# (one pixel of the mask's border left out) may be bad: float GPU rays and the double-precision
# reference pick different triangles or miss near silhouettes seen in the mirror, more so after
# several bounces. Measured on llvmpipe, depth 4 (the default): cow 0.04% (1 of 2324), glider 0%,
# dumptruck 2.8% (66 of 2353: 1.2% already at depth 1, each a reflected ray hitting a different
# part by 0.23 = k * the part's contrast with the background; 23k triangles, many thin).
# usage: sample_models_reflect_like_reference.sh RENDER REFERENCE MASKED STATS MODEL REFLECT
#        MAX_BAD [CAMERA]   (CAMERA: ex,ey,ez,cx,cy,cz,ux,uy,uz; default the home view)
set -eu
render=$1 reference=$2 masked=$3 stats=$4 model=$5 reflect=$6 max_bad=$7
camera=--home
[ $# -lt 8 ] || camera="--camera $8"
data=${OSGRT_SHARED_DATA:-}
if [ -z "$data" ] || [ ! -d "$data" ]; then
    echo "skipped: no sample models: OSGRT_SHARED_DATA ('$data') is not a folder"
    exit 77
fi
file=$data/$model
[ -f "$file" ] || { echo "skipped: $file is missing"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
size=160x120
background=0.2,0.2,0.4 # osgViewer's clear colour
status=0
fail() {
    echo "FAIL: $*"
    status=1
}

echo "== $model.raytrace -O reflect=$reflect, $camera"
code=0
# shellcheck disable=SC2086
"$render" "$file.raytrace" -O "reflect=$reflect" -o "$work/raytrace.exr" --size $size $camera \
    --strict >"$work/log" 2>&1 || code=$?
sed 's/^/  /' "$work/log"
[ $code -eq 0 ] || { echo "FAIL: osgrt-render exit status $code (8: GL errors)"; exit 1; }
# shellcheck disable=SC2086
"$render" "$file" -o "$work/plain.exr" --size $size $camera --strict >/dev/null 2>&1 ||
    { echo "FAIL: the plain model does not render"; exit 1; }
# shellcheck disable=SC2086
"$reference" "$file" -O "reflect=$reflect" -o "$work/ref.exr" --mask "$work/mask.exr" \
    --reflection "$work/refl.exr" --size $size $camera --depth 4 || exit 1

echo "== finite, and not black: at least 5% of the pixels not background, mean above 0.1"
"$stats" "$work/raytrace.exr" --finite --background $background --foreground-at-least 0.05 \
    --foreground-mean-at-least 0.1 || fail "NaN/Inf, or nothing visible"
echo "== the mirrors change, nothing else does"
"$masked" "$work/raytrace.exr" "$work/plain.exr" --mask "$work/mask.exr" --erode 1 \
    --inside-at-least 0.9 --outside-at-most 0 || fail "not only and not all mirror pixels change"
echo "== the reference's reflection blended over the plain render, at most $max_bad bad"
"$masked" "$work/raytrace.exr" --blend "$work/plain.exr" "$work/refl.exr" \
    --mask "$work/mask.exr" --erode 1 --threshold 0.01 --inside-at-most "$max_bad" \
    --outside-at-most 0 || fail "the reflections are not the reference's"
[ $status -eq 0 ] && echo PASS
exit $status
