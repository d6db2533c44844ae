#!/bin/sh
# headless_backends_render_alike.sh OSGRT_RENDER OSGRT_DIFF SCENE_DIR WORKDIR
#
# osgrt-render --backend osmesa and --backend egl render the same frames of every bundled scene
# (SCENE_DIR/*.osgt; animated-shapes at a pose 1.2 s into its animation), through
# .raytrace, with no GL error (--strict); osgrt-diff then compares each pair with
#   --fail 0.001: every sample within 1e-3, no pixel allowed over it.
# Measured at 320x240 on Mesa 22.3.6's llvmpipe: at most 6 pixels of 76800 differ at all, by
# 4.9e-4 at most (one half-float step just above 0.5: the two rasterise a few edge samples
# differently), so the threshold is twice that. The animated scene's pose must matter: its
# frame at 1.2 s must differ from the one at 0 by more than the threshold.
# OSGRT_BACKEND_TEST_MUTATION=egl-later-frame renders egl's animated frame 0.1 s later; the
# test must then fail on the animated scene (tests/mutation).
# EGL's device platform (EGL_EXT_platform_device, the path NVIDIA's driver takes) is checked too:
# OSGRT_EGL_DEVICE=0 picks Mesa's software device, whose default frame must equal the
# surfaceless one within the same 1e-3.
set -u
# A mutation run gets its own folder: it may run beside the plain one.
render=$1 diff=$2 scenes=$3 workdir=$4${OSGRT_BACKEND_TEST_MUTATION:+-$OSGRT_BACKEND_TEST_MUTATION}
mkdir -p "$workdir" || exit 1
status=0
size=320x240
fail() { echo "FAIL: $*"; status=1; }

# draw BACKEND SCENE OUT [osgrt-render arguments]
draw() {
    backend=$1 scene=$2 out=$3
    shift 3
    "$render" "$scenes/$scene.osgt.raytrace" --backend "$backend" --size $size -o "$out" \
        --strict "$@" >"$out.log" 2>&1 || {
        sed 's/^/  /' "$out.log"
        fail "$scene: --backend $backend exited with $?"
        return 1
    }
    grep "backend:\|GL errors" "$out.log" | sed "s/^/  [$backend $scene] /"
}

scene_count=0
for scene_file in "$scenes"/*.osgt; do
    scene=$(basename "$scene_file" .osgt)
    scene_count=$((scene_count + 1))
    set -- --frames 1
    egl_time=0.4
    [ "${OSGRT_BACKEND_TEST_MUTATION:-}" = egl-later-frame ] && egl_time=0.45
    [ "$scene" = animated-shapes ] && set -- --frames 4 --frame-time 0.4
    draw osmesa "$scene" "$workdir/$scene-osmesa.exr" "$@" || continue
    [ "$scene" = animated-shapes ] && set -- --frames 4 --frame-time $egl_time
    draw egl "$scene" "$workdir/$scene-egl.exr" "$@" || continue
    if "$diff" "$workdir/$scene-osmesa.exr" "$workdir/$scene-egl.exr" --fail 0.001 \
        >"$workdir/$scene.diff" 2>&1; then
        echo "ok:   $scene: egl equals osmesa within 1e-3:" \
            "$(sed -n 's/^image: //p' "$workdir/$scene.diff")"
    else
        sed 's/^/  /' "$workdir/$scene.diff"
        fail "$scene: egl differs from osmesa by more than 1e-3"
    fi
done
# A wrong SCENE_DIR must not pass with nothing compared.
[ "$scene_count" -ge 10 ] || fail "only $scene_count bundled scenes in $scenes (expected 10 or more)"

if OSGRT_EGL_DEVICE=0 draw egl default "$workdir/default-device.exr" --frames 1; then
    grep -q "backend: egl (--backend egl): .*platform device 0 of " "$workdir/default-device.exr.log" ||
        fail "OSGRT_EGL_DEVICE=0: the backend line names no EGL device"
    if "$diff" "$workdir/default-egl.exr" "$workdir/default-device.exr" --fail 0.001 \
        >"$workdir/device.diff" 2>&1; then
        echo "ok:   default: EGL device 0 equals the surfaceless platform within 1e-3"
    else
        sed 's/^/  /' "$workdir/device.diff"
        fail "default: EGL device 0 differs from the surfaceless platform by more than 1e-3"
    fi
fi

# The animated comparison is only worth something if the pose shows.
if draw egl animated-shapes "$workdir/animated-start.exr" --frames 1 --frame-time 0; then
    if "$diff" "$workdir/animated-start.exr" "$workdir/animated-shapes-egl.exr" --fail 0.001 \
        >"$workdir/animated-start.diff" 2>&1; then
        fail "animated-shapes: the frame at 1.2 s equals the one at 0; the scene does not animate"
    else
        echo "ok:   animated-shapes: the frame at 1.2 s differs from the one at 0"
    fi
fi

[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
