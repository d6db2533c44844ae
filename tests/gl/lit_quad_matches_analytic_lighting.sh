#!/bin/sh
# lit_quad_matches_analytic_lighting.sh OSGRT_RENDER LIT_QUAD_CHECK SCENE IMAGE EYE CENTER
#
# Renders SCENE with osgrt-render to IMAGE (its extension picks -o for float formats or --png
# for the 8-bit preview) from EYE towards CENTER, Z up, then has lit_quad_check compare it with
# the analytically lit colour.
set -u
render=$1 check=$2 scene=$3 image=$4 eye=$5 center=$6
mkdir -p "$(dirname "$image")" || exit 1
rm -f "$image"
case "$image" in
    *.png) output=--png ;;
    *) output=-o ;;
esac
"$render" "$scene" "$output" "$image" --size 64x64 --camera "$eye,$center,0,0,1" --strict
code=$?
if [ "$code" -ne 0 ]; then
    echo "FAIL: osgrt-render exited with $code"
    exit 1
fi
exec "$check" "$scene" "$image" "$eye" "$center"
