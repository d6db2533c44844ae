#!/bin/sh
# In a context that cannot run pass 2 the plugin switches reflections off with one warning
# naming the file and saying why: no GL error (--strict), and the image is exactly the plain
# model's in the same context. Two such contexts, made by Mesa's overrides:
#   3.0  OpenGL 3.0 with GLSL 1.30: buffer textures (GL_ARB_texture_buffer_object) but too old a
#        GLSL for the reflection shaders
#   2.1  OpenGL 2.1 with GLSL 1.20 and the extension hidden: no buffer textures at all
# usage: old_context_shows_model_without_reflections.sh OSGRT_RENDER IMAGE_DIFFERENCE_CHECK SCENE
set -u
render=$1 difference=$2 scene=$3
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
status=0
name=$(basename "$scene")

# old_context GL GLSL EXTENSIONS PATTERN: renders the plain and the .raytrace scene in that
# context (GLSL as Mesa's override spells it, e.g. 130) and checks the one warning matches
# PATTERN and the images are equal.
old_context() {
    gl=$1 glsl=$2 extensions=$3 pattern=$4
    glsl_printed=$((glsl / 100)).$((glsl % 100))
    MESA_GL_VERSION_OVERRIDE=$gl MESA_GLSL_VERSION_OVERRIDE=$glsl \
        MESA_EXTENSION_OVERRIDE=$extensions
    export MESA_GL_VERSION_OVERRIDE MESA_GLSL_VERSION_OVERRIDE MESA_EXTENSION_OVERRIDE
    "$render" "$scene" --gl "$gl" -o "$work/plain.exr" --size 160x120 --strict >/dev/null 2>&1 ||
        { echo "FAIL: GL $gl: the plain model does not render"; status=1; return; }
    "$render" "$scene.raytrace" --gl "$gl" -o "$work/raytrace.exr" --size 160x120 --frames 2 \
        --strict >"$work/log" 2>&1
    code=$?
    echo "GL $gl / GLSL $glsl_printed: osgrt-render exit status $code"
    sed 's/^/  /' "$work/log"
    [ $code -eq 0 ] || { echo "FAIL: osgrt-render exited $code"; status=1; }
    grep -q "GL_SHADING_LANGUAGE_VERSION: $glsl_printed" "$work/log" ||
        { echo "FAIL: Mesa did not give the GLSL $glsl_printed context this test needs"; status=1; }
    [ "$(grep -c "^osgdb_raytrace: " "$work/log")" -eq 1 ] ||
        { echo "FAIL: not exactly one osgdb_raytrace message"; status=1; }
    grep -Eq "^osgdb_raytrace: .*$name: context: $pattern.*; reflections off, the model shows unchanged" \
        "$work/log" || { echo "FAIL: no warning matching /$pattern/"; status=1; }
    grep "^osgdb_raytrace: " "$work/log" | sed "s/^/failure class old-context-gl-$gl: /"
    "$difference" "$work/plain.exr" "$work/raytrace.exr" 0 || status=1
}

old_context 3.0 130 "" "GLSL 1\.3 is older than the 3\.30 the reflection shaders need"
old_context 2.1 120 "-GL_ARB_texture_buffer_object" \
    "OpenGL 2\.1 has no buffer textures \(needs 3\.1 or GL_ARB_texture_buffer_object\); GLSL 1\.2 is older"
[ $status -eq 0 ] && echo PASS
exit $status
