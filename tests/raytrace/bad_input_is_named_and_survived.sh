#!/bin/sh
# Bad input to the raytrace pseudo-loader, one CASE per test: the load fails (or goes on) with
# an OSG_WARN / OSG_NOTICE line that names the file and the problem, nothing crashes, and what
# does render has no NaN or infinite pixel.
#   missing-model  nope.osgt.raytrace: osgrt-render exits 3, osgviewer exits 1, both print the
#                  plugin's "cannot find the model file 'nope.osgt'"
#   not-a-scene    a text file named .osgt: exit 4 (osgviewer 1), "the model file '…' loads nothing"
#   empty-scene    a Group with no children: the collector's "no triangles" notice, the plugin's
#                  "no reflective object in '…'; returning the model unchanged", and osgrt-render
#                  refuses the empty scene (exit 4) exactly as it does without .raytrace
#   bad-geometry   NaN vertices, a repeated vertex and collinear vertices in the mirror: counted
#                  and dropped with a notice naming the file, the image finite, the two good
#                  triangles of the mirror reflect the ceiling as osgrt-reference traces it
#   no-normals     a mirror without normals: flat normals generated (the collector's summary),
#                  the image finite and the reflection of the ceiling as osgrt-reference traces
#                  it, which needs the generated normals to be the mirror plane's (their sign
#                  does not change a reflection), and each mirror pixel near the ceiling's
#                  green, which does not rely on the collector the reference shares
#   bad-options    depth=-1, reflect=*:2 and more malformed values fail with their messages (exit
#                  4); an empty option string loads and renders like no option at all
# usage: bad_input_is_named_and_survived.sh CASE RENDER REFERENCE COMPARE MASKED STATS DATA_DIR SCENES
set -eu
case_name=$1 render=$2 reference=$3 compare=$4 masked=$5 stats=$6 data=$7 scenes=$8
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
expect=$(dirname "$0")/../gl/expect_failure.sh
viewer=${OSGRT_OSG_PREFIX:?OSGRT_OSG_PREFIX must name the fork}/bin/osgviewer
size=160x120
background=0.2,0.2,0.4 # osgViewer's clear colour
status=0

fail() {
    echo "FAIL: $*"
    status=1
}

# crash_free CODE: a signal (128 + n) or timeout's 124 is a crash or a hang, not a refusal.
crash_free() {
    [ "$1" -lt 124 ] || fail "exit status $1: crashed or hung"
}

# viewer_refuses PATTERN FILE: the fork's osgviewer, run in the work folder, prints PATTERN and
# "No data loaded" and exits 1 before it opens a window, so no display is needed.
viewer_refuses() {
    code=0
    (cd "$work" && DISPLAY= exec timeout 60 "$viewer" "$2") >"$work/viewer.log" 2>&1 || code=$?
    echo "osgviewer $2: exit status $code"
    sed 's/^/  /' "$work/viewer.log"
    crash_free $code
    [ $code -eq 1 ] || fail "osgviewer exit status $code, not 1"
    grep -Eq -- "$1" "$work/viewer.log" || fail "osgviewer does not print /$1/"
    grep -q "No data loaded" "$work/viewer.log" || fail "osgviewer does not say 'No data loaded'"
}

# render_logged LEVEL LOG ARG...: osgrt-render with OSG_NOTIFY_LEVEL=LEVEL, output in LOG; fails
# the test on any non-zero exit (--strict: on any GL error too).
render_logged() {
    level=$1 log=$2
    shift 2
    code=0
    OSG_NOTIFY_LEVEL=$level "$render" "$@" --size $size --strict >"$log" 2>&1 || code=$?
    echo "osgrt-render $*: exit status $code"
    sed 's/^/  /' "$log"
    crash_free $code
    [ $code -eq 0 ] || fail "osgrt-render exit status $code"
}

# needs LOG PATTERN: LOG holds a line matching the extended regular expression PATTERN.
needs() {
    grep -Eq -- "$2" "$1" || fail "no line matches /$2/"
}

# reflects_like_reference MODEL: the raytraced mirror is the reference's reflection of the
# ceiling blended over the plain render (fixed-reflective, k = 0.8), and every other pixel is
# the plain render (tests/raytrace/fixed_lighting_blends_reflection_over_pass_one.sh); the
# mirror is one flat colour here, so no edge allowance inside beyond --erode 1.
reflects_like_reference() {
    "$render" "$1" -o "$work/plain.exr" --size $size --strict >/dev/null 2>&1 ||
        fail "the plain model does not render"
    "$reference" "$1" -O "reflect=mirror:0.8" -o "$work/ref.exr" --mask "$work/mask.exr" \
        --reflection "$work/refl.exr" --size $size --depth 4 >/dev/null ||
        fail "osgrt-reference failed"
    "$masked" "$work/raytrace.exr" --blend "$work/plain.exr" "$work/refl.exr" \
        --mask "$work/mask.exr" --erode 1 --threshold 0.01 --inside-at-most 0 \
        --outside-at-most 0 || fail "not the reference reflection over the plain model"
    echo "and the mirror pixels change:"
    "$masked" "$work/raytrace.exr" "$work/plain.exr" --mask "$work/mask.exr" --erode 1 \
        --inside-at-least 1 || fail "mirror pixels equal the plain model's"
    # Independent of the collector the reference shares: with the mirror plane's normal every
    # camera ray through the mirror reflects up to the ceiling, so each mirror pixel is
    # 0.2 pass1 + 0.8 ceiling, within 0.2 |pass1 - ceiling| <= 0.2 * 0.8 = 0.16 of the ceiling's
    # emission (0.1, 0.8, 0.2); the dark mirror (0.1 diffuse) or the background are >= 0.6 off.
    echo "and show the ceiling's green:"
    "$masked" "$work/raytrace.exr" --solid 0.1,0.8,0.2 --mask "$work/mask.exr" --erode 1 \
        --threshold 0.17 --inside-at-most 0 || fail "the mirror does not reflect the ceiling"
}

