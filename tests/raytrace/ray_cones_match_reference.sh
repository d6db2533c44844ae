#!/bin/sh
# lod=cones against osgrt-reference -O lod=cones (the same ray cones in double,
# reference/tracer/RayCones.h): curved-mirror-textures.osgt with its textures made mipmapping
# (MIN_FILTER LINEAR -> LINEAR_MIPMAP_LINEAR in a copy: the bundled scenes' textures are LINEAR,
# for which GL and lod=cones read level 0 only), depth 3, mode=shader-all, zero GL errors. The
# chrome sphere minifies the floor and walls, so the cones pick deeper levels towards its rim.
# Measured on llvmpipe at 160x120: image p99 2.5e-3, bad 0.14%; sphere (7864 px) p99 5.1e-3, bad
# 0.33% (max 0.023: the packed levels are RGBA8-rounded per level, the reference's are not, and
# GL's quad derivatives against the reference's forward differences move a level boundary by a
# pixel). So that the comparison cannot pass with the cones doing nothing, lod=cones must
# change at least 20% of the sphere's pixels from lod=off (38% measured), in GL and in the
# reference alike.
# usage: ray_cones_match_reference.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 compare=$3 masked=$4 scene=$5
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/reference_comparison.sh"
size=160x120
camera="--camera 0,-1.5,0.75,0,0.1,0.35,0,0,1"
model="$work/mipmapped.osgt"
sed 's/MIN_FILTER LINEAR $/MIN_FILTER LINEAR_MIPMAP_LINEAR /' "$scene" >"$model" || exit 1
if ! grep -q "MIN_FILTER LINEAR_MIPMAP_LINEAR" "$model"; then
    echo "FAIL: no texture of $scene was made mipmapping"
    exit 1
fi

status=0
for lod in cones off; do
    # shellcheck disable=SC2086
    "$reference" "$model" -O "lod=$lod" -o "$work/$lod-ref.exr" --mask "$work/mask.exr" \
        --size $size --depth 3 $camera || exit 1
    # shellcheck disable=SC2086
    "$render" "$model.raytrace" -O "mode=shader-all depth=3 lod=$lod" -o "$work/$lod-gl.exr" \
        --size $size --strict $camera || exit 1
done
echo "cones, whole image:"
compare_named "cones, whole image" "$work/cones-gl.exr" "$work/cones-ref.exr" \
    --bad-threshold 0.01 --max-bad-fraction 0.004 --max-abs-p99 0.006 || status=1
echo "cones, mirrors:"
compare_named "cones, mirrors" "$work/cones-gl.exr" "$work/cones-ref.exr" \
    --mask "$work/mask.exr" --bad-threshold 0.01 --max-bad-fraction 0.01 --max-abs-p99 0.012 ||
    status=1
for image in gl ref; do
    if ! "$masked" "$work/cones-$image.exr" "$work/off-$image.exr" --mask "$work/mask.exr" \
        --inside-at-least 0.2; then
        echo "FAIL: lod=cones changes too few mirror pixels from lod=off ($image)"
        status=1
    fi
done
[ $status -eq 0 ] && echo PASS
exit $status
