#!/bin/sh
# headless_renders_through_osmesa.sh OSGRT_RENDER_OSMESA IMAGE_CHECK SCENE WORKDIR
#
# Renders SCENE with osgrt-render's OSMesa executable and checks that the frame really came
# from OSMesa: the GL strings name Mesa's software rasteriser, the image has both the clear colour and lit geometry,
# and libOSMesa is NEEDED before any OSG or GLVND library (see headless/CMakeLists.txt for why the
# order decides whether anything is drawn at all).
set -u
render=$1 image_check=$2 scene=$3 workdir=$4
mkdir -p "$workdir" || exit 1
preview=$workdir/headless.png
log=$workdir/headless.log
status=0

"$render" "$scene" --png "$preview" --size 160x120 >"$log" 2>&1
code=$?
cat "$log"
if [ "$code" -ne 0 ]; then
    echo "FAIL: osgrt-render exited with $code"
    exit 1
fi

vendor=$(sed -n 's/^osgrt-render: GL_VENDOR: //p' "$log")
renderer=$(sed -n 's/^osgrt-render: GL_RENDERER: //p' "$log")
case "$vendor" in
    *Mesa*) echo "ok:   GL_VENDOR '$vendor' is Mesa" ;;
    *) echo "FAIL: GL_VENDOR '$vendor' is not Mesa"; status=1 ;;
esac
case "$renderer" in
    *llvmpipe*|*softpipe*) echo "ok:   GL_RENDERER '$renderer' is OSMesa's software rasteriser" ;;
    *) echo "FAIL: GL_RENDERER '$renderer' is not llvmpipe/softpipe"; status=1 ;;
esac

# 0.2,0.2,0.4: osgviewer's clear colour (osg::View's constructor).
"$image_check" "$preview" 0.2,0.2,0.4 0.05 || status=1

if ! command -v readelf >/dev/null 2>&1; then
    echo "FAIL: readelf (binutils) is needed to check the link order"
    exit 1
fi
needed=$(readelf -d "$render" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
echo "NEEDED by $(basename "$render"):" $needed
osmesa_at=0 first_other_at=0 first_other= at=0
for library in $needed; do
    at=$((at + 1))
    case "$library" in
        libOSMesa.so*) [ "$osmesa_at" -eq 0 ] && osmesa_at=$at ;;
        libosg*|libOpenThreads*|libGL.so*|libOpenGL*|libGLX*)
            if [ "$first_other_at" -eq 0 ]; then first_other_at=$at first_other=$library; fi ;;
    esac
done
if [ "$osmesa_at" -eq 0 ]; then
    echo "FAIL: libOSMesa is not NEEDED by $render"
    status=1
elif [ "$first_other_at" -ne 0 ] && [ "$first_other_at" -lt "$osmesa_at" ]; then
    echo "FAIL: $first_other (entry $first_other_at) is NEEDED before libOSMesa (entry $osmesa_at)"
    status=1
else
    echo "ok:   libOSMesa is NEEDED (entry $osmesa_at) before any OSG/GL library"
fi

[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