case $case_name in
missing-model)
    (cd "$work" && sh "$expect" 3 "raytrace: cannot find the model file 'nope\.osgt'" \
        "$render" nope.osgt.raytrace -o x.exr --size $size) || status=1
    viewer_refuses "raytrace: cannot find the model file 'nope\.osgt'" nope.osgt.raytrace
    ;;
not-a-scene)
    file=$data/not-a-scene.osgt
    pattern="raytrace: the model file '.*/not-a-scene\.osgt' loads nothing"
    sh "$expect" 4 "$pattern" "$render" "$file.raytrace" -o "$work/x.exr" --size $size ||
        status=1
    viewer_refuses "$pattern" "$file.raytrace"
    ;;
empty-scene)
    file=$data/empty-group.osgt
    sh "$expect" 4 "cannot render '.*/empty-group\.osgt': it loads as an empty scene" "$render" \
        "$file" -o "$work/x.exr" --size $size || status=1
    OSG_NOTIFY_LEVEL=NOTICE sh "$expect" 4 \
        "cannot render '.*/empty-group\.osgt\.raytrace': it loads as an empty scene" "$render" "$file.raytrace" -o "$work/x.exr" --size $size >"$work/log" 2>&1 || status=1
    cat "$work/log"
    needs "$work/log" "osgRaytrace: the scene has no triangles to raytrace \(collected 0 drawables"
    needs "$work/log" "raytrace: no reflective object in '.*/empty-group\.osgt' .*returning the model unchanged"
    ;;
bad-geometry)
    file=$data/nan-and-degenerate.osgt
    render_logged INFO "$work/log" "$file.raytrace" -O "reflect=mirror:0.8" \
        -o "$work/raytrace.exr"
    needs "$work/log" "raytrace: '.*/nan-and-degenerate\.osgt': dropped 2 non-finite, 2 degenerate and 0 out-of-range triangles"
    needs "$work/log" "osgRaytrace: collected 2 drawables \(1 reflective\), 4 triangles"
    "$stats" "$work/raytrace.exr" --finite --background $background --foreground-at-least 0.05 ||
        fail "the image is not finite or shows no mirror"
    reflects_like_reference "$file"
    ;;
no-normals)
    file=$data/no-normals.osgt
    render_logged INFO "$work/log" "$file.raytrace" -O "reflect=mirror:0.8" \
        -o "$work/raytrace.exr"
    needs "$work/log" "osgRaytrace: collected 2 drawables \(1 reflective\), 4 triangles.*with generated normals: 1"
    "$stats" "$work/raytrace.exr" --finite --background $background --foreground-at-least 0.05 ||
        fail "the image is not finite or shows no mirror"
    reflects_like_reference "$file"
    ;;
bad-options)
    scene=$scenes/default.osgt
    check() { # PATTERN OPTIONS: osgrt-render exits 4 (scene unreadable)
        sh "$expect" 4 "$1" "$render" "$scene.raytrace" -O "$2" -o "$work/x.exr" --size 64x48 ||
            status=1
    }
    check "raytrace option 'depth=-1': depth must be an integer in 0\.\.8" "depth=-1"
    check "raytrace option 'depth=': depth must be an integer in 0\.\.8" "depth="
    check "raytrace option 'depth=1e1': depth must be an integer in 0\.\.8" "depth=1e1"
    check "reflect=\*:2: expected NAME_GLOB:COEF with COEF in \[0,1\] \(COEF 2 is outside \[0,1\]\)" \
        "reflect=*:2"
    check "reflect=\*:-0\.1: expected NAME_GLOB:COEF .*\(COEF -0\.1 is outside \[0,1\]\)" \
        "reflect=*:-0.1"
    check "reflect=\*:nan: expected NAME_GLOB:COEF .*\(COEF nan is outside \[0,1\]\)" "reflect=*:nan"
    check "reflect=\*:: expected NAME_GLOB:COEF .*\(empty COEF\)" "reflect=*:"
    check "reflect=:0\.5: expected NAME_GLOB:COEF .*\(empty NAME_GLOB\)" "reflect=:0.5"
    check "reflect=: expected NAME_GLOB:COEF .*\(no ':' before COEF\)" "reflect="
    check "raytrace option 'mode=': mode must be one of fixed-reflective\|" "mode="
    check "unknown raytrace option 'stats=1' \(accepted: " "stats=1"
    check "unknown raytrace option '=' \(accepted: " "="
    # The message also reaches osgviewer's user, before any window opens.
    viewer_refuses "raytrace option: reflect=\*:2: expected NAME_GLOB:COEF" \
        "$scenes/default.osgt.reflect=*:2.raytrace"
    # An empty option string (and stray separators) is no option.
    "$render" "$scene.raytrace" -o "$work/none.exr" --size $size --strict >/dev/null 2>&1 ||
        fail "default.osgt.raytrace does not render"
    for options in "" " " ","; do
        render_logged NOTICE "$work/log" "$scene.raytrace" -O "$options" -o "$work/empty.exr"
        "$compare" "$work/empty.exr" "$work/none.exr" --max-abs 0 >/dev/null ||
            fail "-O '$options' renders differently from no option"
    done
    ;;
*)
    echo "usage: $0 CASE ...: unknown case '$case_name'"
    exit 2
    ;;
esac
[ $status -eq 0 ] && echo PASS
exit $status
