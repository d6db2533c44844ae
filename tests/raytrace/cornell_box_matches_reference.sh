#!/bin/sh
# cornell-box.osgt, the reference comparison case: through .raytrace in mode=shader-all it
# renders with no GL error and matches osgrt-reference over the whole image and inside the
# mirrors (flat mirror and chrome sphere), from osgviewer's home view and from inside the box
# where the flat mirror sees the sphere and the sphere the mirror (depth 3: mirrors in mirrors).
# Tolerances as shader_lighting_matches_reference.sh (bad above 0.01). Measured on llvmpipe at
# 240x180, depth 3: home image p99 2.1e-4, bad 0.03% (13 silhouette pixels), mirrors (2167 px)
# p99 2.3e-4, bad 0; inside image p99 2.4e-4, bad 0, mirrors (23199 px) p99 2.3e-4, bad 0.
# usage: cornell_box_matches_reference.sh RENDER REFERENCE COMPARE MASKED SCENE SHADERS
set -u
render=$1 reference=$2 compare=$3 scene=$5
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/reference_comparison.sh"
size=240x180
status=0
render_with_reference home "$scene" 3 --home || exit 1
compare_with_reference home 0.01 0.002 0.015 0.002 || status=1
render_with_reference inside "$scene" 3 --camera -0.6,-0.9,1.2,0.2,0.9,0.6,0,0,1 || exit 1
compare_with_reference inside 0.01 0.002 0.015 0.002 || status=1
exit $status
