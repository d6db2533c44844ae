#!/bin/sh
# floor=FLOOR (COEF or COEF:PATTERN) under a real model ($OSGRT_SHARED_DATA; skipped without it):
# MODEL.floor=FLOOR.raytrace renders at 160x120 in the home view with no OpenGL error (--strict)
# and no NaN or infinite pixel, and against osgrt-reference -O floor=FLOOR (the same floor,
# floor/GroundPlane.h):
# - the floor is a mirror covering at least 15% of the image (the reference's mask);
# - the home view is the model's as without the floor: outside the mirror every pixel equals the
#   model rendered alone (MODEL, no .raytrace), so the floor neither moves nor shrinks it;
# - the mirrors change against the floor that reflects nothing (floor=0, same pattern), nothing
#   else does, and inside them the image is the reference's reflection blended over that floor
#   with COEF (the default mode, fixed-reflective; as sample_models_reflect_like_reference.sh),
#   at most MAX_BAD of the mirror pixels off by more than 0.01;
# - the model's reflection is in the floor: at least MIN_MODEL of the mirror pixels of the
#   reference's reflection show something other than the clear colour, and as many of the GL
#   image's differ from a floor reflecting only the clear colour.
# usage: floor_reflects_model_like_reference.sh RENDER REFERENCE MASKED STATS MODEL FLOOR MAX_BAD
#        MIN_MODEL
set -eu
render=$1 reference=$2 masked=$3 stats=$4 model=$5 floor=$6 max_bad=$7 min_model=$8
coef=${floor%%:*}
pattern=${floor#"$coef"}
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

echo "== $model.floor=$floor.raytrace, home view"
code=0
"$render" "$file.floor=$floor.raytrace" -o "$work/floor.exr" --size $size --home --strict \
    >"$work/log" 2>&1 || code=$?
sed 's/^/  /' "$work/log"
[ $code -eq 0 ] || { echo "FAIL: osgrt-render exit status $code (8: GL errors)"; exit 1; }
"$render" "$file.floor=0$pattern.raytrace" -o "$work/floor0.exr" --size $size --home --strict \
    >/dev/null 2>&1 || { echo "FAIL: the floor reflecting nothing does not render"; exit 1; }
"$render" "$file" -o "$work/alone.exr" --size $size --home --strict >/dev/null 2>&1 ||
    { echo "FAIL: the model alone does not render"; exit 1; }
"$reference" "$file" -O "floor=$floor" -o "$work/ref.exr" --mask "$work/mask.exr" \
    --reflection "$work/refl.exr" --size $size --home --depth 4 || exit 1

echo "== finite, and not black"
"$stats" "$work/floor.exr" --finite --background $background --foreground-at-least 0.05 \
    --foreground-mean-at-least 0.1 || fail "NaN/Inf, or nothing visible"
echo "== the floor is a mirror over at least 15% of the image"
"$stats" "$work/mask.exr" --background 0,0,0 --foreground-at-least 0.15 ||
    fail "the reference sees too little floor"
echo "== outside the mirror, the model alone: the home view is the model's"
"$masked" "$work/floor.exr" "$work/alone.exr" --mask "$work/mask.exr" --erode 1 \
    --outside-at-most 0 || fail "the floor changed the model's view"
echo "== the mirrors change against floor=0, nothing else does"
"$masked" "$work/floor.exr" "$work/floor0.exr" --mask "$work/mask.exr" --erode 1 \
    --inside-at-least 0.9 --outside-at-most 0 || fail "not only and not all mirror pixels change"
echo "== the reference's reflection blended over floor=0, at most $max_bad bad"
"$masked" "$work/floor.exr" --blend "$work/floor0.exr" "$work/refl.exr" --mask "$work/mask.exr" \
    --erode 1 --threshold 0.01 --inside-at-most "$max_bad" --outside-at-most 0 ||
    fail "the reflections are not the reference's"
echo "== the model in the floor: at least $min_model of the mirror pixels, reference and GL"
"$stats" "$work/refl.exr" --mask "$work/mask.exr" --background $background \
    --foreground-at-least "$min_model" || fail "the reference's floor reflects no model"
"$masked" "$work/floor.exr" --blend-solid "$work/floor0.exr" "$background,$coef" \
    --mask "$work/mask.exr" --erode 1 --inside-at-least "$min_model" ||
    fail "the GL floor reflects no model"
[ $status -eq 0 ] && echo PASS
exit $status
