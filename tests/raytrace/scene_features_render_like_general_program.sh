#!/bin/sh
# The scene-features speed-up (a pass-2 program compiled for the packed scene's features,
# graph/SceneFeatureDefines.h) draws what the general program draws (disable=scene-features,
# every feature decided at run time), and both match osgrt-reference:
# - default.osgt from inside the box (a texture, one light), cornell-box.osgt (untextured, one
#   light), several-lights.osgt (three lights, one a spot) and make_flat_lit_scene's scene with
#   its box made a mirror (vertex colours, three lights; no bundled scene has vertex colours)
#   render in mode=shader-all at depth 3 with no GL error, each program against the reference
#   with the tolerances of shader_lighting_matches_reference.sh (bad above 0.01; image 1% bad,
#   mirrors 1.5% bad, p99 0.002), and the two programs against each other within 0.002 at every
#   pixel (the same arithmetic, only the compiler's order may differ; measured 0 on llvmpipe);
# - the switch is live: with the texture and colour code cut from the specialised program only
#   (a sed on a copy of shaders/, OSGRT_SHADER_DIR), default.osgt's specialised render loses its
#   texture (at least 2% of the image changes; measured 4.1%) and the coloured scene's its
#   vertex colours (at least 1%; measured 5.4%), while the general program's renders stay the
#   same, so the renders above were of two programs.
# usage: scene_features_render_like_general_program.sh RENDER REFERENCE COMPARE MASKED SCENE
#        SHADERS MAKE_FLAT_LIT_SCENE
set -u
render=$1 reference=$2 compare=$3 scene=$5 shaders=$6 make_coloured=$7
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/reference_comparison.sh"
size=240x180
scenes=$(dirname "$scene")
"$make_coloured" "$work/coloured.osgt" || exit 1
status=0

# render_program NAME MODEL OPTIONS CAMERA-ARGUMENTS...: $work/NAME.exr in mode=shader-all at
# depth 3 with OPTIONS added, zero GL errors. (Variables prefixed: shell functions share the
# caller's, and reference_comparison.sh's functions set name, model and depth of their own.)
render_program() {
    rp_name=$1 rp_model=$2 rp_options=$3
    shift 3
    # shellcheck disable=SC2086
    "$render" "$rp_model.raytrace" -O "mode=shader-all depth=3 $rp_options" \
        -o "$work/$rp_name.exr" --size $size --strict "$@"
}

# The views of osgrt-bench's scene-views.txt (the scene tests' own), mirrors in view.
for case in "textured|$scene||--camera 0.85,-0.95,1.3,-0.3,0.98,0.9,0,0,1" \
    "cornell|$scenes/cornell-box.osgt||--camera -0.6,-0.9,1.2,0.2,0.9,0.6,0,0,1" \
    "lights|$scenes/several-lights.osgt||--camera 0,-2.2,1.3,0,0.5,0.8,0,0,1" \
    "coloured|$work/coloured.osgt|reflect=box:0.5|--home"; do
    IFS='|' read -r sf_name sf_model sf_options sf_camera <<EOT
$case
EOT
    echo "== $sf_name: $(basename "$sf_model") $sf_options"
    # shellcheck disable=SC2086
    "$reference" "$sf_model" -O "$sf_options" -o "$work/$sf_name-ref.exr" \
        --mask "$work/$sf_name-mask.exr" --size $size --depth 3 $sf_camera || exit 1
    # shellcheck disable=SC2086
    render_program "$sf_name-gl" "$sf_model" "$sf_options" $sf_camera || exit 1
    # shellcheck disable=SC2086
    render_program "$sf_name-general-gl" "$sf_model" "$sf_options disable=scene-features" \
        $sf_camera || exit 1
    compare_with_reference "$sf_name" 0.01 0.002 0.015 0.002 || status=1
    ln -s "$work/$sf_name-ref.exr" "$work/$sf_name-general-ref.exr"
    ln -s "$work/$sf_name-mask.exr" "$work/$sf_name-general-mask.exr"
    compare_with_reference "$sf_name-general" 0.01 0.002 0.015 0.002 || status=1
    echo "$sf_name, scene-features against the general program:"
    compare_named "$sf_name, scene-features against general" "$work/$sf_name-gl.exr" \
        "$work/$sf_name-general-gl.exr" --max-abs 0.002 || status=1
done

# The switch is live: no texture or colour code in the specialised program.
rm -rf "$work/shaders" && mkdir "$work/shaders" && cp "$shaders"/*.glsl "$work/shaders/" || exit 1
sed -i 's/^#if defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_\(TEXTURES\|VERTEX_COLORS\))$/#if defined(OSGRT_DISABLE_SCENE_FEATURES)/' \
    "$work/shaders/lighting.glsl"
[ "$(grep -c '^#if defined(OSGRT_DISABLE_SCENE_FEATURES)$' "$work/shaders/lighting.glsl")" -eq 2 ] ||
    { echo "FAIL: sed on lighting.glsl's texture and colour code"; exit 1; }
for case in "textured|$scene||--camera 0.85,-0.95,1.3,-0.3,0.98,0.9,0,0,1|0.02" \
    "coloured|$work/coloured.osgt|reflect=box:0.5|--home|0.01"; do
    IFS='|' read -r sf_name sf_model sf_options sf_camera sf_changed <<EOT
$case
EOT
    # shellcheck disable=SC2086
    OSGRT_SHADER_DIR="$work/shaders" render_program "broken-$sf_name-gl" "$sf_model" \
        "$sf_options" $sf_camera || exit 1
    # shellcheck disable=SC2086
    OSGRT_SHADER_DIR="$work/shaders" render_program "broken-$sf_name-general-gl" "$sf_model" \
        "$sf_options disable=scene-features" $sf_camera || exit 1
    echo "$sf_name, feature code cut, general program (unaffected):"
    compare_named "$sf_name, feature code cut, general program" \
        "$work/broken-$sf_name-general-gl.exr" "$work/$sf_name-general-gl.exr" --max-abs 0 ||
        status=1
    echo "$sf_name, feature code cut, scene-features (the feature is gone):"
    # osgrt-diff must find the bound exceeded; its own FAIL lines are kept out of this log.
    if "$compare" "$work/broken-$sf_name-gl.exr" "$work/$sf_name-gl.exr" --bad-threshold 0.01 \
        --max-bad-fraction "$sf_changed" >"$work/live.log" 2>&1; then
        sed -n 's/^image: /  /p' "$work/live.log"
        echo "FAIL: $sf_name: the feature's code cut from the specialised program changes at" \
            "most $sf_changed of the image"
        status=1
    else
        sed -n 's/^image: /  changed as expected: /p' "$work/live.log"
    fi
done
exit $status
