#!/bin/sh
# A context whose GL_MAX_TEXTURE_BUFFER_SIZE is smaller than the packed scene's buffers (made so
# by an LD_PRELOAD shim over glGetIntegerv) gets one warning naming the file, each buffer over
# the limit with its texels and the limit, and the plain model: the image equals the render
# without .raytrace, with no GL error. The boundary is exact: at a limit equal to the largest
# buffer the reflections show, one texel less switches them off and names only that buffer.
# Likewise where GL_NVX_gpu_memory_info or GL_ATI_meminfo reports less free video memory than
# the packed scene needs (the shim adds the extension).
# usage: texture_buffer_limit_shows_model_without_reflections.sh OSGRT_RENDER
#        IMAGE_DIFFERENCE_CHECK SHIM SCENE
set -u
render=$1 difference=$2 shim=$3 scene=$4
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
status=0
fail() {
    echo "FAIL: $*"
    status=1
}
name=$(basename "$scene")
warning="^osgdb_raytrace: .*$name: context: the packed scene does not fit this context: "

# A sanitized build's runtime must come first in the preload list (OSGRT_SANITIZER_PRELOAD,
# tests/CMakeLists.txt); it is empty otherwise.
preload="${OSGRT_SANITIZER_PRELOAD:+$OSGRT_SANITIZER_PRELOAD }$shim"

# limited LIMIT OUTPUT: renders SCENE.raytrace in a context reporting LIMIT texels, log in
# $work/log; fails on a GL error (--strict) or when the shim did not take.
limited() {
    OSGRT_FAKE_MAX_TEXTURE_BUFFER_SIZE=$1 LD_PRELOAD="$preload" \
        "$render" "$scene.raytrace" -o "$2" --size 160x120 --strict >"$work/log" 2>&1
    code=$?
    echo "limit $1: osgrt-render exit status $code"
    sed 's/^/  /' "$work/log"
    [ $code -eq 0 ] || fail "osgrt-render exited $code at limit $1"
    grep -q "GL_MAX_TEXTURE_BUFFER_SIZE: $1\$" "$work/log" ||
        fail "the shim did not make the context report $1 texels"
    grep -q "GL errors detected: 0" "$work/log" || fail "GL errors at limit $1"
}

"$render" "$scene" -o "$work/plain.exr" --size 160x120 --strict >/dev/null 2>&1 ||
    fail "the plain model does not render"

limited 4096 "$work/limited.exr"
[ "$(grep -c "^osgdb_raytrace: " "$work/log")" -eq 1 ] ||
    fail "not exactly one osgdb_raytrace message at limit 4096"
grep -Eq "$warning.*needs [0-9]+ texels \([0-9]+ bytes\) but GL_MAX_TEXTURE_BUFFER_SIZE is 4096 texels" \
    "$work/log" || fail "no warning naming the file, the buffer, its texels and the limit"
grep "$warning" "$work/log" | sed 's/^/failure class texture-buffer-limit: /'
"$difference" "$work/plain.exr" "$work/limited.exr" 0 || fail "the image is not the plain model"

# The largest buffer, from the warning: every buffer over 4096 texels is named there.
largest=$(grep "$warning" "$work/log" | grep -Eo "needs [0-9]+ texels" | awk '
    $2 > max { max = $2 } END { print max + 0 }')
offenders=$(grep "$warning" "$work/log" | grep -Eo "needs [0-9]+ texels" | wc -l)
echo "largest buffer: $largest texels; $offenders buffer(s) over 4096"
[ "$largest" -gt 4096 ] || fail "the scene has no buffer over 4096 texels: choose a larger one"

limited "$largest" "$work/at-limit.exr"
grep -q "^osgdb_raytrace: " "$work/log" && fail "a warning although every buffer fits"
"$difference" "$work/plain.exr" "$work/at-limit.exr" 0 >/dev/null &&
    fail "no reflections although every buffer fits"

limited $((largest - 1)) "$work/below-limit.exr"
[ "$(grep -Eo "needs [0-9]+ texels" "$work/log" | sort -u)" = "needs $largest texels" ] ||
    fail "one texel below the largest buffer, the warning does not name just that buffer"
"$difference" "$work/plain.exr" "$work/below-limit.exr" 0 || fail "the image is not the plain model"

# Where the driver reports free video memory (the shim adds the extension and its answer), a
# packed scene larger than it is refused the same way; one that fits shows its reflections.
unset OSGRT_FAKE_MAX_TEXTURE_BUFFER_SIZE
for extension in GL_NVX_gpu_memory_info GL_ATI_meminfo; do
    for kib in 100 1000000; do
        OSGRT_FAKE_EXTENSION=$extension OSGRT_FAKE_FREE_VIDEO_MEMORY_KIB=$kib LD_PRELOAD="$preload" \
            "$render" "$scene.raytrace" -o "$work/memory.exr" --size 160x120 --strict \
            >"$work/log" 2>&1 || fail "osgrt-render failed with $extension at $kib KiB"
        echo "$extension reporting $kib KiB free:"
        sed 's/^/  /' "$work/log"
        grep -q "GL errors detected: 0" "$work/log" || fail "GL errors with $extension"
        pattern="^osgdb_raytrace: .*$name: context: the packed scene's [0-9]+ KiB of buffer textures exceed the $kib KiB of free video memory $extension reports; reflections off"
        if [ "$kib" -eq 100 ]; then
            [ "$(grep -c "^osgdb_raytrace: " "$work/log")" -eq 1 ] ||
                fail "not exactly one osgdb_raytrace message with $extension"
            grep -Eq "$pattern" "$work/log" || fail "no video memory warning with $extension"
            grep "^osgdb_raytrace: " "$work/log" | sed "s/^/failure class video-memory-$extension: /"
            "$difference" "$work/plain.exr" "$work/memory.exr" 0 ||
                fail "the image is not the plain model with $extension"
        else
            grep -q "^osgdb_raytrace: " "$work/log" && fail "a warning although the scene fits"
            "$difference" "$work/plain.exr" "$work/memory.exr" 0 >/dev/null &&
                fail "no reflections although the scene fits the video memory"
        fi
    done
done
[ $status -eq 0 ] && echo PASS
exit $status
