#!/bin/sh
# The plugin, osgrt-reference (-O) and osgrt-bench (--options) read one option string with one
# parser (options/RaytraceOptions.h applyRaytraceOptions): each string below, with commas and
# whitespace, repeated reflect= rules and bad values, must give the three the same settings (the
# "options:" line each prints, describeRaytraceOptions) or the same refusal. A model that does
# not exist makes each stop right after reading its options. A few strings' settings are pinned
# as well, so that agreeing on a wrong reading fails too.
# usage: option_strings_parse_alike.sh OSGRT_RENDER OSGRT_REFERENCE OSGRT_BENCH DEFAULT_OSGT
set -u
render=$1 reference=$2 bench=$3 scene=$4
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
model="$work/no-such-model.osgt"
status=0

# The plugin's settings at OSG_NOTIFY_LEVEL=INFO, or its refusal, both "osgdb_raytrace: FILE:
# options: ...".
plugin_reads() {
    OSG_NOTIFY_LEVEL=INFO "$render" "$model.raytrace" -O "$1" -o "$work/x.exr" --size 8x8 2>&1 |
        sed -n 's/^osgdb_raytrace: .*no-such-model\.osgt: options: //p' | head -n 1
}
# --depth 4: the plugin's default bounce limit, which the reference's -O starts from.
reference_reads() {
    "$reference" "$model" -O "$1" --depth 4 -o "$work/x.exr" --size 8x8 2>&1 |
        sed -n 's/^osgrt-reference: options: //p' | head -n 1
}
# Its refusal is the command line's "bad --options 'STRING': CAUSE (see osgrt-bench --help)".
bench_reads() {
    br_output=$("$bench" --options "$1" --scenes "$model" --size 8x8 --frames 1 2>&1)
    br_read=$(echo "$br_output" | sed -n 's/^osgrt-bench: options: //p' | head -n 1)
    if [ -z "$br_read" ]; then
        br_read=$(echo "$br_output" | grep -F "osgrt-bench: bad --options '$1': " | head -n 1)
        br_read=${br_read#"osgrt-bench: bad --options '$1': "}
        br_read=${br_read%" (see osgrt-bench --help)"}
    fi
    echo "$br_read"
}

check() { # OPTION_STRING [EXPECTED_SETTINGS]
    plugin=$(plugin_reads "$1")
    ref=$(reference_reads "$1")
    ben=$(bench_reads "$1")
    if [ -z "$plugin" ] || [ "$plugin" != "$ref" ] || [ "$plugin" != "$ben" ]; then
        echo "FAIL: '$1' reads differently:"
        echo "  plugin:          $plugin"
        echo "  osgrt-reference: $ref"
        echo "  osgrt-bench:     $ben"
        status=1
    elif [ $# -ge 2 ] && [ "$plugin" != "$2" ]; then
        echo "FAIL: '$1' reads as '$plugin' everywhere, expected '$2'"
        status=1
    else
        echo "ok: '$1' -> $plugin"
    fi
}

defaults="mode=fixed-reflective method=watertight accel=bvh debug=off lod=off"
check "" "depth=4 $defaults"
check "reflect=a:0.5,depth=2" "depth=2 $defaults reflect=a:0.5"
check "reflect=a:0.5 depth=2" "depth=2 $defaults reflect=a:0.5"
check "reflect=Mirror*:0.9,reflect=glass?:0.25 reflect=Mirror*:0" \
    "depth=4 $defaults reflect=Mirror*:0.9 reflect=glass?:0.25 reflect=Mirror*:0"
check "depth=3,mode=shader-all,method=geometric accel=spheres debug=first-hit stats" \
    "depth=3 mode=shader-all method=geometric accel=spheres debug=first-hit lod=off stats"
check " , depth=1 ,,	mode=fixed-all " \
    "depth=1 mode=fixed-all method=watertight accel=bvh debug=off lod=off"
check "reflect=a:b:0.3 depth=8" "depth=8 $defaults reflect=a:b:0.3"
check "lod=cones,disable=stack-links" \
    "depth=4 mode=fixed-reflective method=watertight accel=bvh debug=off lod=cones disable=stack-links"
check "lod=trilinear"
check "floor=0.5,reflect=a:0.25" "depth=4 $defaults reflect=a:0.25 floor=0.5"
check "floor=0.3:plain stats floor=.75:checker" "depth=4 $defaults floor=0.75 stats"
check "floor=1:plain" "depth=4 $defaults floor=1:plain"
check "floor=0.5 floor=off" "depth=4 $defaults"
check "floor=2"
check "floor=0.5:shiny"
check "depth=9"
check "depth=-1"
check "depth"
check "reflect=a:2"
check "reflect=a,depth=2"
check "reflect=:0.5"
check "mode=unknown"
check "bogus=1"
check "noTriStripPolygons reflect=a:0.5"
check "method=baldwin-weber,reflect=a:0.1,reflect=a:nan"
[ $status -eq 0 ] && echo PASS
exit $status
