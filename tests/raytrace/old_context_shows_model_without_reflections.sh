#!/bin/sh
# In a context that cannot run pass 2 (here Mesa made to offer OpenGL 3.0 with GLSL 1.30) the
# plugin switches reflections off with a warning saying why: no GL error (--strict), and the
# image is exactly the plain model's in the same context.
# usage: old_context_shows_model_without_reflections.sh OSGRT_RENDER IMAGE_DIFFERENCE_CHECK SCENE
set -u
render=$1 difference=$2 scene=$3
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
MESA_GL_VERSION_OVERRIDE=3.0 MESA_GLSL_VERSION_OVERRIDE=130
export MESA_GL_VERSION_OVERRIDE MESA_GLSL_VERSION_OVERRIDE
"$render" "$scene" --gl 3.0 -o "$work/plain.exr" --size 160x120 --strict || exit 1
"$render" "$scene.raytrace" --gl 3.0 -o "$work/raytrace.exr" --size 160x120 --frames 2 \
    --strict >"$work/log" 2>&1
code=$?
cat "$work/log"
[ $code -eq 0 ] || { echo "FAIL: osgrt-render exited $code"; exit 1; }
grep -q "GL_SHADING_LANGUAGE_VERSION: 1.30" "$work/log" ||
    { echo "FAIL: Mesa did not give the GLSL 1.30 context this test needs"; exit 1; }
grep -q "raytrace: reflections switched off: GLSL 1.3 is older than the 3.30" "$work/log" ||
    { echo "FAIL: no warning"; exit 1; }
"$difference" "$work/plain.exr" "$work/raytrace.exr" 0
