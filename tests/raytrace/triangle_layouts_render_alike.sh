#!/bin/sh
# The two vertex layouts (shaders/scene_layout.glsl, osgrt_trianglePositions) render alike: the
# default shared-vertex layout (16-bit octahedral normals) and disable=shared-vertices (a float
# copy of every vertex and normal per triangle) each match osgrt-reference with the tolerances
# of intersection_methods_agree.sh, and each other within 0.1% bad pixels and a p99 of 0.001:
# the octahedral rounding costs nothing visible. The stats option shows the option really switches the
# layout: the packed positions buffer says "vertex indices of" in one and "vertex positions of"
# in the other. Views: default.osgt from inside the box (depth 3) and curved-mirror-textures
# (curved, smoothly shaded surfaces in the reflections).
# usage: triangle_layouts_render_alike.sh RENDER REFERENCE COMPARE SCENES
set -u
render=$1 reference=$2 compare=$3 scenes=$4
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/reference_comparison.sh"
size=240x180
status=0

for case in "box|$scenes/default.osgt|3|--camera 0.85,-0.95,1.3,-0.3,0.98,0.9,0,0,1" \
    "curved|$scenes/curved-mirror-textures.osgt|3|--camera 0,-1.5,0.75,0,0.1,0.35,0,0,1"; do
    IFS='|' read -r view model depth camera <<EOT
$case
EOT
    # shellcheck disable=SC2086
    "$reference" "$model" -o "$work/$view-ref.exr" --mask "$work/$view-mask.exr" --size $size \
        --depth "$depth" $camera || exit 1
    for layout in shared per-triangle; do
        options="mode=shader-all depth=$depth stats"
        expected="vertex indices of"
        if [ "$layout" = per-triangle ]; then
            options="$options disable=shared-vertices"
            expected="vertex positions of"
        fi
        echo "== $view, $layout vertices ($options)"
        # shellcheck disable=SC2086
        OSG_NOTIFY_LEVEL=NOTICE "$render" "$model.raytrace" -O "$options" \
            -o "$work/$view-$layout-gl.exr" --size $size \
            --strict $camera >"$work/render.log" 2>&1 || { cat "$work/render.log"; exit 1; }
        grep -q "positions .* bytes  $expected" "$work/render.log" ||
            { cat "$work/render.log"; echo "FAIL: $view, $layout: no '$expected' in the stats"; status=1; }
        ln -s "$work/$view-ref.exr" "$work/$view-$layout-ref.exr"
        ln -s "$work/$view-mask.exr" "$work/$view-$layout-mask.exr"
        compare_with_reference "$view-$layout" 0.01 0.002 0.015 0.002 || status=1
    done
    echo "$view, shared against per-triangle vertices:"
    compare_named "$view, layouts" "$work/$view-shared-gl.exr" "$work/$view-per-triangle-gl.exr" \
        --bad-threshold 0.01 --max-bad-fraction 0.001 --max-abs-p99 0.001 || status=1
done
exit $status
