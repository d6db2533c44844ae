#!/bin/sh
# curved-mirror-textures.osgt: a chrome sphere among checkered and striped surfaces. Through
# .raytrace in mode=shader-all it renders with no GL error and matches osgrt-reference over the
# whole image and inside the sphere, where reflection rays sample the textures bent and
# minified (bilinear level 0 in both, docs/shading-model.md 4.4).
# Measured on llvmpipe at 240x180, depth 3: image p99 2.4e-4, bad 2 pixels (0.005%); sphere
# (17702 px) p99 2.7e-4, bad 2 pixels (0.011%, max 0.34: texel edges of the minified floor
# checker near the sphere's rim, where float and double rays pick neighbouring texels).
# usage: curved_mirror_reflects_textures_like_reference.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 compare=$3 scene=$5
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/reference_comparison.sh"
size=240x180
render_with_reference sphere "$scene" 3 --camera 0,-1.5,0.75,0,0.1,0.35,0,0,1 || exit 1
compare_with_reference sphere 0.01 0.002 0.015 0.002
