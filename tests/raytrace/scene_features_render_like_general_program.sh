#!/bin/sh
# The scene-features speed-up (a pass-2 program compiled for the packed scene's features,
# graph/SceneFeatureDefines.h) draws what the general program draws (disable=scene-features,
# every feature decided at run time), and both match osgrt-reference:
# - default.osgt from inside the box (a texture, the headlight), cornell-box.osgt (untextured,
#   one light) and several-lights.osgt (three lights, one a spot; untextured) render in
#   mode=shader-all at depth 3 with no GL error, each program against the reference with the
#   tolerances of shader_lighting_matches_reference.sh (bad above 0.01; image 1% bad, mirrors
#   1.5% bad, p99 0.002), and the two programs against each other within 0.002 at every pixel
#   (the same arithmetic; only the compiler's order may differ);
# - the switch is live: with the texture code left out of the specialised program for
#   textured scenes (a sed on a copy of shaders/, OSGRT_SHADER_DIR), default.osgt's specialised
#   render loses its texture (at least 2% of the image changes; measured 4.1%) while the general program's
#   stays the same, so the two renders above were two programs.
# usage: scene_features_render_like_general_program.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 compare=$3 scene=$5 shaders=$6
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/reference_comparison.sh"
size=240x180
scenes=$(dirname "$scene")
box_camera="--camera 0.85,-0.95,1.3,-0.3,0.98,0.9,0,0,1"
status=0

# render_general NAME MODEL CAMERA-ARGUMENTS...: $work/NAME-general.exr, zero GL errors
render_general() {
    rg_name=$1 rg_model=$2
    shift 2
    # shellcheck disable=SC2086
    "$render" "$rg_model.raytrace" -O "mode=shader-all depth=3 disable=scene-features" \
        -o "$work/$rg_name-general.exr" --size $size --strict "$@"
}

# The views of osgrt-bench's scene-views.txt (the scene tests' own), mirrors in view.
# (The loop's variables are prefixed: render_with_reference and compare_with_reference set name,
# model and depth of their own, shell functions sharing the caller's variables.)
for case in "textured|$scene|$box_camera" \
    "cornell|$scenes/cornell-box.osgt|--camera -0.6,-0.9,1.2,0.2,0.9,0.6,0,0,1" \
    "lights|$scenes/several-lights.osgt|--camera 0,-2.2,1.3,0,0.5,0.8,0,0,1"; do
    IFS='|' read -r sf_name sf_model sf_camera <<EOT
$case
EOT
    echo "== $sf_name: $(basename "$sf_model")"
    # shellcheck disable=SC2086
    render_with_reference "$sf_name" "$sf_model" 3 $sf_camera || exit 1
    # shellcheck disable=SC2086
    render_general "$sf_name" "$sf_model" $sf_camera || exit 1
    compare_with_reference "$sf_name" 0.01 0.002 0.015 0.002 || status=1
    ln -s "$work/$sf_name-general.exr" "$work/$sf_name-general-gl.exr"
    ln -s "$work/$sf_name-ref.exr" "$work/$sf_name-general-ref.exr"
    ln -s "$work/$sf_name-mask.exr" "$work/$sf_name-general-mask.exr"
    compare_with_reference "$sf_name-general" 0.01 0.002 0.015 0.002 || status=1
    echo "$sf_name, scene-features against the general program:"
    compare_named "$sf_name, scene-features against general" "$work/$sf_name-gl.exr" \
        "$work/$sf_name-general.exr" --max-abs 0.002 || status=1
done

# The switch is live: no texture code in the specialised program of a textured scene.
rm -rf "$work/shaders" && mkdir "$work/shaders" && cp "$shaders"/*.glsl "$work/shaders/" || exit 1
sed -i 's/^#if defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_TEXTURES)$/#if defined(OSGRT_DISABLE_SCENE_FEATURES)/' \
    "$work/shaders/lighting.glsl"
grep -q '^#if defined(OSGRT_DISABLE_SCENE_FEATURES)$' "$work/shaders/lighting.glsl" ||
    { echo "FAIL: sed on lighting.glsl's texture code"; exit 1; }
# shellcheck disable=SC2086
OSGRT_SHADER_DIR="$work/shaders" "$render" "$scene.raytrace" -O "mode=shader-all depth=3" \
    -o "$work/broken-gl.exr" --size $size --strict $box_camera || exit 1
# shellcheck disable=SC2086
OSGRT_SHADER_DIR="$work/shaders" render_general broken "$scene" $box_camera || exit 1
echo "texture code left out, general program (unaffected):"
compare_named "broken shaders, general program" "$work/broken-general.exr" \
    "$work/textured-general.exr" --max-abs 0 || status=1
echo "texture code left out, scene-features (the texture is gone):"
# osgrt-diff must find the bound exceeded; its own FAIL lines are kept out of this log.
if "$compare" "$work/broken-gl.exr" "$work/textured-gl.exr" --bad-threshold 0.01 \
    --max-bad-fraction 0.02 >"$work/live.log" 2>&1; then
    sed -n 's/^image: /  /p' "$work/live.log"
    echo "FAIL: texture code left out of the specialised program changes under 2% of the image"
    status=1
else
    sed -n 's/^image: /  changed as expected: /p' "$work/live.log"
fi
exit $status
