#!/bin/sh
# Unknown or malformed raytrace options, given as reader options or in the file name, make the
# load fail with a message naming the option and what is accepted (no half-configured graph).
# usage: bad_options_fail_with_message.sh OSGRT_RENDER DEFAULT_OSGT
set -u
render=$1 scene=$2
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
expect=$(dirname "$0")/../gl/expect_failure.sh
status=0
check() { # PATTERN FILE [OPTIONS]: osgrt-render exits 4 (scene unreadable)
    sh "$expect" 4 "$1" "$render" "$2" -O "${3:-}" -o "$work/x.exr" --size 64x48 || status=1
}
check "unknown raytrace option 'bogus=1' \(accepted: depth=0\.\.8, mode=" "$scene.raytrace" "bogus=1"
check "raytrace option 'depth=x': depth must be an integer in 0\.\.8" "$scene.raytrace" "depth=x"
check "raytrace option 'depth=9': depth must be an integer in 0\.\.8" "$scene.raytrace" "depth=9"
check "raytrace option 'mode=nope': mode must be one of fixed-reflective\|fixed-all\|shader-reflective\|shader-all" \
    "$scene.raytrace" "mode=nope"
check "raytrace option 'method=fast': method must be one of barycentric\|geometric\|moller-trumbore\|watertight\|baldwin-weber" \
    "$scene.raytrace" "method=fast"
check "raytrace option 'accel=octree': accel must be one of bvh\|spheres" \
    "$scene.raytrace" "accel=octree"
check "reflect=mirror: expected NAME_GLOB:COEF" "$scene.raytrace" "reflect=mirror"
# The same through the file name.
check "raytrace option 'depth=x': depth must be an integer" "$scene.depth=x.raytrace"
check "raytrace option 'method=moller': method must be one of barycentric\|" \
    "$scene.method=moller.raytrace"
check "unknown raytrace option 'bogus=1'" "$scene.depth=2,bogus=1.raytrace"
# floor=COEF[:PATTERN]: one message naming the file, the option and what is wrong with it.
floor="floor must be COEF\\[:checker\\|plain\\]\\|off with COEF in \\[0,1\\]"
check "osgdb_raytrace: .*default\.osgt: options: raytrace option 'floor=abc': $floor \(COEF 'abc' is not a number\)" \
    "$scene.raytrace" "floor=abc"
check "osgdb_raytrace: .*default\.osgt: options: raytrace option 'floor=2': $floor \(COEF 2 is outside \[0,1\]\)" \
    "$scene.floor=2.raytrace"
check "osgdb_raytrace: .*default\.osgt: options: raytrace option 'floor=0\.5:shiny': $floor \(PATTERN 'shiny' is not one of checker\|plain\)" \
    "$scene.floor=0.5:shiny.raytrace"
# A missing model is named (osgrt-render exits 3: not found).
sh "$expect" 3 "osgdb_raytrace: .*no-such-model\.osgt: load: cannot find the model file" "$render" \
    "$(dirname "$scene")/no-such-model.osgt.depth=2.raytrace" -o "$work/x.exr" || status=1
exit $status
