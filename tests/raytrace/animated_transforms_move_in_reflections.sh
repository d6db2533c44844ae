#!/bin/sh
# animated-shapes.osgt (AnimationPathCallbacks on a MatrixTransform and a
# PositionAttitudeTransform): rendered through .raytrace at two animation times, each frame
# matches osgrt-reference collected at the same time, for accel=bvh (the instances buffer and
# the top level follow the transforms) and accel=spheres (the instance spheres and matrices);
# and the mirrors of the two frames differ, so the comparison sees the motion. osgrt-render
# renders frame k at simulation time k * S; 4 frames put the last one at 3 S.
# usage: animated_transforms_move_in_reflections.sh RENDER REFERENCE COMPARE MASKED SCENE
set -u
render=$1 reference=$2 compare=$3 masked=$4 scene=$5
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
size=200x150
camera="--camera 0,-2.6,1.2,0,0.9,0.5,0,0,1"
status=0
for time in 0.6 1.5; do
    step=$(awk "BEGIN { print $time / 3 }")
    "$reference" "$scene" -o "$work/$time-ref.exr" --mask "$work/$time-mask.exr" --size $size \
        --depth 2 --time "$time" $camera || exit 1
    for accel in bvh spheres; do
        "$render" "$scene.raytrace" -O "mode=shader-all depth=2 accel=$accel" --frames 4 \
            --frame-time "$step" -o "$work/$time-$accel.exr" --size $size $camera --strict ||
            exit 1
        echo "time $time, accel=$accel against the reference, whole image:"
        "$compare" "$work/$time-$accel.exr" "$work/$time-ref.exr" --bad-threshold 0.01 \
            --max-bad-fraction 0.01 --max-abs-p99 0.002 || status=1
        echo "time $time, accel=$accel against the reference, mirrors:"
        "$compare" "$work/$time-$accel.exr" "$work/$time-ref.exr" --mask "$work/$time-mask.exr" \
            --bad-threshold 0.01 --max-bad-fraction 0.015 --max-abs-p99 0.002 || status=1
    done
done
echo "the mirror changes between the two times (the shapes move in it):"
"$masked" "$work/0.6-bvh.exr" "$work/1.5-bvh.exr" --mask "$work/0.6-mask.exr" --erode 1 \
    --inside-at-least 0.02 || status=1
exit $status
